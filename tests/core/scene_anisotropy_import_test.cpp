// KHR_materials_anisotropy on import: strength, rotation and the texture (texCoord,
// KHR_texture_transform) into Material, the extension's defaults, values outside its schema
// refused with the file and JSON pointer, and the feature report (supported, not warned).
#include <doctest/doctest.h>

#include "core/scene/import.h"
#include "tests/core/gltf_test_writer.h"
#include "tests/core/material_test_writer.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using nlohmann::json;

TEST_CASE("anisotropy: strength, rotation and texture import; defaults") {
    const json moved = {
        {"index", 0},
        {"texCoord", 1},
        {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.25}}, {"scale", {2, 2}}}}}}};
    const json materials = {
        {{"name", "plain"}},
        {{"name", "brushed"},
         {"extensions",
          {{"KHR_materials_anisotropy",
            {{"anisotropyStrength", 0.6},
             {"anisotropyRotation", 1.25},
             {"anisotropyTexture", moved}}}}}},
        {{"name", "empty"}, {"extensions", {{"KHR_materials_anisotropy", json::object()}}}}};
    test::GltfWriter w = test::one_triangle_per_material(materials);
    w.doc["extensionsUsed"] = {"KHR_materials_anisotropy", "KHR_texture_transform"};
    const Scene s = import_scene(w.write(test::temp_dir("anisotropy_import"), "brushed.gltf"));

    const Material* plain = test::material_named(s, "plain");
    REQUIRE(plain);
    CHECK(plain->anisotropy_strength == 0.0f);
    CHECK(!plain->uses_anisotropy());
    CHECK(!plain->anisotropy_texture.valid());

    const Material* brushed = test::material_named(s, "brushed");
    REQUIRE(brushed);
    CHECK(brushed->anisotropy_strength == doctest::Approx(0.6f));
    CHECK(brushed->anisotropy_rotation == doctest::Approx(1.25f));
    CHECK(brushed->uses_anisotropy());
    REQUIRE(brushed->anisotropy_texture.valid());
    CHECK(brushed->anisotropy_texture.uv_set == 1);
    // Linear data (a direction and a strength), not colour.
    CHECK(!s.textures[std::size_t(brushed->anisotropy_texture.texture)].srgb);
    CHECK(brushed->anisotropy_texture.uv_transform[2][0] == doctest::Approx(0.5f));
    CHECK(brushed->anisotropy_texture.uv_transform[2][1] == doctest::Approx(0.25f));
    CHECK(brushed->anisotropy_texture.uv_transform[0][0] == doctest::Approx(2.0f));

    // The extension's defaults: strength 0 (isotropic), rotation 0.
    const Material* empty = test::material_named(s, "empty");
    REQUIRE(empty);
    CHECK(empty->anisotropy_strength == 0.0f);
    CHECK(empty->anisotropy_rotation == 0.0f);
    CHECK(!empty->uses_anisotropy());

    bool found = false;
    for (const auto& f : s.features)
        if (f.kind == "extension" && f.name == "KHR_materials_anisotropy") {
            found = true;
            CHECK(f.support == Support::Supported);
        }
    CHECK(found);
    for (const auto& warning : s.warnings)
        CHECK(warning.find("anisotropy") == std::string::npos);
}

TEST_CASE("anisotropy: values outside the schema exit with file and JSON pointer") {
    struct Case {
        json extension;
        std::string message;
    };
    const std::string at = "/materials/0/extensions/KHR_materials_anisotropy";
    const std::vector<Case> cases = {
        {{{"anisotropyStrength", 1.5}}, at + "/anisotropyStrength: must be in [0, 1] (is 1.5)"},
        {{{"anisotropyStrength", -0.25}}, at + "/anisotropyStrength: must be in [0, 1] (is -0.25)"},
        {{{"anisotropyStrength", "strong"}}, at + ": 'anisotropyStrength' must be a number"},
        {{{"anisotropyRotation", "north"}}, at + ": 'anisotropyRotation' must be a number"},
        {{{"anisotropyTexture", {{"index", 3}}}},
         "anisotropyTexture: 'index' refers to texture 3, but the file has 1"},
        {json("yes"), at + ": must be an object"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.extension.dump());
        const std::string err = test::material_import_error(
            {{{"name", "bad"}, {"extensions", {{"KHR_materials_anisotropy", c.extension}}}}},
            "anisotropy_bad", "bad.gltf");
        CHECK(err.find("bad.gltf: ") != std::string::npos);
        CHECK(err.find(c.message) != std::string::npos);
        if (err.find(c.message) == std::string::npos) MESSAGE(err);
    }
}
