#pragma once
// CPU twin of shaders/common/tonemap.glsl: every operator and encoding, for tests and the
// accuracy work. Change both files together.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

#include <glm/glm.hpp>

namespace facet::passes::reference {

// In the order of the Tonemap pass's `operator` and `encoding` choices.
enum class ToneOperator { None, Reinhard, Exposure, Aces, AcesNarkowicz, KhronosNeutral };
enum class Encoding { Srgb, Gamma, Linear };

inline constexpr std::string_view kToneOperatorNames[] = {
    "none", "reinhard", "exposure", "aces", "aces_narkowicz", "khronos_neutral"};
inline constexpr std::string_view kEncodingNames[] = {"srgb", "gamma", "linear"};

inline bool nonfinite(float x) {
    std::uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    return (bits & 0x7f800000u) == 0x7f800000u;
}

inline glm::vec3 tonemap_reinhard(const glm::vec3& x) {
    return x / (glm::vec3(1.0f) + x);
}
inline glm::vec3 tonemap_exposure(const glm::vec3& x) {
    return glm::vec3(1.0f) - glm::exp(-x);
}

inline glm::vec3 tonemap_aces_narkowicz(const glm::vec3& x) {
    const float a = 2.51f, b = 0.03f, c = 2.43f, d = 0.59f, e = 0.14f;
    return glm::clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0f, 1.0f);
}

inline glm::vec3 tonemap_aces_hill(const glm::vec3& x) {
    // Column-major like GLSL: each row below is one column.
    const glm::mat3 in(0.59719f, 0.07600f, 0.02840f,  //
                       0.35458f, 0.90834f, 0.13383f,  //
                       0.04823f, 0.01566f, 0.83777f);
    const glm::mat3 out(1.60475f, -0.10208f, -0.00327f,  //
                        -0.53108f, 1.10813f, -0.07276f,  //
                        -0.07367f, -0.00605f, 1.07602f);
    const glm::vec3 c = in * x;
    const glm::vec3 a = c * (c + 0.0245786f) - 0.000090537f;
    const glm::vec3 b = c * (0.983729f * c + 0.4329510f) + 0.238081f;
    return glm::clamp(out * (a / b), 0.0f, 1.0f);
}

inline glm::vec3 tonemap_khronos_neutral(glm::vec3 color) {
    const float start_compression = 0.8f - 0.04f;
    const float desaturation = 0.15f;
    const float x = std::min(color.r, std::min(color.g, color.b));
    const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    color -= offset;
    const float peak = std::max(color.r, std::max(color.g, color.b));
    if (peak < start_compression) return color;
    const float d = 1.0f - start_compression;
    const float new_peak = 1.0f - d * d / (peak + d - start_compression);
    color *= new_peak / peak;
    const float g = 1.0f - 1.0f / (desaturation * (peak - new_peak) + 1.0f);
    return glm::mix(color, glm::vec3(new_peak), g);
}

inline glm::vec3 tonemap_apply(ToneOperator op, const glm::vec3& x) {
    glm::vec3 y = x;
    switch (op) {
    case ToneOperator::None:
        break;
    case ToneOperator::Reinhard:
        y = tonemap_reinhard(x);
        break;
    case ToneOperator::Exposure:
        y = tonemap_exposure(x);
        break;
    case ToneOperator::Aces:
        y = tonemap_aces_hill(x);
        break;
    case ToneOperator::AcesNarkowicz:
        y = tonemap_aces_narkowicz(x);
        break;
    case ToneOperator::KhronosNeutral:
        y = tonemap_khronos_neutral(x);
        break;
    }
    return glm::clamp(y, 0.0f, 1.0f);
}

inline float encode_srgb(float x) {
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}
inline float decode_srgb(float x) {
    return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
}

inline glm::vec3 encode(Encoding e, glm::vec3 c) {
    c = glm::clamp(c, 0.0f, 1.0f);
    switch (e) {
    case Encoding::Srgb:
        return {encode_srgb(c.r), encode_srgb(c.g), encode_srgb(c.b)};
    case Encoding::Gamma:
        return glm::pow(c, glm::vec3(1.0f / 2.2f));
    case Encoding::Linear:
        return c;
    }
    return c;
}

// What the Tonemap pass writes for one HDR pixel (before 8-bit quantization). Non-finite
// channels: NaN and −Inf become 0, +Inf the largest half float (white after any operator);
// negative values clamp to 0.
inline float sanitize(float x) {
    if (std::isnan(x)) return 0.0f;
    if (std::isinf(x)) return x > 0.0f ? 65504.0f : 0.0f;
    return std::max(x, 0.0f);
}
inline glm::vec3 tonemap_pixel(ToneOperator op, Encoding e, float exposure, glm::vec3 hdr) {
    hdr = {sanitize(hdr.r), sanitize(hdr.g), sanitize(hdr.b)};
    return encode(e, tonemap_apply(op, hdr * exposure));
}

}  // namespace facet::passes::reference
