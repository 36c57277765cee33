// The panel's light edits as plain functions (app/light_edit.h), the Host recompiling exactly
// when the light layout changes, and `facet info` listing every light.
#include <doctest/doctest.h>

#include <glm/gtc/constants.hpp>
#include <nlohmann/json.hpp>

#include "app/host.h"
#include "app/light_edit.h"
#include "tests/app/app_test_support.h"
#include "tests/support/tolerance.h"

using namespace facet;
using namespace facet::app;
namespace fs = std::filesystem;

namespace {

Bounds unit_box_at(glm::vec3 c, float half) {
    Bounds b;
    b.extend(c - glm::vec3(half));
    b.extend(c + glm::vec3(half));
    return b;
}

}  // namespace

TEST_CASE("new_light: each kind lights the bounds' centre with 2 lux") {
    const Bounds b = unit_box_at({1, 2, 3}, 2.0f);  // radius 2·sqrt(3)
    for (LightType t : {LightType::Directional, LightType::Point, LightType::Spot}) {
        const Light l = new_light(t, b, 4);
        INFO(light_type_name(t));
        CHECK(l.type == t);
        CHECK(l.name == "light 4");
        CHECK(l.casts_shadow);
        CHECK(l.range == 0.0f);
        CHECK_ABS(glm::length(l.direction), 1.0, 1e-6);
        if (t == LightType::Directional) {
            CHECK(l.intensity == 2.0f);
            continue;
        }
        const glm::vec3 to_center = b.center() - l.position;
        const double d = glm::length(to_center);
        CHECK_REL(d, 1.8027756 * b.radius(), 1e-6);   // |(0, 1.5, 1)| radii
        CHECK_REL(l.intensity / (d * d), 2.0, 1e-5);  // E = I / d²
        // Aimed at the centre (the point light's direction is unused but kept meaningful).
        CHECK_ABS(glm::dot(l.direction, glm::normalize(to_center)), 1.0, 1e-6);
    }
    const Light spot = new_light(LightType::Spot, b, 0);
    CHECK_REL(spot.inner_cone_angle, glm::radians(20.0), 1e-6);
    CHECK_REL(spot.outer_cone_angle, glm::radians(30.0), 1e-6);
    // An empty scene still gets a usable light (unit radius about the origin).
    const Light p = new_light(LightType::Point, Bounds{}, 0);
    CHECK_ABS(p.position.y, 1.5, 1e-6);
}

TEST_CASE("light edits keep a light valid: cone order, range, aim, kind changes") {
    Light l = new_light(LightType::Spot, Bounds{}, 0);
    set_cone_degrees(l, 40.0f, 30.0f);  // inner above outer: the outer wins
    CHECK_REL(l.outer_cone_angle, glm::radians(30.0), 1e-6);
    CHECK_REL(l.inner_cone_angle, glm::radians(29.9), 1e-5);
    set_cone_degrees(l, -5.0f, 120.0f);
    CHECK(l.inner_cone_angle == 0.0f);
    CHECK_REL(l.outer_cone_angle, glm::pi<double>() / 2.0, 1e-6);
    set_range(l, -1.0f);
    CHECK(l.range == 0.0f);
    set_range(l, 12.5f);
    CHECK(l.range == 12.5f);

    l.position = {0, 5, 0};
    CHECK(aim_light(l, {0, 5, -2}));
    CHECK(l.direction == glm::vec3(0, 0, -1));
    CHECK_FALSE(aim_light(l, {0, 5, 0}));  // no direction: unchanged
    CHECK(l.direction == glm::vec3(0, 0, -1));
    const glm::vec3 t = light_target(l, unit_box_at({0, 5, -10}, 1.0f));
    CHECK_ABS(t.z, -10.0, 1e-6);                                       // as far ahead as the centre
    CHECK(light_target(l, unit_box_at({0, 5, 10}, 1.0f)).z == -1.0f);  // behind: 1 unit ahead

    // Spot -> point keeps position, intensity and range; point -> spot aims at the centre;
    // to and from directional the placement and intensity are a new light's.
    l.name = "mine";
    l.color = {1, 0, 0};
    l.intensity = 55.0f;
    change_light_type(l, LightType::Point, Bounds{});
    CHECK(l.type == LightType::Point);
    CHECK(l.position == glm::vec3(0, 5, 0));
    CHECK(l.intensity == 55.0f);
    CHECK(l.range == 12.5f);
    change_light_type(l, LightType::Spot, Bounds{});
    CHECK(l.direction == glm::vec3(0, -1, 0));  // at the origin
    change_light_type(l, LightType::Directional, Bounds{});
    CHECK(l.intensity == 2.0f);  // lux now
    CHECK(l.range == 0.0f);
    CHECK(l.name == "mine");
    CHECK(l.color == glm::vec3(1, 0, 0));
    CHECK(l.casts_shadow);
}

