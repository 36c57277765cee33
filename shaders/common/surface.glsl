// The surface PBRForward and DebugView shade: the scene material (common/material.glsl,
// written by the scene side) plus what the lighting needs besides it (the geometric normal
// for shadow normal offsets, the alpha mode). One adapter, so the lighting code never reads
// the material block directly.
#ifndef FACET_SURFACE_GLSL
#define FACET_SURFACE_GLSL

#include "common/material.glsl"

const int SURFACE_ALPHA_OPAQUE = FACET_ALPHA_OPAQUE;
const int SURFACE_ALPHA_MASK = FACET_ALPHA_MASK;
const int SURFACE_ALPHA_BLEND = FACET_ALPHA_BLEND;

struct Surface {
    vec3 base_color;  // linear
    float alpha;
    float metallic;
    float roughness;    // perceptual, unclamped (the BRDF clamps)
    vec3 normal;        // shading normal (normal map applied), world, unit, facing the viewer's side
    vec3 geom_normal;   // interpolated vertex normal, same side as `normal`
    float occlusion;
    vec3 emissive;
    int alpha_mode;     // SURFACE_ALPHA_*
    float alpha_cutoff;
    vec3 f0_dielectric; // 0.04, or a specular-glossiness material's specular colour
    bool unlit;         // KHR_materials_unlit: base_color is the output, nothing is lit
};

// vertex_color: scene.vert's v_color (multiplies base colour and alpha).
Surface surface_evaluate(vec3 world_pos, vec3 world_normal, vec4 world_tangent, vec2 uv0, vec2 uv1,
                         bool front_facing, vec4 vertex_color) {
    MaterialSample m = sample_material(uv0, uv1, world_normal, world_tangent, front_facing, vertex_color);
    Surface s;
    s.base_color = m.base_color;
    s.alpha = m.alpha;
    s.metallic = m.metallic;
    s.roughness = m.roughness;
    s.normal = m.normal;
    vec3 g = normalize(world_normal);
    if (u_material.alpha.z > 0.5 && !front_facing) g = -g;
    s.geom_normal = g;
    s.occlusion = m.occlusion;
    s.emissive = m.emissive;
    s.alpha_mode = int(u_material.alpha.x);
    s.alpha_cutoff = u_material.alpha.y;
    s.f0_dielectric = m.f0_dielectric;
    s.unlit = m.unlit;
    return s;
}

Surface surface_evaluate(vec3 world_pos, vec3 world_normal, vec4 world_tangent, vec2 uv0, vec2 uv1,
                         bool front_facing) {
    return surface_evaluate(world_pos, world_normal, world_tangent, uv0, uv1, front_facing, vec4(1.0));
}

#endif
