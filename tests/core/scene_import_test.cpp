// Importing the shared assets: counts, texture slots and colour spaces, frames without NaN,
// tangent handedness, and the glTF extras Assimp 5.2.5 misses.
#include <doctest/doctest.h>

#include <algorithm>
#include <set>

#include "core/scene/import.h"
#include "core/scene/legacy_maps.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
using test::texture_name;

namespace {
const TextureData* tex(const Scene& s, const TextureSlot& slot) {
    return slot.valid() ? &s.textures[std::size_t(slot.texture)] : nullptr;
}
void check_common(const Scene& s) {
    CHECK(!s.meshes.empty());
    CHECK(!s.instances.empty());
    CHECK(s.bounds.valid());
    CHECK(!s.lights.empty());
    CHECK(!s.cameras.empty());
    CHECK(test::bad_frames(s) == 0);
    for (const auto& m : s.meshes) {
        CHECK(m.indices.size() % 3 == 0);
        const auto out_of_range =
            std::count_if(m.indices.begin(), m.indices.end(),
                          [&](std::uint32_t i) { return i >= m.vertices.size(); });
        CHECK(out_of_range == 0);
        CHECK(m.material >= 0);
        CHECK(std::size_t(m.material) < s.materials.size());
    }
    for (const auto& t : s.textures) {
        CHECK(!t.image.empty());
        CHECK(t.image.pixel_count() * std::size_t(t.image.channels) ==
              (t.image.is_float ? t.image.f32.size() : t.image.u8.size()));
    }
}
}  // namespace

TEST_CASE("import DamagedHelmet (.gltf and .glb): full glTF PBR set") {
    for (const char* rel : {"damaged_helmet/glTF/DamagedHelmet.gltf",
                            "damaged_helmet/glTF-Binary/DamagedHelmet.glb"}) {
        const auto path = test::asset_or_skip(rel);
        if (path.empty()) continue;  // the other form may still be there
        const Scene s = import_scene(path);
        check_common(s);
        CHECK(s.meshes.size() == 1);
        CHECK(s.materials.size() == 1);
        CHECK(s.textures.size() == 5);
        CHECK(s.triangle_count() == 15452);
        const Material& m = s.materials[0];
        CHECK(m.name == "Material_MR");
        REQUIRE(m.base_color.valid());
        REQUIRE(m.metallic_roughness.valid());
        REQUIRE(m.normal.valid());
        REQUIRE(m.occlusion.valid());
        REQUIRE(m.emissive.valid());
        CHECK(!m.metallic.valid());
        CHECK(!m.roughness.valid());
        CHECK(tex(s, m.base_color)->srgb);
        CHECK(tex(s, m.emissive)->srgb);
        CHECK(!tex(s, m.metallic_roughness)->srgb);
        CHECK(!tex(s, m.normal)->srgb);
        CHECK(!tex(s, m.occlusion)->srgb);
        CHECK(m.emissive_factor == glm::vec3(1.0f));
        CHECK(tex(s, m.base_color)->image.width == 2048);
        if (std::string(rel).find(".gltf") != std::string::npos) {
            CHECK(texture_name(s, m.base_color) == "Default_albedo.jpg");
            CHECK(texture_name(s, m.metallic_roughness) == "Default_metalRoughness.jpg");
            CHECK(texture_name(s, m.occlusion) == "Default_AO.jpg");
        }
        // The node's rotation is kept per instance, not baked: the helmet stands upright.
        REQUIRE(s.instances.size() == 1);
        CHECK(s.instances[0].transform != glm::mat4(1.0f));
        CHECK(s.bounds.extent().y > 1.8f);
        // No lights or cameras in the file: the default rig and an orbit camera.
        CHECK(s.lights.size() == 2);
        CHECK(s.cameras.size() == 1);
        CHECK(s.cameras[0].position.z > s.bounds.max.z);
    }
}