TEST_CASE("light_summary: what facet info and the panel's tooltip say") {
    Light d = light_from_angles(0.0f, 45.0f, 3.0f);
    CHECK(light_summary(d) == "directional, 3 lux, casts shadow");
    Light p = new_light(LightType::Point, Bounds{}, 0);
    p.intensity = 15.0f;
    p.casts_shadow = false;
    CHECK(light_summary(p) == "point, 15 cd, range unlimited, no shadow");
    Light s = new_light(LightType::Spot, Bounds{}, 0);
    s.intensity = 80.0f;
    set_range(s, 7.5f);
    set_cone_degrees(s, 15.0f, 25.0f);
    CHECK(light_summary(s) == "spot, 80 cd, range 7.5 m, cone 15-25 deg, casts shadow");
}

TEST_CASE("the Host recompiles when the light count, kinds or shadow casters change, only then") {
    HostConfig config;
    config.pipeline.path = (test::source_root() / "pipelines" / "forward.json").string();
    config.screen = {32, 24};
    Host host(config);  // the built-in scene: key + fill, both shadow-casting; no GPU needed
    auto& lights = host.scene().lights;
    REQUIRE(lights.size() == 2);
    CHECK_FALSE(host.lights_changed());

    lights.push_back(new_light(LightType::Point, host.scene().bounds, 2));
    CHECK(host.lights_changed());
    CHECK(host.plan().options.repeat_sets.at("shadow_lights") == 2);
    CHECK(host.plan().options.repeat_sets.at("point_shadow_lights") == 1);
    CHECK(host.plan().find_pass("point_shadow[0]") >= 0);

    // Values the passes read every frame: no recompile.
    lights[2].position += glm::vec3(1, 0, 0);
    lights[2].intensity = 99.0f;
    set_range(lights[2], 4.0f);
    CHECK_FALSE(host.lights_changed());

    // A kind change moves the light to the other shadow set: recompiled (prepare() again).
    change_light_type(lights[2], LightType::Spot, host.scene().bounds);
    CHECK(host.lights_changed());
    CHECK(host.plan().options.repeat_sets.at("shadow_lights") == 3);
    CHECK(host.plan().options.repeat_sets.at("point_shadow_lights") == 0);
    CHECK(host.plan().find_pass("shadow[2]") >= 0);

    // Which lights cast shadows: 2 → the plan follows; then removing the non-caster at index 0
    // keeps the count (2) but moves the casters' indices: recompiled too.
    lights[0].casts_shadow = false;
    CHECK(host.lights_changed());
    CHECK(host.plan().options.repeat_sets.at("shadow_lights") == 2);
    CHECK(host.plan().find_pass("shadow[2]") < 0);
    lights.erase(lights.begin());
    CHECK(host.lights_changed());
    CHECK(host.plan().options.repeat_sets.at("shadow_lights") == 2);
    CHECK_FALSE(host.lights_changed());

    // Cascades (the panel's slider): a ShadowDepth instance and map layer per cascade.
    REQUIRE(lights[0].type == LightType::Directional);
    lights[0].shadow_cascades = 3;
    CHECK(host.lights_changed());
    CHECK(host.plan().options.repeat_sets.at("shadow_lights") == 4);
    CHECK(host.plan().find_pass("shadow[3]") >= 0);
    lights[0].shadow_cascades = 1;
    CHECK(host.lights_changed());
    CHECK(host.plan().options.repeat_sets.at("shadow_lights") == 2);
}

