// Importing glTF material extensions: KHR_materials_pbrSpecularGlossiness (factors, textures,
// colour spaces; no longer refused when required), KHR_materials_unlit, KHR_materials_variants
// (names, per-mesh mappings, materials only a variant uses built from the JSON), and the errors
// for malformed ones.
#include <doctest/doctest.h>

#include <map>

#include "core/scene/import.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

const std::string kMore = "gltf_khronos_more/";

std::map<std::string, const Material*> by_name(const Scene& s) {
    std::map<std::string, const Material*> out;
    for (const auto& m : s.materials)
        out[m.name] = &m;
    return out;
}

// A one-triangle glTF (uv 0 everywhere) whose material 0 is `material`, with `extra` members at
// the top level and `prim_ext` as the primitive's extensions ("" for none).
std::string triangle_gltf(const std::string& materials, const std::string& extra = "",
                          const std::string& prim_ext = "") {
    return R"({"asset":{"version":"2.0"},)" + extra + R"("scene":0,"scenes":[{"nodes":[0]}],
"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0)" +
           (prim_ext.empty() ? "" : R"(,"extensions":)" + prim_ext) + R"(}]}],"materials":)" +
           materials + R"(,
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
"bufferViews":[{"buffer":0,"byteLength":36}],
"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
}

std::string load_error(const fs::path& p) {
    try {
        import_scene(p);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("import SpecGlossVsMetalRough: specular-glossiness loads (required, no longer refused)") {
    const auto p = test::asset_or_skip(kMore + "SpecGlossVsMetalRough/SpecGlossVsMetalRough.gltf");
    if (p.empty()) return;
    const Scene s = import_scene(p);  // extensionsRequired names it: must not throw
    auto m = by_name(s);
    REQUIRE(m.count("BottleMat_SpecGloss"));
    REQUIRE(m.count("BottleMat_MR"));
    const Material& sg = *m["BottleMat_SpecGloss"];
    CHECK(sg.shading == ShadingModel::SpecularGlossiness);
    CHECK(test::texture_name(s, sg.base_color) == "WaterBottle_diffuse.png");
    CHECK(test::texture_name(s, sg.specular_glossiness) == "WaterBottle_specularGlossiness.png");
    CHECK(s.textures[std::size_t(sg.base_color.texture)].srgb);
    CHECK(s.textures[std::size_t(sg.specular_glossiness.texture)].srgb);  // rgb sRGB, alpha linear
    CHECK(!sg.metallic_roughness.valid());
    CHECK(sg.specular_factor == glm::vec3(1.0f));  // the extension's defaults
    CHECK(sg.glossiness_factor == 1.0f);
    CHECK(sg.base_color_factor == glm::vec4(1.0f));
    CHECK(test::texture_name(s, sg.normal) == "WaterBottle_normal.png");
    CHECK(m["BottleMat_MR"]->shading == ShadingModel::MetallicRoughness);
    CHECK(test::texture_name(s, m["BottleMat_MR"]->metallic_roughness) ==
          "WaterBottle_roughnessMetallic.png");
    // The label: specularFactor [0, 0, 0], glossinessFactor 0, the diffuse texture.
    REQUIRE(m.count("Label Material SpecGloss"));
    const Material& label = *m["Label Material SpecGloss"];
    CHECK(label.shading == ShadingModel::SpecularGlossiness);
    CHECK(label.specular_factor == glm::vec3(0.0f));
    CHECK(label.glossiness_factor == 0.0f);
    CHECK(label.base_color.valid());
    // Supported now: no warning, nothing in the ignored list.
    for (const auto& f : s.features)
        if (f.name == "KHR_materials_pbrSpecularGlossiness") {
            CHECK(f.support == Support::Supported);
            CHECK(f.required_index == 0);
        }
    CHECK(ignored_suffix(s.features).find("SpecularGlossiness") == std::string::npos);
}

TEST_CASE("import UnlitTest: both materials unlit with their base colours") {
    const auto p = test::asset_or_skip(kMore + "UnlitTest/UnlitTest.gltf");
    if (p.empty()) return;
    const Scene s = import_scene(p);
    auto m = by_name(s);
    REQUIRE(m.count("Orange"));
    REQUIRE(m.count("Blue"));
    CHECK(m["Orange"]->shading == ShadingModel::Unlit);
    CHECK(m["Blue"]->shading == ShadingModel::Unlit);
    CHECK_REL(m["Orange"]->base_color_factor.g, 0.217637640824031, 1e-6);
    CHECK(m["Blue"]->base_color_factor.b == 1.0f);
    CHECK(s.warnings.empty());
}

TEST_CASE("glTF specular-glossiness and unlit from JSON: factors exact, bad values named") {
    const fs::path dir = test::temp_dir("scene_materials");
    const fs::path p = dir / "sg.gltf";
    test::write_text(
        p, triangle_gltf(R"([{"name":"sg","pbrMetallicRoughness":{"baseColorFactor":[0,1,0,1]},
        "extensions":{"KHR_materials_pbrSpecularGlossiness":{"diffuseFactor":[0.5,0.25,0.125,0.75],
        "specularFactor":[0.9,0.6,0.2],"glossinessFactor":0.3}}}])",
                         R"("extensionsUsed":["KHR_materials_pbrSpecularGlossiness"],
        "extensionsRequired":["KHR_materials_pbrSpecularGlossiness"],)"));
    const Scene s = import_scene(p);
    REQUIRE(s.materials.size() == 1);
    const Material& m = s.materials[0];
    CHECK(m.shading == ShadingModel::SpecularGlossiness);
    CHECK(m.base_color_factor ==
          glm::vec4(0.5f, 0.25f, 0.125f, 0.75f));  // diffuseFactor, not the fallback
    CHECK(m.specular_factor == glm::vec3(0.9f, 0.6f, 0.2f));
    CHECK(m.glossiness_factor == 0.3f);

    const fs::path u = dir / "unlit.gltf";
    test::write_text(
        u, triangle_gltf(R"([{"pbrMetallicRoughness":{"baseColorFactor":[0.2,0.4,0.6,0.5]},
        "alphaMode":"BLEND","extensions":{"KHR_materials_unlit":{}}}])"));
    const Scene su = import_scene(u);
    CHECK(su.materials[0].shading == ShadingModel::Unlit);
    CHECK(su.materials[0].alpha_mode == AlphaMode::Blend);
    CHECK(su.materials[0].base_color_factor == glm::vec4(0.2f, 0.4f, 0.6f, 0.5f));

    struct Bad {
        std::string materials, error;
    };
    const Bad bad[] = {
        {R"([{"extensions":{"KHR_materials_pbrSpecularGlossiness":{"glossinessFactor":1.5}}}])",
         ": material 0.KHR_materials_pbrSpecularGlossiness: 'glossinessFactor' must be in [0, 1] "
         "(is 1.5)"},
        {R"([{"extensions":{"KHR_materials_pbrSpecularGlossiness":{"specularFactor":[1,1]}}}])",
         ": material 0.KHR_materials_pbrSpecularGlossiness: 'specularFactor' must be an array of 3 "
         "numbers"},
        {R"([{"extensions":{"KHR_materials_pbrSpecularGlossiness":[]}}])",
         ": material 0.KHR_materials_pbrSpecularGlossiness must be an object"},
        {R"([{"extensions":{"KHR_materials_unlit":true}}])",
         ": material 0.extensions: 'KHR_materials_unlit' must be an object"},
    };
    for (const auto& b : bad) {
        CAPTURE(b.materials);
        const fs::path q = dir / "bad.gltf";
        test::write_text(q, triangle_gltf(b.materials));
        CHECK(load_error(q) == q.string() + b.error);
    }
}

