// Cascaded directional shadow maps, the parts that need no GL: the repeat set's elements (a
// directional caster once per cascade, cascade 0 = the light index, so a scene without
// cascades keeps its elements), the receiver's choice of cascade by view depth (as
// shaders/common/shadow.glsl's shadow_cascade makes it) never leaving a point of the view
// outside the chosen map, and every cascade texel-snapped while the camera orbits.
#include <cmath>

#include <doctest/doctest.h>

#include "graph/params.h"
#include "passes/registry.h"
#include "passes/shadow_fit.h"
#include "passes/shadow_sets.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

Bounds box(glm::vec3 lo, glm::vec3 hi) {
    Bounds b;
    b.min = lo;
    b.max = hi;
    return b;
}

const Bounds kLargeGround = box({-25.0f, -0.01f, -25.0f}, {25.0f, 1.0f, 25.0f});
const glm::vec3 kSun = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f));

passes::ViewVolume orbit(float yaw_deg, float distance = 3.0f) {
    const float yaw = glm::radians(yaw_deg), pitch = glm::radians(25.0f);
    passes::ViewVolume v;
    const glm::vec3 target(0.0f, 0.5f, 0.0f);
    v.position = target + distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                               std::cos(pitch) * std::cos(yaw));
    v.forward = glm::normalize(target - v.position);
    v.tan_half_fov_y = std::tan(glm::radians(22.5f));
    v.aspect = 16.0f / 9.0f;
    v.znear = 0.05f;
    v.zfar = 200.0f;
    return v;
}

// The shader's choice (common/shadow.glsl shadow_cascade): the number of slice ends before p.
int pick_cascade(const std::vector<float>& splits, float depth) {
    const int count = int(splits.size()) - 1;
    int k = 0;
    for (int j = 0; j + 1 < count; ++j)
        k += depth > splits[std::size_t(j) + 1] ? 1 : 0;
    return k;
}

}  // namespace

TEST_CASE("shadow cascades: the shadow_lights set has a directional caster once per cascade, after "
          "its light") {
    Scene s;
    Light a;  // no shadow
    a.casts_shadow = false;
    a.shadow_cascades = 3;
    Light b;  // directional, 3 cascades
    b.shadow_cascades = 3;
    Light spot;
    spot.type = LightType::Spot;
    spot.shadow_cascades = 3;  // ignored: a spot light has one perspective map
    Light c;                   // directional, out of range: clamped to 4
    c.shadow_cascades = 9;
    s.lights = {a, b, spot, c};
    const std::vector<int> e = passes::map_shadow_lights(&s);
    REQUIRE(e.size() == 3 + 1 + 4);
    const int want_light[] = {1, 1, 1, 2, 3, 3, 3, 3};
    const int want_cascade[] = {0, 1, 2, 0, 0, 1, 2, 3};
    for (std::size_t i = 0; i < e.size(); ++i) {
        CAPTURE(i);
        CHECK(passes::element_light(e[i]) == want_light[i]);
        CHECK(passes::element_cascade(e[i]) == want_cascade[i]);
    }
    // Cascade 0 is the light index itself: without cascades the elements are what they were.
    CHECK(e[0] == 1);
    CHECK(e[3] == 2);
    for (Light& l : s.lights)
        l.shadow_cascades = 1;
    CHECK(passes::map_shadow_lights(&s) == std::vector<int>{1, 2, 3});
}

TEST_CASE("shadow cascades: the cascade picked by view depth holds every point of the view (no gap "
          "between cascades)") {
    const int res = 1024;
    for (float yaw : {0.0f, 37.0f, 110.0f}) {
        for (int count : {2, 3, 4}) {
            CAPTURE(yaw);
            CAPTURE(count);
            const passes::ViewVolume v = orbit(yaw);
            const passes::CascadeFit c =
                passes::fit_cascades(kLargeGround, kSun, v, 40.0f, count, 0.75f, res);
            REQUIRE(c.boxes.size() == std::size_t(count));
            const glm::vec3 fwd = glm::normalize(v.forward);
            const glm::vec3 right = glm::normalize(glm::cross(fwd, glm::vec3(0, 1, 0)));
            const glm::vec3 up = glm::cross(right, fwd);
            // Points across the whole view up to the shadow distance, densest around the splits
            // (just before and just after each one), and the image corners.
            std::vector<float> depths;
            for (int i = 0; i <= 200; ++i)
                depths.push_back(v.znear + (40.0f - v.znear) * float(i) / 200.0f);
            for (std::size_t i = 1; i + 1 < c.splits.size(); ++i)
                for (float d : {-1e-3f, -1e-5f, 0.0f, 1e-5f, 1e-3f})
                    depths.push_back(c.splits[i] * (1.0f + d));
            int checked = 0, outside = 0;
            for (float d : depths)
                for (float sx : {-1.0f, -0.5f, 0.0f, 0.7f, 1.0f})
                    for (float sy : {-1.0f, 0.0f, 1.0f}) {
                        const glm::vec3 p = v.position + fwd * d +
                                            right * (sx * d * v.tan_half_fov_y * v.aspect) +
                                            up * (sy * d * v.tan_half_fov_y);
                        // Only receivers: points in the scene's bounds (the fit clips to them).
                        if (glm::any(glm::lessThan(p, kLargeGround.min)) ||
                            glm::any(glm::greaterThan(p, kLargeGround.max)))
                            continue;
                        const int k = pick_cascade(c.splits, glm::dot(p - v.position, fwd));
                        const glm::vec4 q = c.boxes[std::size_t(k)].view_proj * glm::vec4(p, 1.0f);
                        ++checked;
                        // Inside the map in x/y and depth ([-1, 1] clip space).
                        outside +=
                            std::abs(q.x) > 1.0f || std::abs(q.y) > 1.0f || std::abs(q.z) > 1.0f;
                    }
            CHECK(checked > 100);
            CHECK(outside == 0);
        }
    }
}

