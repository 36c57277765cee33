// KHR_materials_transmission and KHR_materials_volume on import: factors and textures into
// Material, the extensions' defaults (opaque, thin-walled, no absorption), values outside the
// schema refused with the file and JSON pointer, and the feature report (supported, not warned).
#include <cmath>

#include <doctest/doctest.h>

#include "core/scene/import.h"
#include "tests/core/gltf_test_writer.h"
#include "tests/core/material_test_writer.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using nlohmann::json;

namespace {

// One triangle per material (in order), two uv sets, one white texture.
test::GltfWriter writer(const json& materials) {
    return test::one_triangle_per_material(materials);
}

std::string import_error(const json& materials, const std::string& name) {
    return test::material_import_error(materials, "transmission_bad", name);
}

using test::material_named;

}  // namespace

TEST_CASE("transmission import: factors and textures of transmission and volume, and defaults") {
    const json tex0 = {{"index", 0}};
    const json tex1 = {{"index", 0}, {"texCoord", 1}};
    const json materials = {{{"name", "plain"}},
                            {{"name", "glass"},
                             {"extensions",
                              {{"KHR_materials_transmission",
                                {{"transmissionFactor", 0.75}, {"transmissionTexture", tex0}}},
                               {"KHR_materials_volume",
                                {{"thicknessFactor", 2.5},
                                 {"thicknessTexture", tex1},
                                 {"attenuationDistance", 0.4},
                                 {"attenuationColor", {0.9, 0.5, 0.25}}}}}}},
                            {{"name", "empty objects"},
                             {"extensions",
                              {{"KHR_materials_transmission", json::object()},
                               {"KHR_materials_volume", json::object()}}}}};
    test::GltfWriter w = writer(materials);
    w.doc["extensionsUsed"] = {"KHR_materials_transmission", "KHR_materials_volume"};
    const Scene s = import_scene(w.write(test::temp_dir("transmission_import"), "glass.gltf"));

    const Material* plain = material_named(s, "plain");
    REQUIRE(plain);
    CHECK(plain->transmission_factor == 0.0f);
    CHECK(plain->thickness_factor == 0.0f);
    CHECK(std::isinf(plain->attenuation_distance));
    CHECK(plain->attenuation_color == glm::vec3(1.0f));
    CHECK(!plain->uses_transmission());

    const Material* glass = material_named(s, "glass");
    REQUIRE(glass);
    CHECK(glass->transmission_factor == doctest::Approx(0.75f));
    CHECK(glass->thickness_factor == doctest::Approx(2.5f));
    CHECK(glass->attenuation_distance == doctest::Approx(0.4f));
    CHECK(glass->attenuation_color == glm::vec3(0.9f, 0.5f, 0.25f));
    CHECK(glass->uses_transmission());
    REQUIRE(glass->transmission_texture.valid());
    REQUIRE(glass->thickness_texture.valid());
    // Both maps are data (R and G), not colour; texCoord 1 goes to uv slot 1.
    CHECK(!s.textures[std::size_t(glass->transmission_texture.texture)].srgb);
    CHECK(!s.textures[std::size_t(glass->thickness_texture.texture)].srgb);
    CHECK(glass->transmission_texture.uv_set == 0);
    CHECK(glass->thickness_texture.uv_set == 1);

    // Empty objects: opaque, thin-walled, nothing absorbed.
    const Material* empty = material_named(s, "empty objects");
    REQUIRE(empty);
    CHECK(empty->transmission_factor == 0.0f);
    CHECK(empty->thickness_factor == 0.0f);
    CHECK(std::isinf(empty->attenuation_distance));
    CHECK(empty->attenuation_color == glm::vec3(1.0f));
    CHECK(!empty->uses_transmission());

    for (const char* ext : {"KHR_materials_transmission", "KHR_materials_volume"}) {
        CAPTURE(ext);
        bool found = false;
        for (const auto& f : s.features)
            if (f.kind == "extension" && f.name == ext) {
                found = true;
                CHECK(f.support == Support::Supported);
            }
        CHECK(found);
        for (const auto& warning : s.warnings)
            CHECK(warning.find(ext) == std::string::npos);
    }
    CHECK(ignored_suffix(s.features).empty());
}

TEST_CASE(
    "transmission import: values outside the extensions' ranges exit with file and JSON pointer") {
    struct Case {
        json extensions;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{{"KHR_materials_transmission", {{"transmissionFactor", 1.5}}}},
         "/materials/0/extensions/KHR_materials_transmission/transmissionFactor: must be in [0, 1] "
         "(is 1.5)"},
        {{{"KHR_materials_transmission", {{"transmissionFactor", "clear"}}}},
         "/materials/0/extensions/KHR_materials_transmission: 'transmissionFactor' must be a "
         "number"},
        {{{"KHR_materials_transmission", {{"transmissionTexture", {{"index", 3}}}}}},
         "'index' refers to texture 3, but the file has 1"},
        {{{"KHR_materials_transmission", 1}},
         "/materials/0/extensions/KHR_materials_transmission: must be an object"},
        {{{"KHR_materials_volume", {{"thicknessFactor", -0.5}}}},
         "/materials/0/extensions/KHR_materials_volume/thicknessFactor: must not be negative (is "
         "-0.5)"},
        {{{"KHR_materials_volume", {{"attenuationDistance", 0}}}},
         "/materials/0/extensions/KHR_materials_volume/attenuationDistance: must be greater than 0 "
         "(is 0)"},
        {{{"KHR_materials_volume", {{"attenuationDistance", -2}}}},
         "/materials/0/extensions/KHR_materials_volume/attenuationDistance: must be greater than 0 "
         "(is -2)"},
        {{{"KHR_materials_volume", {{"attenuationColor", {0.5, 1.25, 0}}}}},
         "/materials/0/extensions/KHR_materials_volume/attenuationColor/1: must be in [0, 1] (is "
         "1.25)"},
        {{{"KHR_materials_volume", {{"attenuationColor", {0.5, 0.5}}}}},
         "/materials/0/extensions/KHR_materials_volume: 'attenuationColor' must be an array of 3 "
         "numbers"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.extensions.dump());
        const std::string err =
            import_error({{{"name", "bad"}, {"extensions", c.extensions}}}, "bad.gltf");
        CHECK(err.find("bad.gltf: ") != std::string::npos);
        CHECK(err.find(c.message) != std::string::npos);
        if (err.find(c.message) == std::string::npos) MESSAGE(err);
    }
}
