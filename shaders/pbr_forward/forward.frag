#version 450 core
// PBRForward: every light of the scene, any kind (glTF convention: BRDF × intensity × colour
// × falloff × N·L) with its shadow map when it has one, a constant ambient term (× albedo × AO) and
// emission. Alpha MASK discards below the cutoff, BLEND writes coverage into alpha (the pass
// enables blending for those draws, after the opaque ones, back to front).
#include "common/surface.glsl"
#include "common/brdf.glsl"
#include "common/shadow.glsl"
#ifdef FACET_IBL
#include "ibl/ibl_sample.glsl"
#endif
// SHADE_LIGHT / SHADE_IBL: the lobes of the layered glTF materials this variant has, or the plain
// BRDF and split-sum calls when it has none.
#include "common/layers.glsl"

layout(location = 0) in vec3 v_world_pos;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec4 v_tangent;
layout(location = 3) in vec2 v_uv0;
layout(location = 4) in vec2 v_uv1;
layout(location = 5) in vec4 v_color;  // vertex colour (white without)

layout(location = 0) out vec4 o_color;

uniform vec3 u_camera_pos;
#ifdef USE_VISIBILITY
// Exact visibility (ReferenceShadow) instead of the shadow maps: light i in channel i % 4 of
// layer i / 4, one texel per pixel of this target. A separate program variant: Mesa's
// llvmpipe (LLVM 15) aborts compiling any draw of a shader that fetches from a sampler2DArray
// here, so the default program must not contain one.
uniform sampler2DArray u_visibility;
#endif
#ifdef FACET_AO
// Screen-space ambient occlusion (SSAO → AOBlur), one texel per pixel of this target.
uniform sampler2D u_ao;
#endif

#ifdef USE_VISIBILITY
#define FACET_VISIBILITY(I) \
    texelFetch(u_visibility, ivec3(ivec2(gl_FragCoord.xy), (I) / 4), 0)[(I) % 4]
#endif

// Below the half-float maximum (65504): a lit mirror stays finite in an rgba16f target.
const float MAX_RADIANCE = 60000.0;

void main() {
    Surface s = surface_evaluate(v_world_pos, v_normal, v_tangent, v_uv0, v_uv1, gl_FrontFacing, v_color);
    if (s.alpha_mode == SURFACE_ALPHA_MASK && s.alpha < s.alpha_cutoff) discard;
    float alpha = s.alpha_mode == SURFACE_ALPHA_BLEND ? s.alpha : 1.0;
    if (s.unlit) {  // KHR_materials_unlit: no lights, shadows, IBL or ambient
        o_color = vec4(min(s.base_color, vec3(MAX_RADIANCE)), alpha);
        return;
    }

    vec3 V = normalize(u_camera_pos - v_world_pos);
    BrdfInput m = BrdfInput(s.base_color, s.metallic, s.roughness);
    brdf_f0_dielectric = s.f0_dielectric;  // specular-glossiness materials: their specular colour
#ifdef FACET_LAYERS
    g_layers = layers_evaluate(s, v_uv0, v_uv1, v_normal, v_tangent, gl_FrontFacing);
    g_layers.position = v_world_pos;
#endif
#ifdef FACET_IRIDESCENCE
    iridescence_prepare(g_layers, m, s.normal, V);
#endif
#ifdef FACET_ANISOTROPY
    anisotropy_prepare(s, v_uv0, v_uv1, v_tangent, gl_FrontFacing);
#endif

#ifdef FACET_AO
    // Joins the material's occlusion, which only the ambient / IBL term below reads.
    s.occlusion *= texelFetch(u_ao, ivec2(gl_FragCoord.xy), 0).r;
#endif
#ifdef FACET_IBL
    // Image-based lighting (PBRForward's IBL variant) replaces the constant ambient.
    vec3 color = s.emissive + SHADE_IBL(m, s.normal, V, s.occlusion);
#else
    vec3 color = s.emissive + SHADE_AMBIENT(m, s.normal, V, s.occlusion, u_ambient.x);
#endif
    // The lights, one loop per shadow group (common/lights.glsl): the variant compiles only the
    // groups the frame has (FACET_MAP_LIGHTS, FACET_CUBE_LIGHTS, FACET_PLAIN_LIGHTS from
    // passes/forward_variant.h), and no loop branches on a light's shadow kind.
    int n_map = u_light_config.x, n_cube = u_light_config.y, n_all = u_light_config.w;
#ifdef USE_VISIBILITY
    // Exact visibility per scene light (the first 8 lights; the rest are unshadowed).
    for (int i = 0; i < n_all; ++i) {
        vec3 L;
        vec3 E = light_incident(u_lights[i], v_world_pos, L);
        vec3 lit = SHADE_LIGHT(m, s.normal, V, L);
        int scene_index = int(u_lights[i].radiance.a);
        float vis = scene_index < 8 ? FACET_VISIBILITY(scene_index) : 1.0;
        color += lit * E * vis;
    }
#else
#ifdef FACET_MAP_LIGHTS
    for (int i = 0; i < n_map; ++i) {
        vec3 L;
        vec3 E = light_incident(u_lights[i], v_world_pos, L);
        vec3 lit = SHADE_LIGHT(m, s.normal, V, L);
        if (!all(equal(lit * E, vec3(0.0))))
            color += lit * E *
                     shadow_map_visibility(SHADOW_MAP_RECORD(i, v_world_pos), v_world_pos, s.geom_normal, L, gl_FragCoord.xy);
    }
#endif
#ifdef FACET_CUBE_LIGHTS
    for (int i = n_map; i < n_map + n_cube; ++i) {
        vec3 L;
        vec3 E = light_incident(u_lights[i], v_world_pos, L);
        vec3 lit = SHADE_LIGHT(m, s.normal, V, L);
        if (!all(equal(lit * E, vec3(0.0))))
            color += lit * E *
                     shadow_cube_visibility(u_lights[i], v_world_pos, s.geom_normal, L, gl_FragCoord.xy);
    }
#endif
#ifdef FACET_PLAIN_LIGHTS
    for (int i = n_map + n_cube; i < n_all; ++i) {
        vec3 L;
        vec3 E = light_incident(u_lights[i], v_world_pos, L);
        color += SHADE_LIGHT(m, s.normal, V, L) * E;
    }
#endif
#endif
    o_color = vec4(min(color, vec3(MAX_RADIANCE)), alpha);
}