TEST_CASE("import helmet_obj: all six maps in the right slots and colour spaces") {
    const auto path = test::asset_or_skip("helmet_obj/helmet.obj");
    if (path.empty()) return;
    const Scene s = import_scene(path);
    check_common(s);
    REQUIRE(s.materials.size() == 1);
    const Material& m = s.materials[0];
    CHECK(texture_name(s, m.base_color) == "diffuse.jpg");
    CHECK(texture_name(s, m.normal) == "normal.png");
    CHECK(texture_name(s, m.metallic) == "specular.jpg");
    CHECK(texture_name(s, m.roughness) == "roughness.jpg");
    CHECK(texture_name(s, m.occlusion) == "ao.jpg");
    CHECK(texture_name(s, m.emissive) == "emissive.jpg");
    CHECK(!m.metallic_roughness.valid());
    CHECK(tex(s, m.base_color)->srgb);
    CHECK(tex(s, m.emissive)->srgb);
    for (const TextureSlot* t : {&m.normal, &m.metallic, &m.roughness, &m.occlusion})
        CHECK(!tex(s, *t)->srgb);
    // Factors as glTF's DamagedHelmet has them (the .mtl's Kd 0.8 / Ke 0 give way to the maps).
    CHECK(m.base_color_factor == glm::vec4(1.0f));
    CHECK(m.metallic_factor == 1.0f);
    CHECK(m.roughness_factor == 1.0f);
    CHECK(m.emissive_factor == glm::vec3(1.0f));
    CHECK(s.triangle_count() == 15452);

    // Same geometry as the glTF (whose node rotation the OBJ has baked in).
    const auto gltf = test::asset_or_skip("damaged_helmet/glTF/DamagedHelmet.gltf");
    if (gltf.empty()) return;
    const Scene g = import_scene(gltf);
    // The OBJ prints its coordinates (about ±1) to 9 significant digits, so the two differ by
    // the float rounding of the glTF node's rotation, ~1e-7: 1e-5 absolute (was
    // epsilon(1e-3), 1e-3..2e-3 absolute, a visible shift at the helmet's size).
    for (int a = 0; a < 3; ++a) {
        CHECK_ABS(s.bounds.min[a], g.bounds.min[a], 1e-5);
        CHECK_ABS(s.bounds.max[a], g.bounds.max[a], 1e-5);
    }
    // Same default camera, so both render from the same view.
    CHECK(glm::length(s.cameras[0].position - g.cameras[0].position) < 1e-2f);
    // Same uvs: the set of uv0 values (rounded) agrees.
    auto uvs = [](const Scene& sc) {
        std::set<std::pair<int, int>> out;
        for (const auto& v : sc.meshes[0].vertices)
            out.insert({int(std::lround(v.uv0.x * 4096)), int(std::lround(v.uv0.y * 4096))});
        return out;
    };
    const auto su = uvs(s), gu = uvs(g);
    std::size_t common = 0;
    for (const auto& p : su)
        common += gu.count(p);
    CHECK(double(common) / double(su.size()) > 0.99);
}

TEST_CASE("map overrides and forced colour spaces") {
    const auto path = test::asset_or_skip("helmet_obj/helmet.obj");
    if (path.empty()) return;
    ImportOptions o;
    add_map_override(o, "albedo=" + (path.parent_path() / "emissive.jpg").string());
    add_color_space(o, "ao=srgb");
    add_color_space(o, "albedo=linear");
    o.sibling_maps = false;
    const Scene s = import_scene(path, o);
    const Material& m = s.materials[0];
    CHECK(texture_name(s, m.base_color) == "emissive.jpg");
    CHECK(!tex(s, m.base_color)->srgb);
    CHECK(!m.roughness.valid());  // no sibling pickup
    CHECK(!m.occlusion.valid());
    CHECK_THROWS_WITH_AS(add_map_override(o, "glossiness=x.png"),
                         doctest::Contains("unknown map slot 'glossiness'"), SceneError);
    CHECK_THROWS_WITH_AS(add_map_override(o, "albedo"), doctest::Contains("expected SLOT=VALUE"),
                         SceneError);
    CHECK_THROWS_WITH_AS(add_color_space(o, "ao=gamma"),
                         doctest::Contains("expected srgb, linear or auto"), SceneError);
    ImportOptions bad;
    add_map_override(bad, "roughness=/nonexistent/rough.png");
    CHECK_THROWS_WITH_AS(
        import_scene(path, bad),
        doctest::Contains("--map roughness=/nonexistent/rough.png: file not found"), SceneError);
}

