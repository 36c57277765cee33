// Point and spot lights on the input side (issue 15): KHR_lights_punctual through the JSON
// reader (placement by the node's world matrix, the extension's defaults, validation with
// JSON pointers) and Assimp's lights (FBX / Collada) through light_from_assimp.
#include <doctest/doctest.h>

#include <assimp/Importer.hpp>
#include <assimp/light.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/scene/assimp_lights.h"
#include "core/scene/import.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A one-triangle glTF (buffer tri.bin beside it) with the given KHR_lights_punctual lights
// array and extra nodes (each a JSON object, node 1 onwards); the scene's roots are the mesh
// node and `roots` (default: every extra node).
fs::path lit_gltf(const std::string& test, const std::string& lights, const std::string& nodes,
                  std::vector<int> roots_after_mesh = {}) {
    const fs::path dir = test::temp_dir(test);
    nlohmann::json extra = nlohmann::json::parse("[" + nodes + "]");
    if (roots_after_mesh.empty())
        for (std::size_t i = 0; i < extra.size(); ++i)
            roots_after_mesh.push_back(int(i + 1));
    nlohmann::json roots = nlohmann::json::array({0});
    for (int r : roots_after_mesh)
        roots.push_back(r);
    const std::string gltf = R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_lights_punctual"],
 "extensions":{"KHR_lights_punctual":{"lights":)" +
                             lights + R"(}},
 "scene":0,"scenes":[{"nodes":)" +
                             roots.dump() + R"(}],
 "nodes":[{"mesh":0,"name":"tri"})" +
                             (nodes.empty() ? "" : "," + nodes) + R"(],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
 "buffers":[{"byteLength":36,"uri":"tri.bin"}],"bufferViews":[{"buffer":0,"byteLength":36}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
    test::write_text(dir / "lit.gltf", gltf);
    const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::ofstream(dir / "tri.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(v), sizeof v);
    return dir / "lit.gltf";
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::string error_of(const fs::path& p) {
    try {
        import_scene(p);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "<no error>";
}

void check_vec(const glm::vec3& got, const glm::vec3& want, double tol) {
    for (int i = 0; i < 3; ++i)
        CHECK_ABS(got[i], want[i], tol);
}

}  // namespace

TEST_CASE("glTF point and spot lights: world position, -Z direction, values and defaults") {
    // Parent at (1, 2, 3) turned +90 degrees about +Y (its -Z becomes -X); the spot sits 2 units
    // along the parent's -Z, so at (-1, 2, 3), shining along -X. The point light's node only
    // translates. A second spot takes every default but the cone it must have.
    const auto p = lit_gltf(
        "lights-placed",
        R"([{"type":"point","name":"bulb","color":[1,0.5,0.25],"intensity":40,"range":7.5},
            {"type":"spot","intensity":200,"spot":{"innerConeAngle":0.3,"outerConeAngle":0.6}},
            {"type":"spot","spot":{}}])",
        R"({"name":"bulbnode","translation":[4,5,6],"extensions":{"KHR_lights_punctual":{"light":0}}},
           {"name":"arm","translation":[1,2,3],"rotation":[0,0.70710678,0,0.70710678],"children":[3]},
           {"name":"spotnode","translation":[0,0,-2],"extensions":{"KHR_lights_punctual":{"light":1}}},
           {"name":"plain","extensions":{"KHR_lights_punctual":{"light":2}}})",
        {1, 2, 4});
    const Scene s = import_scene(p);
    CHECK(s.warnings.empty());
    REQUIRE(s.lights.size() == 3);

    const Light& bulb = s.lights[0];
    CHECK(bulb.type == LightType::Point);
    CHECK(bulb.name == "bulb");
    check_vec(bulb.position, {4, 5, 6}, 1e-6);
    CHECK(bulb.color == glm::vec3(1, 0.5f, 0.25f));
    CHECK(bulb.intensity == 40.0f);  // candela, exactly as written
    CHECK(bulb.range == 7.5f);
    CHECK(bulb.casts_shadow);

    // In node order (the walk meets them in another), unnamed lights take the node's name.
    const Light* spot = &s.lights[1];
    const Light* plain = &s.lights[2];
    CHECK(spot->name == "spotnode");
    CHECK(plain->name == "plain");
    CHECK(spot->type == LightType::Spot);
    // Float quaternion and matrix products: 1e-6 absolute on values of about 1..3.
    check_vec(spot->position, {-1, 2, 3}, 1e-6);
    check_vec(spot->direction, {-1, 0, 0}, 1e-6);
    CHECK_REL(spot->intensity, 200.0, 1e-7);
    CHECK(spot->range == 0.0f);  // absent: unlimited
    CHECK_REL(spot->inner_cone_angle, 0.3, 1e-7);
    CHECK_REL(spot->outer_cone_angle, 0.6, 1e-7);
    CHECK(spot->casts_shadow);

    // The extension's defaults: white, intensity 1, cone 0 .. pi/4, direction -Z.
    CHECK(plain->color == glm::vec3(1.0f));
    CHECK(plain->intensity == 1.0f);
    CHECK(plain->inner_cone_angle == 0.0f);
    CHECK_REL(plain->outer_cone_angle, kPi / 4.0, 1e-7);
    check_vec(plain->direction, {0, 0, -1}, 0.0);
    check_vec(plain->position, {0, 0, 0}, 0.0);

    // Supported in the report: counted per node, nothing warned, nothing in "ignored".
    int points = 0, spots = 0;
    for (const auto& f : s.features) {
        if (f.kind != "light") continue;
        CHECK(f.support == Support::Supported);
        if (f.name == "point") points = f.count;
        if (f.name == "spot") spots = f.count;
    }
    CHECK(points == 1);
    CHECK(spots == 2);
    CHECK(ignored_suffix(s.features).empty());
}

TEST_CASE("glTF lights: a float-written 90-degree cone loads; unused fields are warned about") {
    const auto p = lit_gltf(
        "lights-edges",
        R"([{"type":"spot","spot":{"innerConeAngle":0,"outerConeAngle":1.5707963705062866}},
            {"type":"directional","range":3,"spot":{"outerConeAngle":0.5}}])",
        R"({"name":"a","extensions":{"KHR_lights_punctual":{"light":0}}},
           {"name":"b","extensions":{"KHR_lights_punctual":{"light":1}}})");
    const Scene s = import_scene(p);
    REQUIRE(s.lights.size() == 2);
    CHECK_REL(s.lights[0].outer_cone_angle, kPi / 2.0, 1e-7);
    CHECK(s.lights[1].range == 0.0f);
    REQUIRE(s.warnings.size() == 2);
    CHECK(s.warnings[0] == p.string() + ": /extensions/KHR_lights_punctual/lights/1/range: a "
                                        "directional light has no range; ignored");
    CHECK(s.warnings[1] == p.string() + ": /extensions/KHR_lights_punctual/lights/1/spot: only "
                                        "spot lights have a cone; ignored");
}

