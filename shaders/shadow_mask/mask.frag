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

layout(location = 0) out vec4 o_layer0;
layout(location = 1) out vec4 o_layer1;

void main() {
    Surface s = surface_evaluate(v_world_pos, v_normal, v_tangent, v_uv0, v_uv1, gl_FrontFacing, v_color);
    if (s.alpha_mode == SURFACE_ALPHA_MASK && s.alpha < s.alpha_cutoff) discard;
    float v[8] = float[8](1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0);
    // The light groups of the pass's variant (passes/forward_variant.h, as in PBRForward): the
    // filter a compile-time constant. Scene lights 0..7 have a channel.
    int n_map = u_light_config.x, n_cube = u_light_config.y, n_all = u_light_config.w;
#ifdef FACET_MAP_LIGHTS
    for (int i = 0; i < n_map; ++i) {
        int k = int(u_lights[i].radiance.a);
        vec3 L;
        light_incident(u_lights[i], v_world_pos, L);
        float vis = dot(s.geom_normal, L) > 0.0
                        ? shadow_map_visibility(SHADOW_MAP_RECORD(i, v_world_pos), v_world_pos, s.geom_normal, L, gl_FragCoord.xy)
                        : 0.0;
        if (k < 8) v[k] = vis;
    }
#endif
#ifdef FACET_CUBE_LIGHTS
    for (int i = n_map; i < n_map + n_cube; ++i) {
        int k = int(u_lights[i].radiance.a);
        vec3 L;
        light_incident(u_lights[i], v_world_pos, L);
        float vis = dot(s.geom_normal, L) > 0.0
                        ? shadow_cube_visibility(u_lights[i], v_world_pos, s.geom_normal, L, gl_FragCoord.xy)
                        : 0.0;
        if (k < 8) v[k] = vis;
    }
#endif
#ifdef FACET_PLAIN_LIGHTS
    for (int i = n_map + n_cube; i < n_all; ++i) {
        int k = int(u_lights[i].radiance.a);
        vec3 L;
        light_incident(u_lights[i], v_world_pos, L);
        if (k < 8) v[k] = dot(s.geom_normal, L) > 0.0 ? 1.0 : 0.0;
    }
#endif
    o_layer0 = vec4(v[0], v[1], v[2], v[3]);
    o_layer1 = vec4(v[4], v[5], v[6], v[7]);
}
