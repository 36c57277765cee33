// KHR_lights_punctual definitions: validation per the extension's schema and text, exact values.
#include "core/scene/gltf_lights.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/log.h"
#include "core/scene/import.h"

namespace facet {
namespace {

using json = nlohmann::json;

constexpr double kHalfPi = 1.5707963267948966;
// Files written from float data store pi/2 as 1.5707963705062866 (float(pi/2) rounds up), which
// is above the double pi/2: accept that much so a 90-degree cone exported by a float tool loads.
constexpr double kAngleSlack = 1e-6;

class LightReader {
public:
    LightReader(const std::string& file, std::string pointer)
        : file_(file), ptr_(std::move(pointer)) {}

    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw SceneError(
            log::format("{}: {}{}: {}", file_, ptr_, key.empty() ? "" : "/" + key, what));
    }
    // An optional finite number (`def` when absent).
    double number(const json& obj, const char* key, double def) const {
        auto it = obj.find(key);
        if (it == obj.end()) return def;
        if (!it->is_number()) fail(key, "must be a number, got " + it->dump());
        const double v = it->get<double>();
        if (!std::isfinite(v)) fail(key, "must be a finite number");
        return v;
    }
    // The reader of a member object ("spot"): its keys' pointers go under it.
    LightReader child(const std::string& key) const { return LightReader(file_, ptr_ + "/" + key); }
    // A non-fatal note about the same place: "<file>: <pointer>/<key>: <what>".
    std::string note(const std::string& key, const std::string& what) const {
        return log::format("{}: {}/{}: {}", file_, ptr_, key, what);
    }

private:
    const std::string& file_;
    std::string ptr_;
};

glm::vec3 read_color(const LightReader& r, const json& l) {
    auto it = l.find("color");
    if (it == l.end()) return glm::vec3(1.0f);
    if (!it->is_array() || it->size() != 3)
        r.fail("color", "must be an array of 3 numbers in [0, 1] (linear RGB), got " + it->dump());
    glm::vec3 c(0.0f);
    for (std::size_t i = 0; i < 3; ++i) {
        const json& v = (*it)[i];
        if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1.0))
            r.fail(log::format("color/{}", i), "must be a number in [0, 1], got " + v.dump());
        c[int(i)] = v.get<float>();
    }
    return c;
}

Light read_definition(const LightReader& r, const json& l, std::vector<std::string>& warnings) {
    if (!l.is_object()) r.fail("", "must be an object (a light)");
    Light out;
    auto type = l.find("type");
    if (type == l.end())
        r.fail("", "has no 'type' (expected \"directional\", \"point\" or \"spot\")");
    const std::string t = type->is_string() ? type->get<std::string>() : type->dump();
    if (t == "directional")
        out.type = LightType::Directional;
    else if (t == "point")
        out.type = LightType::Point;
    else if (t == "spot")
        out.type = LightType::Spot;
    else
        r.fail("type", "expected \"directional\", \"point\" or \"spot\", got " + type->dump());

    if (auto n = l.find("name"); n != l.end() && n->is_string()) out.name = n->get<std::string>();
    out.color = read_color(r, l);
    const double intensity = r.number(l, "intensity", 1.0);
    if (intensity < 0.0)
        r.fail("intensity",
               log::format("must be >= 0 ({}), got {}",
                           out.type == LightType::Directional ? "lux" : "candela", intensity));
    out.intensity = float(intensity);

    if (l.contains("range")) {
        const double range = r.number(l, "range", 0.0);
        if (!(range > 0.0)) r.fail("range", log::format("must be > 0 (metres), got {}", range));
        // The extension defines range for point and spot lights only.
        if (out.type == LightType::Directional)
            warnings.push_back(r.note("range", "a directional light has no range; ignored"));
        else
            out.range = float(range);
    }

    auto spot = l.find("spot");
    if (out.type == LightType::Spot) {
        if (spot == l.end())
            r.fail("", "is a spot light without a 'spot' object (its cone angles)");
        if (!spot->is_object()) r.fail("spot", "must be an object, got " + spot->dump());
        const LightReader sr = r.child("spot");
        const double inner = sr.number(*spot, "innerConeAngle", 0.0);
        const double outer = sr.number(*spot, "outerConeAngle", kHalfPi / 2.0);
        if (inner < 0.0)
            sr.fail("innerConeAngle", log::format("must be >= 0 (radians), got {}", inner));
        if (!(outer > 0.0) || outer > kHalfPi + kAngleSlack)
            sr.fail("outerConeAngle", log::format("must be in (0, pi/2] (radians), got {}", outer));
        if (!(inner < outer))
            sr.fail("innerConeAngle",
                    log::format("must be less than outerConeAngle ({}), got {}", outer, inner));
        out.inner_cone_angle = float(inner);
        out.outer_cone_angle = float(std::min(outer, kHalfPi));
    } else if (spot != l.end()) {
        warnings.push_back(r.note("spot", "only spot lights have a cone; ignored"));
    }
    return out;
}

}  // namespace

std::vector<Light> read_gltf_light_definitions(const json& doc, const std::string& file,
                                               std::vector<std::string>& warnings) {
    std::vector<Light> out;
    auto ext = doc.find("extensions");
    if (ext == doc.end() || !ext->is_object()) return out;
    auto lp = ext->find("KHR_lights_punctual");
    if (lp == ext->end()) return out;
    const std::string base = "/extensions/KHR_lights_punctual";
    if (!lp->is_object())
        throw SceneError(
            log::format("{}: {}: must be an object with a 'lights' array", file, base));
    auto lights = lp->find("lights");
    if (lights == lp->end()) return out;
    if (!lights->is_array())
        throw SceneError(log::format("{}: {}/lights: must be an array of lights", file, base));
    for (std::size_t i = 0; i < lights->size(); ++i) {
        const LightReader r(file, log::format("{}/lights/{}", base, i));
        out.push_back(read_definition(r, (*lights)[i], warnings));
    }
    return out;
}

Light place_gltf_light(const Light& definition, const glm::mat4& world,
                       const std::string& fallback_name) {
    Light out = definition;
    if (out.name.empty()) out.name = fallback_name;
    out.position = glm::vec3(world * glm::vec4(0, 0, 0, 1));
    const glm::vec3 d = glm::vec3(world * glm::vec4(0, 0, -1, 0));
    const float len = glm::length(d);
    out.direction = len > 0.0f && std::isfinite(len) ? d / len : glm::vec3(0, -1, 0);
    out.casts_shadow = true;
    return out;
}

}  // namespace facet
