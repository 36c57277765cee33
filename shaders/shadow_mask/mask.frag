#version 450 core
// ShadowMask: the real-time shadow term of every light (1 lit, 0 shadowed, fractions where a
// filter blends), with PBRForward's exact lookup code (common/shadow.glsl), into two RGBA8
// layers: light i in channel i % 4 of layer i / 4. Surfaces facing away from a light (geometric
// N·L ≤ 0) get 0, as in ReferenceShadow, so both masks classify the same way.
#include "common/surface.glsl"
#include "common/shadow.glsl"

layout(location = 0) in vec3 v_world_pos;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec4 v_tangent;
layout(location = 3) in vec2 v_uv0;
layout(location = 4) in vec2 v_uv1;
layout(location = 5) in vec4 v_color;  // vertex colour (white without)

#ifndef FACET_LIGHT_COUNT
#error "ShadowMask variants define FACET_LIGHT_COUNT and FACET_SHADOW_*"
#endif

layout(location = 0) out vec4 o_layer0;
layout(location = 1) out vec4 o_layer1;

void main() {
    Surface s = surface_evaluate(v_world_pos, v_normal, v_tangent, v_uv0, v_uv1, gl_FrontFacing, v_color);
    if (s.alpha_mode == SURFACE_ALPHA_MASK && s.alpha < s.alpha_cutoff) discard;
    float v[8] = float[8](1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0);
    // The light loop unrolled with the pass's variant defines (passes/forward_variant.h, as in
    // PBRForward): each shadow sampler named by a constant, the filter a compile-time constant.
#define FACET_MASK_LIGHT(I)                                                                        \
    v[I] = dot(s.geom_normal, -u_lights[I].direction.xyz) > 0.0                                    \
               ? SHADOW_VISIBILITY_CONST(I, v_world_pos, s.geom_normal, gl_FragCoord.xy)           \
               : 0.0;
#if FACET_LIGHT_COUNT > 0
    FACET_MASK_LIGHT(0)
#endif
#if FACET_LIGHT_COUNT > 1
    FACET_MASK_LIGHT(1)
#endif
#if FACET_LIGHT_COUNT > 2
    FACET_MASK_LIGHT(2)
#endif
#if FACET_LIGHT_COUNT > 3
    FACET_MASK_LIGHT(3)
#endif
#if FACET_LIGHT_COUNT > 4
    FACET_MASK_LIGHT(4)
#endif
#if FACET_LIGHT_COUNT > 5
    FACET_MASK_LIGHT(5)
#endif
#if FACET_LIGHT_COUNT > 6
    FACET_MASK_LIGHT(6)
#endif
#if FACET_LIGHT_COUNT > 7
    FACET_MASK_LIGHT(7)
#endif
    o_layer0 = vec4(v[0], v[1], v[2], v[3]);
    o_layer1 = vec4(v[4], v[5], v[6], v[7]);
}