TEST_CASE("import MaterialsVariantsShoe: three variants, each a material of its own") {
    const auto p = test::asset_or_skip(kMore + "MaterialsVariantsShoe/MaterialsVariantsShoe.gltf");
    if (p.empty()) return;
    const Scene s = import_scene(p);
    REQUIRE(s.variants.size() == 3);
    CHECK(s.variants[0].name == "midnight");
    CHECK(s.variants[1].name == "beach");
    CHECK(s.variants[2].name == "street");
    CHECK(s.find_variant("beach") == 1);
    CHECK(s.find_variant("nope") == -1);
    CHECK(s.variant == -1);
    REQUIRE(s.meshes.size() == 1);
    const MeshData& mesh = s.meshes[0];
    REQUIRE(mesh.variant_materials.size() == 3);
    // midnight is the default material (0); beach and street only a variant uses: built from
    // the JSON, with their own base colour image and the shared maps.
    CHECK(s.mesh_material(0, 0) == mesh.material);
    const Material& def = s.materials[std::size_t(mesh.material)];
    CHECK(test::texture_name(s, def.base_color) == "diffuseMidnight.jpg");
    const char* expect[] = {"diffuseMidnight.jpg", "diffuseBeach.jpg", "diffuseStreet.jpg"};
    for (int v = 0; v < 3; ++v) {
        CAPTURE(v);
        const Material& m = s.materials[std::size_t(s.mesh_material(0, v))];
        CHECK(test::texture_name(s, m.base_color) == expect[v]);
        CHECK(s.textures[std::size_t(m.base_color.texture)].srgb);
        CHECK(test::texture_name(s, m.metallic_roughness) == "occlusionRougnessMetalness.jpg");
        CHECK(test::texture_name(s, m.normal) == "normal.jpg");
        CHECK(test::texture_name(s, m.occlusion) == "occlusionRougnessMetalness.jpg");
        CHECK(!s.textures[std::size_t(m.metallic_roughness.texture)].srgb);
    }
    CHECK(s.mesh_material(0, -1) == mesh.material);
    CHECK(s.materials.size() == 3);
    for (const auto& f : s.features)
        if (f.name == "KHR_materials_variants") CHECK(f.support == Support::Supported);
    CHECK(s.warnings.empty());
}