TEST_CASE("map names: sibling classification") {
    CHECK(classify_map_name("roughness") == MapSlot::Roughness);
    CHECK(classify_map_name("Default_AO") == MapSlot::Ao);
    CHECK(classify_map_name("ao") == MapSlot::Ao);
    CHECK(classify_map_name("lambert2_metallicRoughness") == MapSlot::MetallicRoughness);
    CHECK(classify_map_name("Default_metalRoughness") == MapSlot::MetallicRoughness);
    CHECK(classify_map_name("Body_BaseColor") == MapSlot::Albedo);
    CHECK(classify_map_name("albedo") == MapSlot::Albedo);
    CHECK(classify_map_name("T_Rock_N") == std::nullopt);
    CHECK(classify_map_name("rock_nrm") == MapSlot::Normal);
    CHECK(classify_map_name("helmet_Emissive") == MapSlot::Emissive);
    CHECK(classify_map_name("Metalness") == MapSlot::Metallic);
    CHECK(classify_map_name("specular") == std::nullopt);
    CHECK(map_name_remainder("Body_Normal_OpenGL") == "body_open_gl");
    CHECK(map_name_remainder("lambert2_baseColor") == "lambert2");
}

TEST_CASE(
    "import NormalTangentMirrorTest: file tangents keep both handednesses, generated ones agree") {
    const auto path =
        test::asset_or_skip("gltf_tests/NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf");
    if (path.empty()) return;
    const Scene file = import_scene(path);
    check_common(file);
    REQUIRE(file.meshes.size() == 1);
    std::size_t pos = 0, neg = 0;
    for (const auto& v : file.meshes[0].vertices)
        (v.tangent.w > 0 ? pos : neg)++;
    MESSAGE("file tangents: " << pos << " w=+1, " << neg << " w=-1");
    CHECK(pos > 100);
    CHECK(neg > 50);  // the mirrored half

    ImportOptions o;
    o.generate_tangents = true;
    const Scene gen = import_scene(path, o);
    CHECK(test::bad_frames(gen) == 0);
    // Compare per position + uv (generation may split vertices).
    std::map<std::tuple<int, int, int, int, int>, glm::vec4> by_key;
    auto key = [](const Vertex& v) {
        return std::make_tuple(int(std::lround(v.position.x * 1e4)),
                               int(std::lround(v.position.y * 1e4)),
                               int(std::lround(v.position.z * 1e4)),
                               int(std::lround(v.uv0.x * 1e4)), int(std::lround(v.uv0.y * 1e4)));
    };
    for (const auto& v : file.meshes[0].vertices)
        by_key[key(v)] = v.tangent;
    std::size_t same_w = 0, close = 0, total = 0;
    for (const auto& v : gen.meshes[0].vertices) {
        auto it = by_key.find(key(v));
        if (it == by_key.end()) continue;
        ++total;
        same_w += (it->second.w == v.tangent.w);
        close += glm::dot(glm::vec3(it->second), glm::vec3(v.tangent)) > 0.9f;
    }
    MESSAGE("generated vs file: " << same_w << "/" << total << " same handedness, " << close
                                  << " within 25 degrees");
    CHECK(total > 1000);
    CHECK(double(same_w) / double(total) > 0.98);
    CHECK(double(close) / double(total) > 0.9);
}

