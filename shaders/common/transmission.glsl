// KHR_materials_transmission and KHR_materials_volume (FACET_TRANSMISSION, included by
// common/layers.glsl): the dielectric's diffuse part is replaced, by the transmission factor, with
// light from behind the surface. The conventions are the Khronos glTF Sample Renderer's
// (@khronosgroup/gltf-viewer 1.1.0, the conformance reference):
//   - the opaque scene, rendered first into the mip-chained `scene_color` (PBRForward's input),
//     is sampled where the refracted ray leaves the volume: P + normalize(refract(−V, N, 1/ior))
//     × thickness × the node's scale (thickness 0: thin-walled, the pixel behind), at the level
//     log2(width) × roughness × clamp(2 ior − 2, 0, 1) (ior 1 refracts through smooth microfacets);
//   - Beer–Lambert absorption over the ray's length: attenuationColor^(length / distance);
//   - per light, a GGX lobe about the light mirrored through the surface (its roughness scaled by
//     the ior as above), × (1 − F), absorbed the same way.
// Differences: the punctual lobe keeps the light direction at the entry point (the Khronos
// renderer moves the shaded point by the ray; for lights far from the object the two agree);
// the split-sum Fresnel is Facet's table (with IBL) or its analytic fit (without).
#ifndef FACET_TRANSMISSION_GLSL
#define FACET_TRANSMISSION_GLSL

// The opaque scene (PBRForward's scene_color input: every level of the chain, trilinear).
uniform sampler2D u_scene_color;
// scene.vert's uniforms (one program: the fragment stage reads the same uniforms, by name).
uniform mat4 u_view_proj;
uniform mat4 u_model;

// The roughness the ior leaves to transmission (1 at ior ≥ 1.5, 0 at ior 1).
float transmission_ior_roughness(float roughness, float ior) {
    return roughness * clamp(ior * 2.0 - 2.0, 0.0, 1.0);
}

// The ray through the volume, world space (zero for a thin wall).
vec3 transmission_ray(vec3 N, vec3 V, float thickness, float ior) {
    if (thickness <= 0.0) return vec3(0.0);
    vec3 r = refract(-V, N, 1.0 / max(ior, 1.0));
    // Total internal reflection cannot happen entering a denser medium; refract() returns 0 then.
    r = dot(r, r) > 0.0 ? normalize(r) : -V;
    vec3 scale = vec3(length(u_model[0].xyz), length(u_model[1].xyz), length(u_model[2].xyz));
    return r * thickness * scale;
}

// Beer–Lambert: what is left of `radiance` after `dist` through the volume (distance 0 = none).
vec3 transmission_attenuate(vec3 radiance, float dist, vec3 color, float distance) {
    if (distance <= 0.0) return radiance;
    return radiance * pow(max(color, vec3(0.0)), vec3(dist / distance));
}

// The split-sum pair (A, B) at (n·v, roughness) without the table: Karis's analytic fit of it
// (Unreal mobile, 2014), for the variants without IBL.
vec2 transmission_env_brdf_approx(float ndotv, float roughness) {
    const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
    const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
    vec4 r = roughness * c0 + c1;
    float a004 = min(r.x * r.x, exp2(-9.28 * ndotv)) * r.x + r.y;
    return vec2(-1.04, 1.04) * a004 + r.zw;
}

vec2 transmission_split_sum(float ndotv, float roughness) {
#if defined(FACET_IBL) && defined(FACET_IBL_SAMPLE_GLSL)
    return ibl_brdf_lut(ndotv, roughness);
#else
    return transmission_env_brdf_approx(ndotv, roughness);
#endif
}

