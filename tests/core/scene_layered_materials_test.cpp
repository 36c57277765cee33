// KHR_materials_ior, _specular, _clearcoat and _sheen on import: factors and textures (texCoord,
// KHR_texture_transform) into Material, the extensions' defaults, values outside the extensions'
// ranges refused with the file and JSON pointer, and the feature report (supported, not warned).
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
    return test::material_import_error(materials, "layered_bad", name);
}

using test::material_named;

}  // namespace

TEST_CASE("layered materials: factors and textures of ior, specular, clearcoat and sheen import") {
    const json tex0 = {{"index", 0}};
    const json tex1 = {{"index", 0}, {"texCoord", 1}};
    const json moved = {
        {"index", 0},
        {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.25}}, {"scale", {2, 2}}}}}}};
    const json materials = {
        {{"name", "plain"}},
        {{"name", "all"},
         {"extensions",
          {{"KHR_materials_ior", {{"ior", 1.8}}},
           {"KHR_materials_specular",
            {{"specularFactor", 0.3},
             {"specularColorFactor", {2.0, 0.5, 0.25}},
             {"specularTexture", tex0},
             {"specularColorTexture", tex1}}},
           {"KHR_materials_clearcoat",
            {{"clearcoatFactor", 0.7},
             {"clearcoatRoughnessFactor", 0.2},
             {"clearcoatTexture", moved},
             {"clearcoatRoughnessTexture", tex0},
             {"clearcoatNormalTexture", {{"index", 0}, {"scale", 0.5}}}}},
           {"KHR_materials_sheen",
            {{"sheenColorFactor", {0.9, 0.4, 0.1}},
             {"sheenRoughnessFactor", 0.6},
             {"sheenColorTexture", tex1},
             {"sheenRoughnessTexture", tex0}}}}}},
        {{"name", "empty objects"},
         {"extensions",
          {{"KHR_materials_ior", json::object()},
           {"KHR_materials_specular", json::object()},
           {"KHR_materials_clearcoat", json::object()},
           {"KHR_materials_sheen", json::object()}}}},
        {{"name", "ior 0"}, {"extensions", {{"KHR_materials_ior", {{"ior", 0}}}}}}};
    test::GltfWriter w = writer(materials);
    w.doc["extensionsUsed"] = {"KHR_materials_ior", "KHR_materials_specular",
                               "KHR_materials_clearcoat", "KHR_materials_sheen",
                               "KHR_texture_transform"};
    const Scene s = import_scene(w.write(test::temp_dir("layered_import"), "layered.gltf"));

    const Material* plain = material_named(s, "plain");
    REQUIRE(plain);
    CHECK(plain->ior == 1.5f);
    CHECK(plain->specular_strength == 1.0f);
    CHECK(plain->specular_color == glm::vec3(1.0f));
    CHECK(plain->clearcoat_factor == 0.0f);
    CHECK(plain->sheen_color == glm::vec3(0.0f));
    CHECK(!plain->uses_specular_ext());
    CHECK(!plain->uses_clearcoat());
    CHECK(!plain->uses_sheen());

    const Material* all = material_named(s, "all");
    REQUIRE(all);
    CHECK(all->ior == doctest::Approx(1.8f));
    CHECK(all->specular_strength == doctest::Approx(0.3f));
    CHECK(all->specular_color == glm::vec3(2.0f, 0.5f, 0.25f));
    CHECK(all->clearcoat_factor == doctest::Approx(0.7f));
    CHECK(all->clearcoat_roughness == doctest::Approx(0.2f));
    CHECK(all->clearcoat_normal_scale == doctest::Approx(0.5f));
    CHECK(all->sheen_color == glm::vec3(0.9f, 0.4f, 0.1f));
    CHECK(all->sheen_roughness == doctest::Approx(0.6f));
    CHECK(all->uses_specular_ext());
    CHECK(all->uses_clearcoat());
    CHECK(all->uses_sheen());
    for (const TextureSlot* ts :
         {&all->specular_texture, &all->specular_color_texture, &all->clearcoat_texture,
          &all->clearcoat_roughness_texture, &all->clearcoat_normal_texture,
          &all->sheen_color_texture, &all->sheen_roughness_texture})
        CHECK(ts->valid());
    // Colour maps upload as sRGB, the others linear.
    CHECK(s.textures[std::size_t(all->specular_color_texture.texture)].srgb);
    CHECK(s.textures[std::size_t(all->sheen_color_texture.texture)].srgb);
    CHECK(!s.textures[std::size_t(all->specular_texture.texture)].srgb);
    CHECK(!s.textures[std::size_t(all->clearcoat_normal_texture.texture)].srgb);
    CHECK(!s.textures[std::size_t(all->sheen_roughness_texture.texture)].srgb);
    // texCoord 1 goes to uv slot 1; the transform is the slot's.
    CHECK(all->specular_color_texture.uv_set == 1);
    CHECK(all->sheen_color_texture.uv_set == 1);
    CHECK(all->specular_texture.uv_set == 0);
    const glm::vec3 uv = all->clearcoat_texture.uv_transform * glm::vec3(0.5f, 0.5f, 1.0f);
    CHECK(uv.x == doctest::Approx(1.5f));
    CHECK(uv.y == doctest::Approx(1.25f));
    CHECK(all->specular_texture.uv_transform == glm::mat3(1.0f));

    // Empty extension objects are the defaults: they shade as plain metallic-roughness.
    const Material* empty = material_named(s, "empty objects");
    REQUIRE(empty);
    CHECK(empty->ior == 1.5f);
    CHECK(empty->specular_strength == 1.0f);
    CHECK(empty->clearcoat_factor == 0.0f);
    CHECK(empty->sheen_roughness == 0.0f);
    CHECK(!empty->uses_specular_ext());
    CHECK(!empty->uses_clearcoat());
    CHECK(!empty->uses_sheen());
    const Material* zero = material_named(s, "ior 0");
    REQUIRE(zero);
    CHECK(zero->ior == 0.0f);
    CHECK(zero->uses_specular_ext());

    // Reported as supported, and not warned about.
    for (const char* ext : {"KHR_materials_ior", "KHR_materials_specular",
                            "KHR_materials_clearcoat", "KHR_materials_sheen"}) {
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
    "layered materials: values outside the extensions' ranges exit with file and JSON pointer") {
    struct Case {
        json extensions;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{{"KHR_materials_ior", {{"ior", 0.5}}}},
         "/materials/0/extensions/KHR_materials_ior/ior: must be 0 or at least 1 (is 0.5)"},
        {{{"KHR_materials_ior", {{"ior", "glass"}}}},
         "/materials/0/extensions/KHR_materials_ior: 'ior' must be a number"},
        {{{"KHR_materials_specular", {{"specularFactor", 1.5}}}},
         "/materials/0/extensions/KHR_materials_specular/specularFactor: must be in [0, 1] (is "
         "1.5)"},
        {{{"KHR_materials_specular", {{"specularColorFactor", {1, -1, 1}}}}},
         "/materials/0/extensions/KHR_materials_specular/specularColorFactor/1: must not be "
         "negative (is -1)"},
        {{{"KHR_materials_specular", {{"specularColorFactor", {1, 1}}}}},
         "/materials/0/extensions/KHR_materials_specular: 'specularColorFactor' must be an array "
         "of 3 numbers"},
        {{{"KHR_materials_clearcoat", {{"clearcoatFactor", -0.25}}}},
         "/materials/0/extensions/KHR_materials_clearcoat/clearcoatFactor: must be in [0, 1] (is "
         "-0.25)"},
        {{{"KHR_materials_clearcoat", {{"clearcoatRoughnessFactor", 2}}}},
         "/materials/0/extensions/KHR_materials_clearcoat/clearcoatRoughnessFactor: must be in [0, "
         "1] (is 2)"},
        {{{"KHR_materials_clearcoat", {{"clearcoatTexture", {{"index", 4}}}}}},
         "material 0.clearcoatTexture: 'index' refers to texture 4, but the file has 1"},
        {{{"KHR_materials_sheen", {{"sheenColorFactor", {0.5, 1.5, 0}}}}},
         "/materials/0/extensions/KHR_materials_sheen/sheenColorFactor/1: must be in [0, 1] (is "
         "1.5)"},
        {{{"KHR_materials_sheen", {{"sheenRoughnessFactor", -1}}}},
         "/materials/0/extensions/KHR_materials_sheen/sheenRoughnessFactor: must be in [0, 1] (is "
         "-1)"},
        {{{"KHR_materials_sheen", 3}},
         "/materials/0/extensions/KHR_materials_sheen: must be an object"},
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