TEST_CASE("import every shared glTF test model: counts, slots, colour spaces, no NaN") {
    struct Case {
        const char* rel;
        std::size_t materials;
        bool base, mr, normal, occlusion, emissive;  // expected on the first textured material
    };
    const Case cases[] = {
        {"gltf_tests/BoxTextured/glTF/BoxTextured.gltf", 1, true, false, false, false, false},
        {"gltf_tests/BoxTextured/glTF-Binary/BoxTextured.glb", 1, true, false, false, false, false},
        {"gltf_tests/BoxTexturedNonPowerOfTwo/glTF/BoxTexturedNonPowerOfTwo.gltf", 1, true, false,
         false, false, false},
        {"gltf_tests/Avocado/glTF/Avocado.gltf", 1, true, true, true, false, false},
        {"gltf_tests/WaterBottle/glTF/WaterBottle.gltf", 1, true, true, true, true, true},
        {"gltf_tests/Suzanne/glTF/Suzanne.gltf", 1, true, true, false, false, false},
        {"gltf_tests/NormalTangentTest/glTF/NormalTangentTest.gltf", 1, true, true, true, true,
         false},
        {"gltf_tests/MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf", 0, false,
         false, false, false, false},
        {"gltf_tests/OrientationTest/glTF/OrientationTest.gltf", 0, false, false, false, false,
         false},
        {"gltf_tests/TextureCoordinateTest/glTF/TextureCoordinateTest.gltf", 0, true, false, false,
         false, false},
        {"gltf_tests/TextureSettingsTest/glTF/TextureSettingsTest.gltf", 0, true, false, false,
         false, false},
        {"gltf_tests/TextureTransformMultiTest/glTF/TextureTransformMultiTest.gltf", 0, true, false,
         false, false, false},
        {"gltf_tests/AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb", 6, true, false, false,
         false, false},
        {"sketchfab_cat/scene.gltf", 2, true, true, true, true,
         false},  // lambert2 uses its MR map as occlusion
        {"sketchfab_sci_fi_case/sci_fi_case.glb", 1, true, true, true, true, true},
    };
    for (const auto& c : cases) {
        const std::string rel = c.rel;
        CAPTURE(rel);
        const auto path = test::asset_or_skip(c.rel);
        if (path.empty()) continue;
        const Scene s = import_scene(path);
        check_common(s);
        MESSAGE(c.rel << ": " << s.meshes.size() << " meshes, " << s.instances.size()
                      << " instances, " << s.materials.size() << " materials, " << s.textures.size()
                      << " textures, " << s.triangle_count() << " triangles, " << s.warnings.size()
                      << " warnings");
        // No warning beyond the feature report (issue 16: TextureTransformMultiTest also uses
        // KHR_materials_unlit and KHR_materials_clearcoat, which Facet shades now).
        std::size_t reported = 0;
        for (const auto& f : s.features)
            reported += f.support != Support::Supported && !f.quiet;
        CHECK(s.warnings.size() == reported);
        if (c.materials) CHECK(s.materials.size() == c.materials);
        const Material* m = nullptr;
        for (const auto& mm : s.materials)
            if (mm.base_color.valid() || mm.metallic_roughness.valid()) {
                m = &mm;
                break;
            }
        if (!c.base && !c.mr) continue;
        REQUIRE(m);
        CHECK(m->base_color.valid() == c.base);
        CHECK(m->metallic_roughness.valid() == c.mr);
        CHECK(m->normal.valid() == c.normal);
        CHECK(m->occlusion.valid() == c.occlusion);
        CHECK(m->emissive.valid() == c.emissive);
        if (m->base_color.valid()) CHECK(tex(s, m->base_color)->srgb);
        if (m->emissive.valid()) CHECK(tex(s, m->emissive)->srgb);
        if (m->metallic_roughness.valid()) CHECK(!tex(s, m->metallic_roughness)->srgb);
        if (m->normal.valid()) CHECK(!tex(s, m->normal)->srgb);
        if (m->occlusion.valid()) CHECK(!tex(s, m->occlusion)->srgb);
    }
}