TEST_CASE("glTF lights: every value the extension forbids is an error naming file and pointer") {
    struct Case {
        const char* light;
        const char* message;  // after "<file>: /extensions/KHR_lights_punctual/lights/0"
    };
    const Case cases[] = {
        {R"({"intensity":1})", R"(: has no 'type' (expected "directional", "point" or "spot"))"},
        {R"({"type":"area"})", R"(/type: expected "directional", "point" or "spot", got "area")"},
        {R"({"type":3})", R"(/type: expected "directional", "point" or "spot", got 3)"},
        {R"({"type":"point","intensity":-1})", "/intensity: must be >= 0 (candela), got -1"},
        {R"({"type":"directional","intensity":-2.5})", "/intensity: must be >= 0 (lux), got -2.5"},
        {R"({"type":"point","intensity":"bright"})",
         R"(/intensity: must be a number, got "bright")"},
        {R"({"type":"point","range":0})", "/range: must be > 0 (metres), got 0"},
        {R"({"type":"point","range":-3})", "/range: must be > 0 (metres), got -3"},
        {R"({"type":"spot"})", ": is a spot light without a 'spot' object (its cone angles)"},
        {R"({"type":"spot","spot":1})", "/spot: must be an object, got 1"},
        {R"({"type":"spot","spot":{"innerConeAngle":-0.1}})",
         "/spot/innerConeAngle: must be >= 0 (radians), got -0.1"},
        {R"({"type":"spot","spot":{"innerConeAngle":0.5,"outerConeAngle":0.5}})",
         "/spot/innerConeAngle: must be less than outerConeAngle (0.5), got 0.5"},
        {R"({"type":"spot","spot":{"innerConeAngle":0.9}})",
         "/spot/innerConeAngle: must be less than outerConeAngle (0.785398), got 0.9"},
        {R"({"type":"spot","spot":{"outerConeAngle":1.6}})",
         "/spot/outerConeAngle: must be in (0, pi/2] (radians), got 1.6"},
        {R"({"type":"spot","spot":{"outerConeAngle":"wide"}})",
         R"(/spot/outerConeAngle: must be a number, got "wide")"},
        {R"({"type":"spot","spot":{"outerConeAngle":0}})",
         "/spot/outerConeAngle: must be in (0, pi/2] (radians), got 0"},
        {R"({"type":"point","color":[1,1]})",
         "/color: must be an array of 3 numbers in [0, 1] (linear RGB), got [1,1]"},
        {R"({"type":"point","color":[1,2,0]})", "/color/1: must be a number in [0, 1], got 2"},
        {R"({"type":"point","color":[1,0,-0.5]})",
         "/color/2: must be a number in [0, 1], got -0.5"},
        {R"("point")", R"(: must be an object (a light))"},
    };
    for (const auto& c : cases) {
        const auto p = lit_gltf("lights-bad", std::string("[") + c.light + "]",
                                R"({"extensions":{"KHR_lights_punctual":{"light":0}}})");
        CHECK_MESSAGE(error_of(p) ==
                          p.string() + ": /extensions/KHR_lights_punctual/lights/0" + c.message,
                      c.light);
    }
    // A definition no node uses is still checked: the file is wrong either way.
    const auto unused =
        lit_gltf("lights-unused", R"([{"type":"point"},{"type":"point","range":0}])", "");
    CHECK(error_of(unused) == unused.string() + ": /extensions/KHR_lights_punctual/lights/1/range: "
                                                "must be > 0 (metres), got 0");
    const auto not_array = lit_gltf("lights-not-array", R"({"type":"point"})", "");
    CHECK(error_of(not_array) == not_array.string() +
                                     ": /extensions/KHR_lights_punctual/lights: must be "
                                     "an array of lights");
}

