#version 450 core
// PBRForward: every directional light of the scene (glTF convention: BRDF × intensity × colour
// × N·L) with its shadow map when it has one, a constant ambient term (× albedo × AO) and
// emission. Alpha MASK discards below the cutoff, BLEND writes coverage into alpha (the pass
// enables blending for those draws, after the opaque ones, back to front).
#include "common/surface.glsl"
#include "common/brdf.glsl"
#include "common/shadow.glsl"
#ifdef FACET_IBL
#include "ibl/ibl_sample.glsl"
#endif

layout(location = 0) in vec3 v_world_pos;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec4 v_tangent;
layout(location = 3) in vec2 v_uv0;
layout(location = 4) in vec2 v_uv1;
layout(location = 5) in vec4 v_color;  // vertex colour (white without)

layout(location = 0) out vec4 o_color;

layout(location = 10) uniform vec3 u_camera_pos;
#ifdef USE_VISIBILITY
// Exact visibility (ReferenceShadow) instead of the shadow maps: light i in channel i % 4 of
// layer i / 4, one texel per pixel of this target. A separate program variant: Mesa's
// llvmpipe (LLVM 15) aborts compiling any draw of a shader that fetches from a sampler2DArray
// here, so the default program must not contain one.
layout(binding = 7) uniform sampler2DArray u_visibility;
#endif

#ifndef FACET_LIGHT_COUNT
#error "PBRForward variants define FACET_LIGHT_COUNT (and FACET_SHADOW_* unless USE_VISIBILITY)"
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

#ifdef FACET_IBL
    // Image-based lighting (PBRForward's IBL variant) replaces the constant ambient.
    vec3 color = s.emissive + ibl_ambient(m, s.normal, V, s.occlusion);
#else
    vec3 color = s.emissive + u_ambient.x * s.base_color * s.occlusion;
#endif
    // The light loop unrolled by the preprocessor (FACET_LIGHT_COUNT, from the variant key in
    // passes/forward_variant.h): every shadow sampler is named by a constant, and a light without
    // a map does no lookup.
#ifdef USE_VISIBILITY
#define FACET_VISIBILITY(I) \
    texelFetch(u_visibility, ivec3(ivec2(gl_FragCoord.xy), (I) / 4), 0)[(I) % 4]
#else
#define FACET_VISIBILITY(I) SHADOW_VISIBILITY_CONST(I, v_world_pos, s.geom_normal, gl_FragCoord.xy)
#endif
#define FACET_ADD_LIGHT(I)                                                                         \
    {                                                                                              \
        vec3 lit = brdf_eval_cos(m, s.normal, V, -u_lights[I].direction.xyz);                      \
        if (!all(equal(lit, vec3(0.0))))                                                           \
            color += lit * u_lights[I].radiance.rgb * FACET_VISIBILITY(I);                         \
    }
#if FACET_LIGHT_COUNT > 0
    FACET_ADD_LIGHT(0)
#endif
#if FACET_LIGHT_COUNT > 1
    FACET_ADD_LIGHT(1)
#endif
#if FACET_LIGHT_COUNT > 2
    FACET_ADD_LIGHT(2)
#endif
#if FACET_LIGHT_COUNT > 3
    FACET_ADD_LIGHT(3)
#endif
#if FACET_LIGHT_COUNT > 4
    FACET_ADD_LIGHT(4)
#endif
#if FACET_LIGHT_COUNT > 5
    FACET_ADD_LIGHT(5)
#endif
#if FACET_LIGHT_COUNT > 6
    FACET_ADD_LIGHT(6)
#endif
#if FACET_LIGHT_COUNT > 7
    FACET_ADD_LIGHT(7)
#endif
    o_color = vec4(min(color, vec3(MAX_RADIANCE)), alpha);
}
