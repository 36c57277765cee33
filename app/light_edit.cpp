// Light summaries and edits (app/light_edit.h).
#include "app/light_edit.h"

#include <algorithm>
#include <cmath>

#include "core/log.h"

namespace facet::app {
namespace {

constexpr float kNewLightLux = 2.0f;    // what a new light gives at the bounds' centre
constexpr float kMinConeGapDeg = 0.1f;  // inner stays this far below outer

struct Frame {
    glm::vec3 center{0.0f};
    float radius = 1.0f;
};
Frame frame_of(const Bounds& b) {
    Frame f;
    if (b.valid()) {
        f.center = b.center();
        if (b.radius() > 0.0f && std::isfinite(b.radius())) f.radius = b.radius();
    }
    return f;
}

}  // namespace

const char* intensity_unit(LightType type) {
    return type == LightType::Directional ? "lux" : "cd";
}

std::string light_summary(const Light& l) {
    std::string s =
        log::format("{}, {} {}", light_type_name(l.type), l.intensity, intensity_unit(l.type));
    if (l.type != LightType::Directional)
        s += l.range > 0.0f ? log::format(", range {} m", l.range)
                            : std::string(", range unlimited");
    if (l.type == LightType::Spot)
        s += log::format(", cone {}-{} deg",
                         std::round(glm::degrees(l.inner_cone_angle) * 10.0f) / 10.0f,
                         std::round(glm::degrees(l.outer_cone_angle) * 10.0f) / 10.0f);
    s += l.casts_shadow ? ", casts shadow" : ", no shadow";
    return s;
}

Light new_light(LightType type, const Bounds& bounds, std::size_t index) {
    Light l;
    if (type == LightType::Directional) {
        l = light_from_angles(0.0f, 45.0f, kNewLightLux);
    } else {
        const Frame f = frame_of(bounds);
        // Point lights above and in front; spots from the other side, so two new lights differ.
        const glm::vec3 offset =
            type == LightType::Point ? glm::vec3(0.0f, 1.5f, 1.0f) : glm::vec3(1.0f, 1.5f, 0.0f);
        l.type = type;
        l.position = f.center + offset * f.radius;
        const float d = glm::length(offset) * f.radius;
        l.intensity = kNewLightLux * d * d;  // E = I / d²
        l.direction = -offset / glm::length(offset);
        l.range = 0.0f;
        if (type == LightType::Spot) set_cone_degrees(l, 20.0f, 30.0f);
    }
    l.name = "light " + std::to_string(index);
    l.casts_shadow = true;
    return l;
}

void change_light_type(Light& light, LightType type, const Bounds& bounds) {
    if (light.type == type) return;
    const bool was_directional = light.type == LightType::Directional;
    const bool to_directional = type == LightType::Directional;
    Light next = light;
    if (was_directional || to_directional) {
        const Light placed = new_light(type, bounds, 0);
        next.position = placed.position;
        next.direction = placed.direction;
        next.intensity = placed.intensity;
        next.range = placed.range;
    } else if (type == LightType::Spot) {
        const glm::vec3 c = frame_of(bounds).center;
        if (!aim_light(next, c)) next.direction = glm::vec3(0, -1, 0);
    }
    next.type = type;  // the cone angles stay: every Light holds a valid one (glTF's default)
    light = next;
}

bool aim_light(Light& light, const glm::vec3& target) {
    const glm::vec3 axis = target - light.position;
    const float len = glm::length(axis);
    if (!(len > 0.0f) || !std::isfinite(len)) return false;
    light.direction = axis / len;
    return true;
}

glm::vec3 light_target(const Light& light, const Bounds& bounds) {
    const float ahead = glm::dot(frame_of(bounds).center - light.position, light.direction);
    return light.position + light.direction * std::max(ahead, 1.0f);
}

void set_cone_degrees(Light& light, float inner_deg, float outer_deg) {
    if (!std::isfinite(outer_deg)) outer_deg = 45.0f;
    if (!std::isfinite(inner_deg)) inner_deg = 0.0f;
    outer_deg = std::clamp(outer_deg, kMinConeGapDeg, 90.0f);
    inner_deg = std::clamp(inner_deg, 0.0f, outer_deg - kMinConeGapDeg);
    light.inner_cone_angle = glm::radians(inner_deg);
    light.outer_cone_angle = glm::radians(outer_deg);
}

void set_range(Light& light, float range) {
    light.range = range > 0.0f && std::isfinite(range) ? range : 0.0f;
}

std::vector<LightSlot> light_layout(const std::vector<Light>& lights) {
    std::vector<LightSlot> out;
    out.reserve(lights.size());
    for (const auto& l : lights)
        out.push_back(
            {l.type, l.casts_shadow, l.type == LightType::Directional ? l.shadow_cascades : 1});
    return out;
}

}  // namespace facet::app
