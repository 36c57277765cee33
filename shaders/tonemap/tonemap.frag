#version 450 core
// Tonemap: HDR (single-sample, linear) → display-encoded colour in an 8-bit UNORM target (the
// shader encodes, the target is not sRGB). Non-finite input is sanitized per channel and each
// such pixel is counted, so NaN/Inf never spread into the picture.
#include "../common/tonemap.glsl"

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

uniform sampler2D u_hdr;
uniform int u_operator;
uniform int u_encoding;
uniform float u_exposure;

#ifdef FACET_TONEMAP_STATS
// Pixels with a NaN or Inf channel this frame: the pass's `stats` buffer output (cleared by the
// pass before drawing). Without that output nothing is counted.
layout(std430) buffer TonemapStats {
    uint nonfinite_pixels;
};
#endif

// NaN and −Inf → 0, +Inf → the largest half float (white after any operator), negatives → 0.
// Bit tests, because comparisons with NaN may be folded away by an optimizer.
float sanitize(float x) {
    uint bits = floatBitsToUint(x);
    if ((bits & 0x7f800000u) == 0x7f800000u)
        return ((bits & 0x007fffffu) == 0u && (bits & 0x80000000u) == 0u) ? 65504.0 : 0.0;
    return max(x, 0.0);
}

void main() {
    // Nearest texel (the HDR input may be a different size than the target).
    vec4 hdr = texelFetch(u_hdr, ivec2(v_uv * vec2(textureSize(u_hdr, 0))), 0);
#ifdef FACET_TONEMAP_STATS
    if (tonemap_nonfinite(hdr.rgb)) atomicAdd(nonfinite_pixels, 1u);
#endif
    vec3 c = vec3(sanitize(hdr.r), sanitize(hdr.g), sanitize(hdr.b));
    vec3 mapped = tonemap_apply(u_operator, c * u_exposure);
    o_color = vec4(tonemap_encode(u_encoding, mapped), 1.0);
}