// The refracted opaque scene behind the fragment at world position P, × base colour, × (1 − the
// dielectric's split-sum Fresnel) twice: once in getIBLVolumeRefraction, once where the Khronos
// renderer mixes the dielectric's diffuse (now partly this) with its specular by that Fresnel.
vec3 transmission_refraction(vec3 base_color, float roughness, vec3 N, vec3 V, vec3 P, float ior,
                             float thickness, vec3 att_color, float att_distance) {
    vec3 ray = transmission_ray(N, V, thickness, ior);
    vec4 ndc = u_view_proj * vec4(P + ray, 1.0);
    vec2 uv = ndc.w > 0.0 ? ndc.xy / ndc.w * 0.5 + 0.5 : vec2(0.5);
    float lod = log2(float(textureSize(u_scene_color, 0).x)) *
                transmission_ior_roughness(clamp(roughness, 0.0, 1.0), ior);
    vec3 behind = textureLod(u_scene_color, uv, lod).rgb;
    behind = transmission_attenuate(behind, length(ray), att_color, att_distance);
    float ndotv = clamp(abs(dot(N, V)), BRDF_MIN_NDOTV, 1.0);
    vec2 ab = transmission_split_sum(ndotv, clamp(roughness, 0.0, 1.0));
    vec3 spec = brdf_f0_dielectric * ab.x + ab.y;
    vec3 through = vec3(1.0) - brdf_specular_weight * spec;
    return through * (vec3(1.0) - spec) * behind * base_color;
}

// f(V, L) · (N·L) of brdf_eval_cos with the dielectric's diffuse mixed, by `t`, with the
// transmission lobe (getPunctualRadianceTransmission, not × N·L); a light behind the surface
// lights it through the lobe.
vec3 transmission_eval_cos(BrdfInput m, vec3 N, vec3 V, vec3 L, float t, float ior, float thickness,
                           vec3 att_color, float att_distance) {
    float NdotL = clamp(dot(N, L), 0.0, 1.0);
    float NdotV = max(abs(dot(N, V)), BRDF_MIN_NDOTV);
    vec3 H = brdf_half_vector(N, V, L);
    float NdotH = clamp(dot(N, H), 0.0, 1.0);
    float VdotH = clamp(dot(V, H), 0.0, 1.0);
    float alpha = brdf_alpha(m.roughness);
    float metallic = clamp(m.metallic, 0.0, 1.0);
    float spec = NdotL > 0.0 ? brdf_D_GGX(NdotH, alpha) * brdf_V_SmithGGXCorrelated(NdotL, NdotV, alpha) : 0.0;
#ifdef FACET_ANISOTROPY
    // The reflection lobe stretched as brdf_eval_cos's (the transmitted lobe stays isotropic, as
    // in the Khronos renderer).
    if (NdotL > 0.0) spec = brdf_spec_anisotropic(alpha, N, V, L, H, NdotL, NdotV, NdotH);
#endif
    vec3 F_dielectric = brdf_specular_weight * brdf_F_Schlick(brdf_f0_dielectric, VdotH);
    vec3 F_metal = brdf_F_Schlick(m.base_color, VdotH);

    // The lobe about the light mirrored through the tangent plane; its α floored as brdf_alpha's
    // (ior 1 would make it a delta: 0/0).
    vec3 Lm = L - 2.0 * N * dot(L, N);
    vec3 Ht = brdf_half_vector(N, V, Lm);
    float alpha_t = max(transmission_ior_roughness(alpha, ior), BRDF_MIN_ROUGHNESS * BRDF_MIN_ROUGHNESS);
    // N·Lm clamped, not culled, as the Khronos renderer (a front light reaches a rough lobe too).
    float NdotLm = clamp(dot(N, Lm), 0.0, 1.0);
    float btdf = brdf_D_GGX(clamp(dot(N, Ht), 0.0, 1.0), alpha_t) *
                 brdf_V_SmithGGXCorrelated(NdotLm, NdotV, alpha_t);
    vec3 F_t = brdf_F_Schlick(brdf_f0_dielectric, clamp(dot(V, Ht), 0.0, 1.0));
    vec3 ray = transmission_ray(N, V, thickness, ior);
    vec3 transmitted = transmission_attenuate((vec3(1.0) - F_t) * m.base_color * btdf, length(ray),
                                              att_color, att_distance);

    vec3 diffuse = mix(m.base_color * (1.0 / BRDF_PI) * NdotL, transmitted, t);
    vec3 dielectric = (vec3(1.0) - F_dielectric) * diffuse + F_dielectric * spec * NdotL;
    vec3 metal = F_metal * spec * NdotL;
#ifdef FACET_IRIDESCENCE
    dielectric = brdf_iridescent_dielectric(dielectric, diffuse, vec3(spec * NdotL));
    metal = brdf_iridescent_metal(metal, vec3(spec * NdotL));
#endif
    return mix(dielectric, metal, metallic);
}

#endif
