#version 450 core
// GroundShadow: a shadow catcher. The ground is an upward-facing plane that shows only the light
// it loses: the share of the punctual lights' irradiance (luminance-weighted, N·L, falloff and
// cone included) that the shadow maps block, times `opacity`, faded out towards the ground's
// edge. Output is premultiplied black with that share as alpha (blended ONE, ONE_MINUS_SRC_ALPHA),
// so a fully lit ground leaves the background exactly as it was (alpha 0) and a shadow darkens
// it: rgb × (1 − alpha). Ambient and environment light are not shadowed here (nor in PBRForward).
// FACET_GROUND_AO adds a contact occlusion from a height map of the scene seen from below (the
// lowest surface over each ground point): a surface at height h over a tap within the radius R
// occludes 1 − h / R of it, averaged over a rotated 16-tap Poisson disk of radius R.
#include "common/shadow.glsl"

layout(location = 0) in vec3 v_world_pos;
layout(location = 1) in vec2 v_local;

uniform float u_opacity;
uniform float u_fade;  // outer fraction of the radius where shadows fade out

layout(location = 0) out vec4 o_color;

#ifdef FACET_GROUND_AO
uniform sampler2D u_height;  // depth 0 at the ground, 1 at u_ao.z above it
uniform mat4 u_height_matrix;  // world → the height map's clip space
uniform vec4 u_ao;  // x: radius R (world), y: strength, z: height range

float ground_occlusion(vec3 p, vec2 pixel) {
    mat2 rot = shadow_poisson_rotation(pixel);
    float occ = 0.0;
    for (int i = 0; i < 16; ++i) {
        vec2 o = rot * SHADOW_POISSON_DISK[i] * u_ao.x;
        vec4 c = u_height_matrix * vec4(p.x + o.x, p.y, p.z + o.y, 1.0);
        float d = texture(u_height, c.xy * 0.5 + 0.5).r;
        // 1: no surface above this tap.
        if (d < 1.0) occ += 1.0 - clamp(d * u_ao.z / u_ao.x, 0.0, 1.0);
    }
    return occ / 16.0;
}
#endif

const vec3 kLuminance = vec3(0.2126, 0.7152, 0.0722);

// shadow_map_visibility, except beyond the map's far plane: the ground lies under the scene's
// bounds, which the directional fit spans in depth, so a shadowed ground point is often farther
// from the light than the map reaches. Every caster is inside the map, so clamping the receiver
// to the far plane keeps each one that is in front of it (a texel with no caster holds 1: lit).
float ground_map_visibility(LightData l, vec3 p, vec3 N, vec3 L, vec2 pixel) {
    bool perspective = int(l.direction_type.w) == LIGHT_SPOT;
    vec3 axis = l.direction_type.xyz;
    float texel = l.shadow_params.x *
                  (perspective ? max(dot(p - l.position_range.xyz, axis), 0.0) : 1.0);
    vec3 q = shadow_offset_position(p, N, L, texel, l.shadow_params.w);
    vec4 s = l.shadow_matrix * vec4(q, 1.0);
    if (s.w <= 0.0) return 1.0;
    vec2 uv = s.xy / s.w;
    float z = perspective ? (dot(q - l.position_range.xyz, axis) - l.cone.w) * l.shadow_params.y
                          : s.z / s.w;
    if (any(lessThan(vec3(uv, z), vec3(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
    z = min(z, 1.0) - l.shadow_params.z * texel * l.shadow_params.y;
    return shadow_filter_2d(uv, l.cone.z, z, pixel);
}

void main() {
    const vec3 N = vec3(0.0, 1.0, 0.0);
    vec3 p = v_world_pos;
    float total = 0.0, lit = 0.0;
    int n_map = u_light_config.x, n_cube = u_light_config.y, n_all = u_light_config.w;
#ifdef FACET_MAP_LIGHTS
    for (int i = 0; i < n_map; ++i) {
        vec3 L;
        float e = dot(light_incident(u_lights[i], p, L), kLuminance) * max(dot(N, L), 0.0);
        if (e > 0.0) {
            total += e;
            lit += e * ground_map_visibility(SHADOW_MAP_RECORD(i, p), p, N, L, gl_FragCoord.xy);
        }
    }
#endif
#ifdef FACET_CUBE_LIGHTS
    for (int i = n_map; i < n_map + n_cube; ++i) {
        vec3 L;
        float e = dot(light_incident(u_lights[i], p, L), kLuminance) * max(dot(N, L), 0.0);
        if (e > 0.0) {
            total += e;
            lit += e * shadow_cube_visibility(u_lights[i], p, N, L, gl_FragCoord.xy);
        }
    }
#endif
#ifdef FACET_PLAIN_LIGHTS
    for (int i = n_map + n_cube; i < n_all; ++i) {
        vec3 L;
        float e = dot(light_incident(u_lights[i], p, L), kLuminance) * max(dot(N, L), 0.0);
        total += e;
        lit += e;
    }
#endif
    float lost = total > 0.0 ? clamp(1.0 - lit / total, 0.0, 1.0) : 0.0;
    float keep = 1.0 - u_opacity * lost;
#ifdef FACET_GROUND_AO
    keep *= 1.0 - u_ao.y * ground_occlusion(p, gl_FragCoord.xy);
#endif
    float r = length(v_local);
    float fade = u_fade > 0.0 ? 1.0 - smoothstep(1.0 - u_fade, 1.0, r) : 1.0;
    o_color = vec4(0.0, 0.0, 0.0, (1.0 - keep) * fade);
}