TEST_CASE("glTF extras: emissive strength, texture transforms, alpha modes, texCoord sets") {
    if (auto p =
            test::asset_or_skip("gltf_tests/EmissiveStrengthTest/glTF/EmissiveStrengthTest.gltf");
        !p.empty()) {
        const Scene s = import_scene(p);
        std::map<std::string, float> strength;
        for (const auto& m : s.materials)
            strength[m.name] = m.emissive_strength;
        CHECK(strength["Emit1"] == 1.0f);
        CHECK(strength["Emit2"] == 2.0f);
        CHECK(strength["Emit4"] == 4.0f);
        CHECK(strength["Emit8"] == 8.0f);
        CHECK(strength["Emit16"] == 16.0f);
    }
    if (auto p =
            test::asset_or_skip("gltf_tests/TextureTransformTest/glTF/TextureTransformTest.gltf");
        !p.empty()) {
        const Scene s = import_scene(p);
        std::map<std::string, glm::mat3> xf;
        for (const auto& m : s.materials)
            xf[m.name] = m.base_color.uv_transform;
        const glm::vec3 uv(0.25f, 0.25f, 1.0f);
        CHECK(glm::vec2(xf["Offset U"] * uv) == glm::vec2(0.75f, 0.25f));
        CHECK(glm::vec2(xf["Offset V"] * uv) == glm::vec2(0.25f, 0.75f));
        const glm::vec2 scaled(xf["Scale"] * uv);
        CHECK_REL(scaled.x, 0.375, 1e-6);
        CHECK_REL(scaled.y, 0.375, 1e-6);
        CHECK(xf["Correct"] == glm::mat3(1.0f));
        // Rotation: counter-clockwise with v down: (1, 0) → (cos, -sin).
        const glm::vec3 r = xf["Rotation"] * glm::vec3(1, 0, 1);
        CHECK_REL(r.x, std::cos(0.3926991), 1e-6);
        CHECK_REL(r.y, -std::sin(0.3926991), 1e-6);
    }
    if (auto p =
            test::asset_or_skip("gltf_tests/AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb");
        !p.empty()) {
        const Scene s = import_scene(p);
        std::map<std::string, const Material*> by;
        for (const auto& m : s.materials)
            by[m.name] = &m;
        REQUIRE(by.count("MatBlend"));
        CHECK(by["MatBlend"]->alpha_mode == AlphaMode::Blend);
        CHECK(by["MatOpaque"]->alpha_mode == AlphaMode::Opaque);
        CHECK(by["MatCutoff75"]->alpha_mode == AlphaMode::Mask);
        // Read from the file (or the spec's default 0.5): exact.
        CHECK(by["MatCutoff75"]->alpha_cutoff == 0.75f);
        CHECK(by["MatCutoff25"]->alpha_cutoff == 0.25f);
        CHECK(by["MatCutoffDefault"]->alpha_cutoff == 0.5f);

        CHECK(by["MatOpaque"]->double_sided);
        // The same embedded image used by five materials loads once.
        std::set<int> base;
        for (const auto& n :
             {"MatBlend", "MatOpaque", "MatCutoff75", "MatCutoff25", "MatCutoffDefault"})
            base.insert(by[n]->base_color.texture);
        CHECK(base.size() == 1);
        CHECK(s.textures[std::size_t(*base.begin())].source.find("<embedded") == 0);
    }
    if (auto p = test::asset_or_skip("sketchfab_cat/scene.gltf"); !p.empty()) {
        const Scene s = import_scene(p);
        CHECK(s.materials[0].name == "lambert2");
        CHECK(s.materials[0].alpha_mode == AlphaMode::Blend);
        CHECK(s.materials[0].double_sided);
        CHECK(s.meshes.size() == 44);
    }
}

TEST_CASE("import from memory: a .glb with embedded textures") {
    const auto path = test::asset_or_skip("gltf_tests/BoxTextured/glTF-Binary/BoxTextured.glb");
    if (path.empty()) return;
    std::ifstream in(path, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
    const Scene s = import_scene_from_memory(bytes, "glb");
    check_common(s);
    CHECK(s.source == "<memory>.glb");
    CHECK(s.textures.size() == 1);
    CHECK(s.textures[0].image.width == 256);
}
