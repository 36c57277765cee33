#version 450 core
// Bloom, down: one level of the chain from the level above with the 13-tap filter of Jimenez
// (Next-generation post-processing in Call of Duty: Advanced Warfare, 2014): five overlapping
// 2×2-texel boxes read by 13 bilinear taps, weights 1/2 for the inner box and 1/8 for each
// corner one. Every box is normalized and sampled at twice its texel pitch, so the filter keeps
// the image's energy (sum × texel area) away from the borders. The first level also applies the
// soft threshold to each tap (u_prefilter).
#include "threshold.glsl"

layout(location = 0) out vec4 o_color;
layout(location = 0) in vec2 v_uv;

uniform sampler2D u_src;  // bilinear, clamped; its base level is the source
uniform vec2 u_texel;   // 1 / source size
uniform int u_prefilter;
uniform float u_threshold;
uniform float u_knee;

vec3 tap(vec2 offset) {
    vec3 c = texture(u_src, v_uv + offset * u_texel).rgb;
    return u_prefilter != 0 ? bloom_scatter(c, u_threshold, u_knee) : c;
}

void main() {
    vec3 a = tap(vec2(-2, 2)), b = tap(vec2(0, 2)), c = tap(vec2(2, 2));
    vec3 d = tap(vec2(-2, 0)), e = tap(vec2(0, 0)), f = tap(vec2(2, 0));
    vec3 g = tap(vec2(-2, -2)), h = tap(vec2(0, -2)), i = tap(vec2(2, -2));
    vec3 j = tap(vec2(-1, 1)), k = tap(vec2(1, 1)), l = tap(vec2(-1, -1)), m = tap(vec2(1, -1));
    vec3 sum = e * 0.125 + (a + c + g + i) * 0.03125 + (b + d + f + h) * 0.0625 + (j + k + l + m) * 0.125;
    o_color = vec4(sum, 1.0);
}
