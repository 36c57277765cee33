// Tone-mapping operators and output encodings. tests/support/tonemap_reference.h is the same code in
// C++ (the tests compare the two); change both.
#ifndef FACET_TONEMAP_GLSL
#define FACET_TONEMAP_GLSL

// Operator ids (passes/tonemap.cpp's `operator` choices, in this order).
const int TONEMAP_NONE = 0;            // clamp(x, 0, 1)
const int TONEMAP_REINHARD = 1;        // x / (1 + x)
const int TONEMAP_EXPOSURE = 2;        // 1 − e^(−x)   (the exposure multiplies x first, as always)
const int TONEMAP_ACES = 3;            // Stephen Hill's RRT+ODT fit (with the sRGB↔AP1 matrices)
const int TONEMAP_ACES_NARKOWICZ = 4;  // Krzysztof Narkowicz's one-curve fit
const int TONEMAP_KHRONOS_NEUTRAL = 5; // Khronos PBR Neutral

// Encoding ids (`encoding` choices, in this order).
const int ENCODING_SRGB = 0;    // IEC 61966-2-1 piecewise curve
const int ENCODING_GAMMA = 1;   // x^(1/2.2)
const int ENCODING_LINEAR = 2;  // as is

// NaN or ±Inf (isnan/isinf may be optimized away under fast-math assumptions; the bit test is not).
bool tonemap_nonfinite(float x) {
    return (floatBitsToUint(x) & 0x7f800000u) == 0x7f800000u;
}
bool tonemap_nonfinite(vec3 c) {
    return tonemap_nonfinite(c.r) || tonemap_nonfinite(c.g) || tonemap_nonfinite(c.b);
}

vec3 tonemap_reinhard(vec3 x) { return x / (vec3(1.0) + x); }

vec3 tonemap_exposure(vec3 x) { return vec3(1.0) - exp(-x); }

vec3 tonemap_aces_narkowicz(vec3 x) {
    const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
    return clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
}

// sRGB → XYZ → D65→D60 → AP1 → RRT_SAT (columns).
const mat3 TONEMAP_ACES_IN = mat3(0.59719, 0.07600, 0.02840,
                                  0.35458, 0.90834, 0.13383,
                                  0.04823, 0.01566, 0.83777);
// ODT_SAT → XYZ → D60→D65 → sRGB (columns).
const mat3 TONEMAP_ACES_OUT = mat3(1.60475, -0.10208, -0.00327,
                                   -0.53108, 1.10813, -0.07276,
                                   -0.07367, -0.00605, 1.07602);

vec3 tonemap_aces_hill(vec3 x) {
    vec3 c = TONEMAP_ACES_IN * x;
    vec3 a = c * (c + 0.0245786) - 0.000090537;
    vec3 b = c * (0.983729 * c + 0.4329510) + 0.238081;
    return clamp(TONEMAP_ACES_OUT * (a / b), 0.0, 1.0);
}

vec3 tonemap_khronos_neutral(vec3 color) {
    const float start_compression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < start_compression) return color;
    const float d = 1.0 - start_compression;
    float new_peak = 1.0 - d * d / (peak + d - start_compression);
    color *= new_peak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return mix(color, vec3(new_peak), g);
}

// Operator applied to exposure-scaled, finite, non-negative colour. Result in [0, 1].
vec3 tonemap_apply(int op, vec3 x) {
    vec3 y;
    if (op == TONEMAP_REINHARD) y = tonemap_reinhard(x);
    else if (op == TONEMAP_EXPOSURE) y = tonemap_exposure(x);
    else if (op == TONEMAP_ACES) y = tonemap_aces_hill(x);
    else if (op == TONEMAP_ACES_NARKOWICZ) y = tonemap_aces_narkowicz(x);
    else if (op == TONEMAP_KHRONOS_NEUTRAL) y = tonemap_khronos_neutral(x);
    else y = x;
    return clamp(y, 0.0, 1.0);
}

float encode_srgb(float x) {
    return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}
vec3 encode_srgb(vec3 c) { return vec3(encode_srgb(c.r), encode_srgb(c.g), encode_srgb(c.b)); }

float decode_srgb(float x) {
    return x <= 0.04045 ? x / 12.92 : pow((x + 0.055) / 1.055, 2.4);
}
vec3 decode_srgb(vec3 c) { return vec3(decode_srgb(c.r), decode_srgb(c.g), decode_srgb(c.b)); }

// Linear [0, 1] → display encoding.
vec3 tonemap_encode(int encoding, vec3 c) {
    c = clamp(c, 0.0, 1.0);
    if (encoding == ENCODING_SRGB) return encode_srgb(c);
    if (encoding == ENCODING_GAMMA) return pow(c, vec3(1.0 / 2.2));
    return c;
}

#endif