TEST_CASE("LightsPunctualLamp: its five point lights import with the file's positions and values") {
    const auto p =
        test::asset_or_skip("gltf_khronos_more/LightsPunctualLamp/LightsPunctualLamp.gltf");
    if (p.empty()) return;
    // The expected values straight from the JSON: every light node is a root with a matrix.
    const auto doc = nlohmann::json::parse(read_text(p));
    const auto& defs = doc["extensions"]["KHR_lights_punctual"]["lights"];
    struct Expected {
        std::string name;
        glm::vec3 position, direction, color;
        float intensity;
    };
    std::vector<Expected> want;
    for (const auto& n : doc["nodes"]) {
        if (!n.contains("extensions")) continue;
        const auto& d = defs[n["extensions"]["KHR_lights_punctual"]["light"].get<std::size_t>()];
        const auto& m = n["matrix"];  // column-major: translation in 12..14, -Z is -(column 2)
        Expected e;
        e.name = d["name"].get<std::string>();
        e.position = {m[12].get<float>(), m[13].get<float>(), m[14].get<float>()};
        e.direction =
            -glm::normalize(glm::vec3(m[8].get<float>(), m[9].get<float>(), m[10].get<float>()));
        e.color = d.contains("color")
                      ? glm::vec3(d["color"][0].get<float>(), d["color"][1].get<float>(),
                                  d["color"][2].get<float>())
                      : glm::vec3(1.0f);
        e.intensity = d["intensity"].get<float>();
        want.push_back(e);
    }
    REQUIRE(want.size() == 5);
    const Scene s = import_scene(p);
    REQUIRE(s.lights.size() == want.size());  // the file's lights, not the default key + fill
    for (const auto& e : want) {
        const Light* got = nullptr;
        for (const auto& l : s.lights)
            if (l.name == e.name) got = &l;
        REQUIRE_MESSAGE(got, e.name);
        INFO(e.name);
        CHECK(got->type == LightType::Point);
        check_vec(got->position, e.position, 1e-6);
        check_vec(got->direction, e.direction, 1e-6);  // -Z of the node: straight down (-Y)
        CHECK(got->color == e.color);
        CHECK(got->intensity == e.intensity);
        CHECK(got->range == 0.0f);
        CHECK(got->casts_shadow);
    }
    // One of them, by hand, so the test is not only the same arithmetic twice.
    const auto it = std::find_if(s.lights.begin(), s.lights.end(),
                                 [](const Light& l) { return l.name == "Point.004"; });
    REQUIRE(it != s.lights.end());
    CHECK_REL(it->intensity, 180.0, 1e-7);
    CHECK_ABS(it->position.z, 1.5589159727096558, 1e-6);
}

