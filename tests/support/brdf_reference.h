#pragma once
// CPU twin of shaders/common/brdf.glsl: the glTF 2.0 metallic-roughness BRDF (Appendix B) with
// the same guards, in float like the shader. Tests compare rendered pixels against it and the
// accuracy work uses it as ground truth; change both files together.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace facet::passes::reference {

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kMinRoughness = 0.025f;  // BRDF_MIN_ROUGHNESS
inline constexpr float kMinNdotV = 1e-4f;       // BRDF_MIN_NDOTV

inline float D_GGX(float NdotH, float alpha) {
    const float a2 = alpha * alpha;
    const float f = (NdotH * NdotH) * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * f * f);
}

// Smith height-correlated masking-shadowing, folded with 1 / (4 N·L N·V).
inline float V_SmithGGXCorrelated(float NdotL, float NdotV, float alpha) {
    const float a2 = alpha * alpha;
    const float ggxv = NdotL * std::sqrt(NdotV * NdotV * (1.0f - a2) + a2);
    const float ggxl = NdotV * std::sqrt(NdotL * NdotL * (1.0f - a2) + a2);
    const float ggx = ggxv + ggxl;
    return ggx > 0.0f ? 0.5f / ggx : 0.0f;
}

inline glm::vec3 F_Schlick(const glm::vec3& f0, float VdotH) {
    const float x = std::clamp(1.0f - VdotH, 0.0f, 1.0f);
    const float x2 = x * x;
    return f0 + (glm::vec3(1.0f) - f0) * (x2 * x2 * x);
}

struct BrdfInput {
    glm::vec3 base_color{1.0f};  // linear
    float metallic = 0.0f;
    float roughness = 1.0f;  // perceptual
    // The dielectric layer's F0: 0.04, or a specular-glossiness specular colour (the shader's
    // brdf_f0_dielectric).
    glm::vec3 f0_dielectric{0.04f};
    // KHR_materials_specular's weight of the dielectric's Fresnel (the shader's
    // brdf_specular_weight): 1 without the extension.
    float specular_weight = 1.0f;
};

inline float alpha_from_roughness(float roughness) {
    const float r = std::clamp(roughness, kMinRoughness, 1.0f);
    return r * r;
}

inline glm::vec3 half_vector(const glm::vec3& N, const glm::vec3& V, const glm::vec3& L) {
    const glm::vec3 h = V + L;
    const float len2 = glm::dot(h, h);
    return len2 > 1e-12f ? h / std::sqrt(len2) : N;
}

// f(V, L) · (N·L); N, V, L normalized, L towards the light. The specification's layered form:
// mix(dielectric, metal, metallic), dielectric = (1 − F(f0_dielectric)) base/π + F(f0_dielectric) D
// V, metal = F(base) D V.
inline glm::vec3 brdf_eval_cos(const BrdfInput& m, const glm::vec3& N, const glm::vec3& V,
                               const glm::vec3& L) {
    const float NdotL = std::clamp(glm::dot(N, L), 0.0f, 1.0f);
    if (NdotL <= 0.0f) return glm::vec3(0.0f);
    const float NdotV = std::max(std::abs(glm::dot(N, V)), kMinNdotV);
    const glm::vec3 H = half_vector(N, V, L);
    const float NdotH = std::clamp(glm::dot(N, H), 0.0f, 1.0f);
    const float VdotH = std::clamp(glm::dot(V, H), 0.0f, 1.0f);

    const float alpha = alpha_from_roughness(m.roughness);
    const float metallic = std::clamp(m.metallic, 0.0f, 1.0f);
    const float spec = D_GGX(NdotH, alpha) * V_SmithGGXCorrelated(NdotL, NdotV, alpha);

    const glm::vec3 F_dielectric = m.specular_weight * F_Schlick(m.f0_dielectric, VdotH);
    const glm::vec3 F_metal = F_Schlick(m.base_color, VdotH);
    const glm::vec3 dielectric =
        (glm::vec3(1.0f) - F_dielectric) * m.base_color * (1.0f / kPi) + F_dielectric * spec;
    const glm::vec3 metal = F_metal * spec;
    return glm::mix(dielectric, metal, metallic) * NdotL;
}

// Outgoing radiance of one directional light (glTF convention: BRDF × intensity × colour × N·L),
// visibility 1 (no shadow).
inline glm::vec3 directional_radiance(const BrdfInput& m, const glm::vec3& N, const glm::vec3& V,
                                      const glm::vec3& light_travel_dir, const glm::vec3& color,
                                      float intensity) {
    return brdf_eval_cos(m, N, V, -light_travel_dir) * color * intensity;
}

// The constant ambient term PBRForward adds until image-based lighting exists.
inline glm::vec3 ambient(float factor, const glm::vec3& base_color, float occlusion) {
    return factor * base_color * occlusion;
}

}  // namespace facet::passes::reference