TEST_CASE("facet info lists every light with kind, intensity and range; bad lights exit 2") {
    const fs::path dir = test::temp_dir("info-lights");
    const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::ofstream(dir / "tri.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(v), sizeof v);
    auto gltf = [](const std::string& lights) {
        return R"({"asset":{"version":"2.0"},
 "extensions":{"KHR_lights_punctual":{"lights":)" +
               lights + R"(}},
 "scene":0,"scenes":[{"nodes":[0,1,2]}],
 "nodes":[{"mesh":0},{"name":"n1","translation":[0,3,0],"extensions":{"KHR_lights_punctual":{"light":0}}},
          {"name":"n2","extensions":{"KHR_lights_punctual":{"light":1}}}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
 "buffers":[{"byteLength":36,"uri":"tri.bin"}],"bufferViews":[{"buffer":0,"byteLength":36}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
    };
    test::write_text(dir / "lit.gltf",
                     gltf(R"([{"type":"spot","name":"lamp","intensity":80,"range":7.5,
                              "spot":{"innerConeAngle":0.2617993878,"outerConeAngle":0.4363323130}},
                             {"type":"point","intensity":15}])"));
    const auto r = test::run_facet({"info", (dir / "lit.gltf").string()});
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK(r.out.find("  lights: 2\n"
                     "    0 'lamp': spot, 80 cd, range 7.5 m, cone 15-25 deg, casts shadow\n"
                     "    1 'n2': point, 15 cd, range unlimited, casts shadow\n") !=
          std::string::npos);
    CHECK(r.out.find("  ignored: nothing\n") != std::string::npos);

    const auto j = test::run_facet({"info", (dir / "lit.gltf").string(), "--json"});
    REQUIRE(j.code == 0);
    const auto doc = nlohmann::json::parse(j.out);
    REQUIRE(doc["lights"].size() == 2);
    const auto& lamp = doc["lights"][0];
    CHECK(lamp["type"] == "spot");
    CHECK(lamp["unit"] == "candela");
    CHECK(lamp["intensity"].get<double>() == 80.0);
    CHECK(lamp["range"].get<double>() == 7.5);
    CHECK_ABS(lamp["position"][1].get<double>(), 3.0, 0.0);
    CHECK_ABS(lamp["direction"][2].get<double>(), -1.0, 0.0);
    CHECK_REL(lamp["inner_cone_deg"].get<double>(), 15.0, 1e-6);
    CHECK_REL(lamp["outer_cone_deg"].get<double>(), 25.0, 1e-6);
    CHECK(doc["lights"][1]["range"].get<double>() == 0.0);
    CHECK_FALSE(doc["lights"][1].contains("direction"));
    CHECK(doc["default_lights"] == false);

    test::write_text(dir / "bad.gltf",
                     gltf(R"([{"type":"spot","spot":{"innerConeAngle":1}}, {"type":"point"}])"));
    const auto bad = test::run_facet({"info", (dir / "bad.gltf").string()});
    CHECK(bad.code == 2);
    CHECK(bad.err ==
          "facet info: cannot load scene: " + (dir / "bad.gltf").string() +
              ": /extensions/KHR_lights_punctual/lights/0/spot/innerConeAngle: must be less "
              "than outerConeAngle (0.785398), got 1\n");
    // And render refuses it the same way, before any GL work.
    const auto render = test::run_facet({"render", "--scene", (dir / "bad.gltf").string(), "--size",
                                         "8x8", "--out", (dir / "x.png").string()});
    CHECK(render.code == 2);
    CHECK(render.err.find("/extensions/KHR_lights_punctual/lights/0/spot/innerConeAngle") !=
          std::string::npos);
    CHECK_FALSE(fs::exists(dir / "x.png"));
}
