#include "passes/sheen_lut.h"

#include <algorithm>
#include <cmath>

namespace facet::passes::sheen {
namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kMinNdotV = 1e-4f;  // BRDF_MIN_NDOTV

float lambda_fit(float x, float alpha) {
    const float t = (1.0f - alpha) * (1.0f - alpha);
    auto mix = [&](float a, float b) { return a + (b - a) * t; };
    const float a = mix(21.5473f, 25.3245f), b = mix(3.82987f, 3.32435f),
                c = mix(0.19823f, 0.16801f), d = mix(-1.97760f, -1.27393f),
                e = mix(-4.32054f, -4.85967f);
    return a / (1.0f + b * std::pow(x, c)) + d * x + e;
}

float lambda(float cos_theta, float alpha) {
    return std::abs(cos_theta) < 0.5f
               ? std::exp(lambda_fit(cos_theta, alpha))
               : std::exp(2.0f * lambda_fit(0.5f, alpha) - lambda_fit(1.0f - cos_theta, alpha));
}

}  // namespace

float D_charlie(float roughness, float NdotH) {
    float alpha = std::max(roughness, 1e-6f);
    alpha *= alpha;
    const float inv_r = 1.0f / alpha;
    const float sin2h = std::max(1.0f - NdotH * NdotH, 0.0f);
    return (2.0f + inv_r) * std::pow(sin2h, inv_r * 0.5f) / (2.0f * kPi);
}

float V_sheen(float NdotL, float NdotV, float roughness) {
    float alpha = std::max(roughness, 1e-6f);
    alpha *= alpha;
    const float denom =
        (1.0f + lambda(NdotV, alpha) + lambda(NdotL, alpha)) * (4.0f * NdotV * NdotL);
    return denom > 0.0f ? std::clamp(1.0f / denom, 0.0f, 1.0f) : 1.0f;
}

float eval_cos(float NdotV, float NdotL, float NdotH, float roughness) {
    if (NdotL <= 0.0f) return 0.0f;
    return D_charlie(roughness, NdotH) * V_sheen(NdotL, std::max(NdotV, kMinNdotV), roughness) *
           NdotL;
}

float albedo(float NdotV, float roughness) {
    // Midpoint rule over the hemisphere of L in (θ, φ), φ over [0, π] twice (the lobe is
    // symmetric about the plane of N and V). The Charlie lobe is smooth in L for roughness > 0;
    // 64 × 64 cells keep the table within 1e-3 of a 4× finer integration.
    const float mu = std::clamp(NdotV, kMinNdotV, 1.0f);
    const float sv = std::sqrt(std::max(0.0f, 1.0f - mu * mu));
    constexpr int kTheta = 64, kPhi = 64;
    double sum = 0.0;
    for (int i = 0; i < kTheta; ++i) {
        const float theta = (float(i) + 0.5f) * (0.5f * kPi / kTheta);
        const float ct = std::cos(theta), st = std::sin(theta);
        for (int j = 0; j < kPhi; ++j) {
            const float phi = (float(j) + 0.5f) * (kPi / kPhi);
            // V = (sv, 0, mu), L = (st cos φ, st sin φ, ct), H = normalize(V + L).
            const float hx = sv + st * std::cos(phi), hy = st * std::sin(phi), hz = mu + ct;
            const float hl = std::sqrt(hx * hx + hy * hy + hz * hz);
            const float NdotH = hl > 0.0f ? hz / hl : 1.0f;
            sum += double(eval_cos(mu, ct, NdotH, roughness)) * st;
        }
    }
    return float(sum * 2.0 * (0.5 * kPi / kTheta) * (kPi / kPhi));
}

const std::vector<float>& albedo_table() {
    static const std::vector<float> table = [] {
        std::vector<float> t(std::size_t(kLutSize * kLutSize));
        for (int j = 0; j < kLutSize; ++j)
            for (int i = 0; i < kLutSize; ++i)
                t[std::size_t(j * kLutSize + i)] =
                    albedo(float(i) / (kLutSize - 1), float(j) / (kLutSize - 1));
        return t;
    }();
    return table;
}

}  // namespace facet::passes::sheen
