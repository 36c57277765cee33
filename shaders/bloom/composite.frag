#version 450 core
// Bloom, composite: the light that scatters (the soft-thresholded part) is moved, not added: a
// share `intensity` of it leaves each pixel and the same share of its blur (the chain's sum
// over `levels` blurs, divided by their number) arrives. Energy is conserved exactly for
// threshold 0 and up to the threshold's nonlinearity otherwise (the chain thresholds bilinear
// taps; this pass thresholds texels).
#include "threshold.glsl"
#include "upsample.glsl"

layout(location = 0) out vec4 o_color;
layout(location = 0) in vec2 v_uv;

uniform sampler2D u_hdr;    // the image, full size
uniform sampler2D u_chain;  // level 0 of the chain (half size)
uniform vec2 u_texel;     // 1 / chain level 0 size
uniform float u_radius;
uniform float u_threshold;
uniform float u_knee;
uniform float u_intensity;
uniform float u_inv_levels;

void main() {
    vec4 c = texelFetch(u_hdr, ivec2(gl_FragCoord.xy), 0);
    vec3 bloom = bloom_tent(u_chain, v_uv, u_texel, u_radius) * u_inv_levels;
    vec3 scatter = bloom_scatter(c.rgb, u_threshold, u_knee);
    o_color = vec4(c.rgb + u_intensity * (bloom - scatter), c.a);
}
