#version 450 core
// Bloom, up: the tent-filtered level below, added (GL blending ONE, ONE) onto this level, so
// after the last step level 0 holds the sum of every level's blur of the scattered light.
#include "upsample.glsl"

layout(location = 0) out vec4 o_color;
layout(location = 0) in vec2 v_uv;

uniform sampler2D u_src;  // base level = the smaller level
uniform vec2 u_texel;   // 1 / source size
uniform float u_radius;

void main() { o_color = vec4(bloom_tent(u_src, v_uv, u_texel, u_radius), 1.0); }
