#version 450 core
// FXAA: Timothy Lottes' FXAA 3.11 "quality" algorithm (NVIDIA FXAA 3.11 whitepaper and
// Fxaa3_11.h, PC quality path), written out for one display-encoded input. Per pixel: local
// luma contrast below the thresholds → the pixel as it is (a flat image is untouched); else the
// edge's orientation from the 3×3 luma, a search along it for both ends (FXAA_STEPS probes
// spaced as the preset says), a blend offset across the edge from the nearer end, and the
// sub-pixel offset for single-pixel features; one bilinear fetch at the offset position.
layout(location = 0) out vec4 o_color;

uniform sampler2D u_src;
uniform float u_edge_threshold;
uniform float u_edge_threshold_min;
uniform float u_subpix;

// Search step lengths in pixels, Fxaa3_11.h FXAA_QUALITY__P0..P11.
#if FXAA_PRESET == 39
#define FXAA_STEPS 12
const float kStep[FXAA_STEPS] = float[](1.0, 1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0);
#elif FXAA_PRESET == 20
#define FXAA_STEPS 3
const float kStep[FXAA_STEPS] = float[](1.5, 2.0, 8.0);
#else  // 12, the default of Fxaa3_11.h
#define FXAA_STEPS 5
const float kStep[FXAA_STEPS] = float[](1.0, 1.5, 2.0, 4.0, 12.0);
#endif

// Luma of the display-encoded colour (FXAA wants perceptual, not linear, luma).
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
float luma_at(vec2 uv) { return luma(textureLod(u_src, uv, 0.0).rgb); }
// A neighbour (textureLodOffset wants a constant offset: a macro, not a function parameter).
#define luma_off(uv, o) luma(textureLodOffset(u_src, uv, 0.0, o).rgb)

void main() {
    vec2 inv = 1.0 / vec2(textureSize(u_src, 0));
    vec2 uv = gl_FragCoord.xy * inv;  // the pixel's centre
    vec4 centre = textureLod(u_src, uv, 0.0);
    float lC = luma(centre.rgb);
    float lS = luma_off(uv, ivec2(0, -1)), lN = luma_off(uv, ivec2(0, 1));
    float lW = luma_off(uv, ivec2(-1, 0)), lE = luma_off(uv, ivec2(1, 0));
    float lMax = max(lC, max(max(lS, lN), max(lW, lE)));
    float lMin = min(lC, min(min(lS, lN), min(lW, lE)));
    float range = lMax - lMin;
    if (range < max(u_edge_threshold_min, lMax * u_edge_threshold)) {
        o_color = centre;
        return;
    }
    float lSW = luma_off(uv, ivec2(-1, -1)), lNE = luma_off(uv, ivec2(1, 1));
    float lNW = luma_off(uv, ivec2(-1, 1)), lSE = luma_off(uv, ivec2(1, -1));
    float lSN = lS + lN, lWE = lW + lE;
    float cornersW = lSW + lNW, cornersS = lSW + lSE, cornersE = lSE + lNE, cornersN = lNE + lNW;
    float edgeH = abs(-2.0 * lW + cornersW) + 2.0 * abs(-2.0 * lC + lSN) + abs(-2.0 * lE + cornersE);
    float edgeV = abs(-2.0 * lN + cornersN) + 2.0 * abs(-2.0 * lC + lWE) + abs(-2.0 * lS + cornersS);
    bool horizontal = edgeH >= edgeV;

    // The side of the edge with the larger gradient; step across the edge towards it.
    float l1 = horizontal ? lS : lW, l2 = horizontal ? lN : lE;
    float g1 = l1 - lC, g2 = l2 - lC;
    bool steeper1 = abs(g1) >= abs(g2);
    float gScaled = 0.25 * max(abs(g1), abs(g2));
    float across = horizontal ? inv.y : inv.x;
    float lLocal;
    if (steeper1) {
        across = -across;
        lLocal = 0.5 * (l1 + lC);
    } else {
        lLocal = 0.5 * (l2 + lC);
    }
    vec2 edgeUV = uv;
    if (horizontal) edgeUV.y += 0.5 * across; else edgeUV.x += 0.5 * across;

    // Walk both ways along the edge until the luma leaves the edge's average.
    vec2 along = horizontal ? vec2(inv.x, 0.0) : vec2(0.0, inv.y);
    vec2 uv1 = edgeUV - along * kStep[0], uv2 = edgeUV + along * kStep[0];
    float end1 = luma_at(uv1) - lLocal, end2 = luma_at(uv2) - lLocal;
    bool done1 = abs(end1) >= gScaled, done2 = abs(end2) >= gScaled;
    for (int i = 1; i < FXAA_STEPS && !(done1 && done2); ++i) {
        if (!done1) {
            uv1 -= along * kStep[i];
            end1 = luma_at(uv1) - lLocal;
            done1 = abs(end1) >= gScaled;
        }
        if (!done2) {
            uv2 += along * kStep[i];
            end2 = luma_at(uv2) - lLocal;
            done2 = abs(end2) >= gScaled;
        }
    }
    float d1 = horizontal ? uv.x - uv1.x : uv.y - uv1.y;
    float d2 = horizontal ? uv2.x - uv.x : uv2.y - uv.y;
    bool nearer1 = d1 < d2;
    float edgeOffset = 0.5 - min(d1, d2) / (d1 + d2);
    // Blend only on the side where the edge's end varies the other way from the centre.
    bool centreSmaller = lC < lLocal;
    bool good = ((nearer1 ? end1 : end2) < 0.0) != centreSmaller;
    float offset = good ? edgeOffset : 0.0;

    // Sub-pixel aliasing: the 3×3 low-pass luma against the centre.
    float lAvg = (2.0 * (lSN + lWE) + cornersW + cornersE) / 12.0;
    float sub = clamp(abs(lAvg - lC) / range, 0.0, 1.0);
    sub = (-2.0 * sub + 3.0) * sub * sub;
    offset = max(offset, sub * sub * u_subpix);

    vec2 finalUV = uv;
    if (horizontal) finalUV.y += offset * across; else finalUV.x += offset * across;
    o_color = vec4(textureLod(u_src, finalUV, 0.0).rgb, centre.a);
}
