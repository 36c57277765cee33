// Assimp lights → Facet lights (the rules are in core/scene/assimp_lights.h).
#include "core/scene/assimp_lights.h"

#include <algorithm>
#include <cmath>

#include <assimp/light.h>

namespace facet {
namespace {

constexpr float kHalfPi = 1.5707963268f;
// The least gap kept between inner and outer cone (radians): the spot's smooth edge needs
// inner < outer, and a file may give equal angles (a hard-edged spot).
constexpr float kMinConeGap = 1e-3f;

glm::vec3 vec(const aiVector3D& v) {
    return {v.x, v.y, v.z};
}

}  // namespace

std::optional<Light> light_from_assimp(const aiLight& l, const glm::mat4& world) {
    Light out;
    switch (l.mType) {
    case aiLightSource_DIRECTIONAL:
        out.type = LightType::Directional;
        break;
    case aiLightSource_POINT:
        out.type = LightType::Point;
        break;
    case aiLightSource_SPOT:
        out.type = LightType::Spot;
        break;
    default:
        return std::nullopt;
    }
    const glm::vec3 c(l.mColorDiffuse.r, l.mColorDiffuse.g, l.mColorDiffuse.b);
    const float peak = std::max({c.r, c.g, c.b});
    if (!(peak > 0.0f) || !std::isfinite(peak)) return std::nullopt;
    out.name = l.mName.C_Str();
    out.color = c / peak;
    out.intensity = peak;

    const glm::vec3 p = glm::vec3(world * glm::vec4(vec(l.mPosition), 1.0f));
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) out.position = p;
    const glm::vec3 d = glm::mat3(world) * vec(l.mDirection);
    const float len = glm::length(d);
    out.direction = len > 0.0f && std::isfinite(len) ? d / len : glm::vec3(0, -1, 0);

    out.range = 0.0f;  // attenuation coefficients only: see the header
    if (out.type == LightType::Spot) {
        float outer =
            std::isfinite(l.mAngleOuterCone) ? 0.5f * l.mAngleOuterCone : Light{}.outer_cone_angle;
        outer = std::clamp(outer, kMinConeGap, kHalfPi);
        float inner = std::isfinite(l.mAngleInnerCone) ? 0.5f * l.mAngleInnerCone : 0.0f;
        inner = std::clamp(inner, 0.0f, outer - kMinConeGap);
        out.inner_cone_angle = inner;
        out.outer_cone_angle = outer;
    }
    out.casts_shadow = true;
    return out;
}

}  // namespace facet
