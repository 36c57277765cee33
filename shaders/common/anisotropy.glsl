// KHR_materials_anisotropy: the direction and strength of the specular stretch for this fragment
// (common/layers.glsl includes this with FACET_ANISOTROPY; brdf.glsl's GGX and ibl_sample.glsl's
// lookup read what anisotropy_prepare sets). As the extension defines it: the direction is
// (cos r, sin r) in the tangent plane (r = anisotropyRotation, from the tangent towards the
// bitangent), turned first by the texture's rg (2x − 1) when there is one; the strength is
// anisotropyStrength × texture b.
#ifndef FACET_ANISOTROPY_GLSL
#define FACET_ANISOTROPY_GLSL

// s: the evaluated surface (its shaded and geometric normals); world_tangent and front_facing as
// for surface_evaluate.
void anisotropy_prepare(Surface s, vec2 uv0, vec2 uv1, vec4 world_tangent, bool front_facing) {
    vec2 dir = vec2(1.0, 0.0);
    float strength = u_material.layer_anisotropy.x;
    if (u_material.has4.w != 0) {
        vec3 tx = texture(u_layer_anisotropy_map, layer_uv(11, uv0, uv1)).rgb;
        dir = tx.xy * 2.0 - 1.0;
        strength *= tx.z;
    }
    vec2 cs = u_material.layer_anisotropy.yz;
    dir = mat2(cs.x, cs.y, -cs.y, cs.x) * dir;
    float dl = length(dir);
    dir = dl > 1e-6 ? dir / dl : vec2(1.0, 0.0);

    // The tangent frame as sample_material builds it (geometric normal, tangent made ⊥ to it,
    // bitangent sign from w; a double-sided back face turns the tangent).
    vec3 n = s.geom_normal;
    vec3 t = world_tangent.xyz - n * dot(n, world_tangent.xyz);
    float tl = length(t);
    t = tl > 1e-6 ? t / tl : normalize(cross(abs(n.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0), n));
    vec3 b = (world_tangent.w < 0.0 ? -1.0 : 1.0) * cross(n, t);
    if (u_material.alpha.z > 0.5 && !front_facing) t = -t;
    vec3 T = t * dir.x + b * dir.y;
    // Made ⊥ to the shaded (normal-mapped) normal, so that (T, B, N) is orthonormal as the
    // anisotropic D and V assume.
    vec3 N = s.normal;
    T -= N * dot(N, T);
    float Tl = length(T);
    T = Tl > 1e-6 ? T / Tl : normalize(cross(abs(N.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0), N));
    brdf_anisotropy_T = T;
    brdf_anisotropy_B = cross(N, T);
    brdf_anisotropy = clamp(strength, 0.0, 1.0);
}

#endif