TEST_CASE("light_from_assimp: point and spot through the node matrix, colour split, cones halved") {
    // A node at (1, 2, 3) turned -90 degrees about +X: its +Y is world -Z, its -Z (Collada's
    // light axis) world -Y.
    const glm::mat4 world = glm::mat4(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 1, 2, 3, 1);
    aiLight point;
    point.mName = "bulb";
    point.mType = aiLightSource_POINT;
    point.mPosition = aiVector3D(0, 0, 0);
    point.mColorDiffuse = aiColor3D(4, 2, 1);  // colour (1, 0.5, 0.25) × 4
    point.mAttenuationQuadratic = 1.0f;
    const auto p = light_from_assimp(point, world);
    REQUIRE(p);
    CHECK(p->type == LightType::Point);
    CHECK(p->name == "bulb");
    check_vec(p->position, {1, 2, 3}, 0.0);
    CHECK(p->color == glm::vec3(1, 0.5f, 0.25f));
    CHECK(p->intensity == 4.0f);
    CHECK(p->range == 0.0f);  // attenuation coefficients are not a range
    CHECK(p->casts_shadow);

    aiLight spot;
    spot.mType = aiLightSource_SPOT;
    spot.mPosition = aiVector3D(0, 1, 0);  // 1 along the node's +Y = world (1, 2, 2)
    spot.mDirection = aiVector3D(0, 0, -1);
    spot.mColorDiffuse = aiColor3D(0, 3, 0);
    spot.mAngleInnerCone = float(kPi / 3.0);  // 60-degree hotspot, 90-degree falloff: widths
    spot.mAngleOuterCone = float(kPi / 2.0);
    const auto s = light_from_assimp(spot, world);
    REQUIRE(s);
    CHECK(s->type == LightType::Spot);
    check_vec(s->position, {1, 2, 2}, 1e-6);
    check_vec(s->direction, {0, -1, 0}, 1e-6);
    CHECK(s->color == glm::vec3(0, 1, 0));
    CHECK(s->intensity == 3.0f);
    CHECK_REL(s->inner_cone_angle, kPi / 6.0, 1e-7);
    CHECK_REL(s->outer_cone_angle, kPi / 4.0, 1e-7);

    // Wider than a hemisphere, and equal angles: clamped to pi/2, inner kept below outer.
    spot.mAngleOuterCone = float(1.5 * kPi);
    spot.mAngleInnerCone = float(1.5 * kPi);
    const auto wide = light_from_assimp(spot, world);
    REQUIRE(wide);
    CHECK_REL(wide->outer_cone_angle, kPi / 2.0, 1e-7);
    CHECK(wide->inner_cone_angle < wide->outer_cone_angle);
    CHECK_REL(wide->inner_cone_angle, kPi / 2.0 - 1e-3, 1e-6);

    aiLight ambient;
    ambient.mType = aiLightSource_AMBIENT;
    ambient.mColorDiffuse = aiColor3D(1, 1, 1);
    CHECK_FALSE(light_from_assimp(ambient, world).has_value());
    point.mColorDiffuse = aiColor3D(0, 0, 0);
    CHECK_FALSE(light_from_assimp(point, world).has_value());
}

