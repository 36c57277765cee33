// KHR_materials_iridescence on import: factor, film ior, thickness range and both textures
// (texCoord, KHR_texture_transform) into Material, the extension's defaults, values outside its
// schema refused with the file and JSON pointer, and the feature report (supported, not warned).
#include <doctest/doctest.h>

#include "core/scene/import.h"
#include "tests/core/gltf_test_writer.h"
#include "tests/core/material_test_writer.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using nlohmann::json;

TEST_CASE("iridescence: factor, ior, thickness range and textures import; defaults") {
    const json tex1 = {{"index", 0}, {"texCoord", 1}};
    const json moved = {
        {"index", 0},
        {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.25}}, {"scale", {2, 2}}}}}}};
    const json materials = {
        {{"name", "plain"}},
        {{"name", "film"},
         {"extensions",
          {{"KHR_materials_iridescence",
            {{"iridescenceFactor", 0.8},
             {"iridescenceIor", 1.8},
             {"iridescenceThicknessMinimum", 200},
             {"iridescenceThicknessMaximum", 650},
             {"iridescenceTexture", tex1},
             {"iridescenceThicknessTexture", moved}}}}}},
        {{"name", "empty"}, {"extensions", {{"KHR_materials_iridescence", json::object()}}}}};
    test::GltfWriter w = test::one_triangle_per_material(materials);
    w.doc["extensionsUsed"] = {"KHR_materials_iridescence", "KHR_texture_transform"};
    const Scene s = import_scene(w.write(test::temp_dir("iridescence_import"), "film.gltf"));

    const Material* plain = test::material_named(s, "plain");
    REQUIRE(plain);
    CHECK(plain->iridescence_factor == 0.0f);
    CHECK(!plain->uses_iridescence());
    CHECK(!plain->iridescence_texture.valid());

    const Material* film = test::material_named(s, "film");
    REQUIRE(film);
    CHECK(film->iridescence_factor == doctest::Approx(0.8f));
    CHECK(film->iridescence_ior == doctest::Approx(1.8f));
    CHECK(film->iridescence_thickness_min == doctest::Approx(200.0f));
    CHECK(film->iridescence_thickness_max == doctest::Approx(650.0f));
    CHECK(film->uses_iridescence());
    REQUIRE(film->iridescence_texture.valid());
    REQUIRE(film->iridescence_thickness_texture.valid());
    CHECK(film->iridescence_texture.uv_set == 1);
    CHECK(film->iridescence_thickness_texture.uv_set == 0);
    // Linear data, not colour.
    CHECK(!s.textures[std::size_t(film->iridescence_texture.texture)].srgb);
    CHECK(!s.textures[std::size_t(film->iridescence_thickness_texture.texture)].srgb);
    // KHR_texture_transform on the thickness map: offset (0.5, 0.25), scale 2.
    CHECK(film->iridescence_thickness_texture.uv_transform[2][0] == doctest::Approx(0.5f));
    CHECK(film->iridescence_thickness_texture.uv_transform[2][1] == doctest::Approx(0.25f));
    CHECK(film->iridescence_thickness_texture.uv_transform[0][0] == doctest::Approx(2.0f));

    // The extension's defaults: factor 0 (no film), ior 1.3, 100-400 nm.
    const Material* empty = test::material_named(s, "empty");
    REQUIRE(empty);
    CHECK(empty->iridescence_factor == 0.0f);
    CHECK(empty->iridescence_ior == doctest::Approx(1.3f));
    CHECK(empty->iridescence_thickness_min == doctest::Approx(100.0f));
    CHECK(empty->iridescence_thickness_max == doctest::Approx(400.0f));
    CHECK(!empty->uses_iridescence());

    // Supported, and not warned about.
    bool found = false;
    for (const auto& f : s.features)
        if (f.kind == "extension" && f.name == "KHR_materials_iridescence") {
            found = true;
            CHECK(f.support == Support::Supported);
        }
    CHECK(found);
    for (const auto& warning : s.warnings)
        CHECK(warning.find("iridescence") == std::string::npos);
}

TEST_CASE("iridescence: values outside the schema exit with file and JSON pointer") {
    struct Case {
        json extension;
        std::string message;
    };
    const std::string at = "/materials/0/extensions/KHR_materials_iridescence";
    const std::vector<Case> cases = {
        {{{"iridescenceFactor", 1.5}}, at + "/iridescenceFactor: must be in [0, 1] (is 1.5)"},
        {{{"iridescenceFactor", "shiny"}}, at + ": 'iridescenceFactor' must be a number"},
        {{{"iridescenceIor", 0.5}}, at + "/iridescenceIor: must be at least 1 (is 0.5)"},
        {{{"iridescenceThicknessMinimum", -10}},
         at + "/iridescenceThicknessMinimum: must not be negative (is -10)"},
        {{{"iridescenceThicknessMaximum", -1}},
         at + "/iridescenceThicknessMaximum: must not be negative (is -1)"},
        {{{"iridescenceTexture", {{"index", 3}}}},
         "iridescenceTexture: 'index' refers to texture 3, but the file has 1"},
        {json(7), at + ": must be an object"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.extension.dump());
        const std::string err = test::material_import_error(
            {{{"name", "bad"}, {"extensions", {{"KHR_materials_iridescence", c.extension}}}}},
            "iridescence_bad", "bad.gltf");
        CHECK(err.find("bad.gltf: ") != std::string::npos);
        CHECK(err.find(c.message) != std::string::npos);
        if (err.find(c.message) == std::string::npos) MESSAGE(err);
    }
}