TEST_CASE("glTF KHR_materials_variants from JSON: data-uri images, unmapped variants, errors") {
    const fs::path dir = test::temp_dir("scene_variants");
    // A 1x1 PNG (red) as a data: uri, used only by variant "b"'s material.
    const std::string png =
        "data:image/"
        "png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAIAAACQd1PeAAAADElEQVR4nGP4z8AAAAMBAQDJ/"
        "pLvAAAAAElFTkSuQmCC";
    const std::string materials =
        R"([{"name":"plain"},{"name":"red","pbrMetallicRoughness":{"baseColorTexture":{"index":0},
        "metallicFactor":0.25,"roughnessFactor":0.5},"doubleSided":true,"alphaMode":"MASK","alphaCutoff":0.3}])";
    const std::string images = R"("images":[{"uri":")" + png + R"("}],"textures":[{"source":0}],)";
    const std::string top =
        R"("extensionsUsed":["KHR_materials_variants"],"extensions":{"KHR_materials_variants":
        {"variants":[{"name":"a"},{"name":"b"}]}},)" +
        images;
    const fs::path p = dir / "v.gltf";
    test::write_text(
        p, triangle_gltf(
               materials, top,
               R"({"KHR_materials_variants":{"mappings":[{"material":1,"variants":[1]}]}})"));
    const Scene s = import_scene(p);
    REQUIRE(s.variants.size() == 2);
    REQUIRE(s.meshes[0].variant_materials.size() == 2);
    CHECK(s.meshes[0].variant_materials[0] == -1);  // "a" maps nothing: the default stays
    CHECK(s.mesh_material(0, 0) == s.meshes[0].material);
    const Material& red = s.materials[std::size_t(s.mesh_material(0, 1))];
    CHECK(red.name == "red");
    CHECK(red.metallic_factor == 0.25f);
    CHECK(red.roughness_factor == 0.5f);
    CHECK(red.double_sided);
    CHECK(red.alpha_mode == AlphaMode::Mask);
    CHECK(red.alpha_cutoff == 0.3f);
    REQUIRE(red.base_color.valid());
    const Image& img = s.textures[std::size_t(red.base_color.texture)].image;
    REQUIRE(img.width == 1);
    CHECK(int(img.u8[0]) == 255);  // red
    CHECK(int(img.u8[1]) == 0);

    struct Bad {
        std::string top, prim, error;
    };
    const std::string ptr = ": /meshes/0/primitives/0/extensions/KHR_materials_variants";
    const Bad bad[] = {
        {top, R"({"KHR_materials_variants":{"mappings":[{"material":5,"variants":[0]}]}})",
         ptr + "/mappings/0/material: material 5 does not exist (the file has 2)"},
        {top, R"({"KHR_materials_variants":{"mappings":[{"material":1,"variants":[2]}]}})",
         ptr + "/mappings/0/variants/0: variant 2 does not exist (the file has 2)"},
        {top, R"({"KHR_materials_variants":{"mappings":{}}})", ptr + "/mappings: must be an array"},
        {images, R"({"KHR_materials_variants":{"mappings":[]}})",
         ptr + ": maps variants, but /extensions/KHR_materials_variants/variants lists none"},
        {R"("extensions":{"KHR_materials_variants":{"variants":[{"name":""}]}},)" + images, "",
         ": /extensions/KHR_materials_variants/variants/0: must be an object with a non-empty "
         "'name'"},
    };
    for (const auto& b : bad) {
        CAPTURE(b.error);
        const fs::path q = dir / "bad.gltf";
        test::write_text(q, triangle_gltf(materials, b.top, b.prim));
        CHECK(load_error(q) == q.string() + b.error);
    }
}