TEST_CASE("Assimp import (Collada): point and spot lights are drawn and reported as approximated") {
    const fs::path dir = test::temp_dir("lights-collada");
    test::write_text(dir / "lit.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_lights>
    <light id="bulb" name="bulb"><technique_common><point><color>2 1 0.5</color>
      <constant_attenuation>1</constant_attenuation><linear_attenuation>0</linear_attenuation>
      <quadratic_attenuation>1</quadratic_attenuation></point></technique_common></light>
    <light id="lamp" name="lamp"><technique_common><spot><color>0 3 0</color>
      <falloff_angle>60</falloff_angle><falloff_exponent>1</falloff_exponent></spot></technique_common></light>
  </library_lights>
  <library_geometries><geometry id="tri"><mesh>
    <source id="pos"><float_array id="pos-a" count="9">0 0 0 1 0 0 0 1 0</float_array>
      <technique_common><accessor source="#pos-a" count="3" stride="3"><param name="X" type="float"/>
      <param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
    <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#verts" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene">
    <node id="mesh" name="mesh"><instance_geometry url="#tri"/></node>
    <node id="bulbnode" name="bulbnode"><translate>1 2 3</translate><instance_light url="#bulb"/></node>
    <node id="lampnode" name="lampnode"><translate>0 4 0</translate><rotate>1 0 0 -90</rotate>
      <instance_light url="#lamp"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
    // What Assimp itself reads, to check the conversion against (not Collada's meaning).
    Assimp::Importer reader;
    const aiScene* ai = reader.ReadFile((dir / "lit.dae").string(), 0);
    REQUIRE_MESSAGE(ai, reader.GetErrorString());
    const aiLight* ai_spot = nullptr;
    for (unsigned i = 0; i < ai->mNumLights; ++i)
        if (ai->mLights[i]->mType == aiLightSource_SPOT) ai_spot = ai->mLights[i];
    REQUIRE(ai_spot);

    const Scene s = import_scene(dir / "lit.dae");
    REQUIRE(s.lights.size() == 2);  // the file's, not the default key + fill
    const Light* bulb = nullptr;
    const Light* lamp = nullptr;
    for (const auto& l : s.lights)
        (l.type == LightType::Point ? bulb : lamp) = &l;
    REQUIRE(bulb);
    REQUIRE(lamp);
    check_vec(bulb->position, {1, 2, 3}, 1e-6);
    CHECK(bulb->color == glm::vec3(1, 0.5f, 0.25f));
    CHECK(bulb->intensity == 2.0f);
    CHECK(bulb->range == 0.0f);
    CHECK(lamp->type == LightType::Spot);
    check_vec(lamp->position, {0, 4, 0}, 1e-6);
    check_vec(lamp->direction, {0, -1, 0}, 1e-6);
    CHECK(lamp->intensity == 3.0f);
    // Collada's falloff_angle is the cone's width: 60 degrees wide = 30 from the axis.
    CHECK_REL(lamp->inner_cone_angle, kPi / 6.0, 1e-6);
    CHECK(lamp->inner_cone_angle ==
          std::min(0.5f * ai_spot->mAngleInnerCone, lamp->outer_cone_angle));
    CHECK(lamp->outer_cone_angle == std::min(0.5f * ai_spot->mAngleOuterCone, 1.5707963268f));

    int partial = 0;
    for (const auto& f : s.features)
        if (f.kind == "light") {
            CHECK(f.support == Support::Partial);
            CHECK(f.effect.find("unlimited range") != std::string::npos);
            ++partial;
        }
    CHECK(partial == 2);
    bool warned = false;
    for (const auto& w : s.warnings)
        warned |= w == (dir / "lit.dae").string() +
                           ": 1 point light is only partly supported: drawn with unlimited range "
                           "(Assimp gives attenuation coefficients, not a distance); colour x "
                           "intensity read as candela";
    CHECK(warned);
}