TEST_CASE("shadow cascades: orbiting, every cascade keeps a fixed world point in its texel grid") {
    // As the single view fit (shadow_fit_test.cpp): each cascade's box moves by whole texels only,
    // and its texel size never changes, so no cascade's shadow edges shimmer.
    const int res = 1024, count = 3;
    const glm::vec3 edge_point(0.83f, 0.0f, 0.61f);
    const passes::ViewVolume v0 = orbit(0.0f);
    const passes::CascadeFit c0 =
        passes::fit_cascades(kLargeGround, kSun, v0, 40.0f, count, 0.75f, res);
    auto texel = [&](const passes::ShadowFit& fit) {
        const glm::vec4 q = fit.view_proj * glm::vec4(edge_point, 1.0f);
        return (glm::vec2(q) / q.w * 0.5f + 0.5f) * float(res);
    };
    int moved[count] = {0, 0, 0};
    std::vector<glm::vec2> prev;
    for (const auto& b : c0.boxes)
        prev.push_back(texel(b));
    for (int frame = 1; frame <= 120; ++frame) {
        CAPTURE(frame);
        const passes::ViewVolume v = orbit(0.5f * float(frame), 3.0f + 0.004f * float(frame));
        const passes::CascadeFit c =
            passes::fit_cascades(kLargeGround, kSun, v, 40.0f, count, 0.75f, res);
        for (int k = 0; k < count; ++k) {
            CAPTURE(k);
            const auto& b = c.boxes[std::size_t(k)];
            CHECK(b.texel_world == c0.boxes[std::size_t(k)].texel_world);
            const glm::vec2 shift = texel(b) - texel(c0.boxes[std::size_t(k)]);
            CHECK_ABS(shift.x, std::round(shift.x), 0.01);
            CHECK_ABS(shift.y, std::round(shift.y), 0.01);
            if (glm::length(texel(b) - prev[std::size_t(k)]) > 0.5f) ++moved[k];
            prev[std::size_t(k)] = texel(b);
        }
    }
    // The near cascades do move (the test is not passing on boxes that stand still); the last
    // one's slice, [~10, 40], spans most of the 50-unit ground and may stay put.
    CHECK(moved[0] > 3);
    CHECK(moved[1] > 3);
}

TEST_CASE("ShadowDepth defaults: shadow_distance 0 = the camera's far plane, one cascade, a fixed "
          "2048² map") {
    // The decision (README "Lights"): shadow_distance stays 0, the camera's far plane. The view
    // fit then equals the whole-scene fit whenever the view holds the scene (the shipped
    // pipelines' reference images, shadow_fit_test.cpp and stability_shadow_fit_test.cpp), and
    // a scene much larger than the model is the cascades' case: they split [near, far] so the
    // near slice gets fine texels without a distance tuned per scene.
    const graph::PassType* t = passes::builtin_registry().find("ShadowDepth");
    REQUIRE(t);
    auto def = [&](const char* name) -> const graph::ParamValue& {
        for (const auto& p : t->params)
            if (p.name == name) return p.default_value;
        FAIL("no param " << name);
        throw 0;
    };
    CHECK(graph::format_value(def("shadow_distance")) == "0");
    CHECK(graph::format_value(def("cascade_lambda")) == "0.75");
    CHECK(graph::format_value(def("resolution_mode")) == "fixed");
    CHECK(graph::format_value(def("resolution")) == "2048");
    CHECK(Light{}.shadow_cascades == 1);
    // Distance 0 with cascades: the last slice ends at the far plane.
    const passes::ViewVolume v = orbit(20.0f);
    const passes::CascadeFit c = passes::fit_cascades(kLargeGround, kSun, v, 0.0f, 3, 0.75f, 1024);
    CHECK(c.splits.back() == v.zfar);
}
