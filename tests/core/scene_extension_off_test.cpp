// turn_off_extension (`facet render --ignore-extension NAME`, applied after import): the named
// material extension's fields go back to its defaults on every material (factors and textures),
// the other extensions stay, the feature report names it as turned off (the warning with the file,
// the summary's "ignored:"), a name the file does not use is a warning, and every switchable
// extension resets what its lobe variant reads.
#include <stdexcept>

#include <doctest/doctest.h>

#include "core/scene/extension_off.h"
#include "core/scene/import.h"
#include "tests/core/gltf_test_writer.h"
#include "tests/core/material_test_writer.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using nlohmann::json;

namespace {

test::GltfWriter velvet_coat() {
    const json tex = {{"index", 0}};
    const json materials = {
        {{"name", "velvet coat"},
         {"extensions",
          {{"KHR_materials_sheen",
            {{"sheenColorFactor", {0.9, 0.4, 0.1}},
             {"sheenRoughnessFactor", 0.6},
             {"sheenColorTexture", tex},
             {"sheenRoughnessTexture", tex}}},
           {"KHR_materials_clearcoat", {{"clearcoatFactor", 0.7}, {"clearcoatTexture", tex}}}}}}};
    test::GltfWriter w = test::one_triangle_per_material(materials);
    w.doc["extensionsUsed"] = {"KHR_materials_sheen", "KHR_materials_clearcoat"};
    return w;
}

const FileFeature* feature(const Scene& s, const std::string& name) {
    for (const auto& f : s.features)
        if (f.name == name) return &f;
    return nullptr;
}

bool has_warning(const Scene& s, const std::string& text) {
    for (const auto& w : s.warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST_CASE("--ignore-extension: the extension's defaults on every material, the others kept, "
          "reported by name") {
    const auto path = velvet_coat().write(test::temp_dir("extension_off"), "velvet.gltf");
    const Scene with = import_scene(path);
    REQUIRE(with.materials.size() == 1);
    CHECK(with.materials[0].uses_sheen());
    CHECK(with.materials[0].sheen_color_texture.valid());
    REQUIRE(feature(with, "KHR_materials_sheen"));
    CHECK(feature(with, "KHR_materials_sheen")->support == Support::Supported);

    Scene without = import_scene(path);
    const std::string warning = turn_off_extension(without, "KHR_materials_sheen");
    const Material& m = without.materials[0];
    CHECK(!m.uses_sheen());
    CHECK(m.sheen_color == glm::vec3(0.0f));
    CHECK(m.sheen_roughness == 0.0f);
    CHECK(!m.sheen_color_texture.valid());
    CHECK(!m.sheen_roughness_texture.valid());
    // The coat stays as the file says.
    CHECK(m.uses_clearcoat());
    CHECK(m.clearcoat_factor == doctest::Approx(0.7f));
    CHECK(m.clearcoat_texture.valid());

    const FileFeature* f = feature(without, "KHR_materials_sheen");
    REQUIRE(f);
    CHECK(f->support == Support::Ignored);
    const std::string name = path.string();
    CHECK(warning == name + ": extension KHR_materials_sheen (1 material) is turned off "
                            "(--ignore-extension): rendered without sheen");
    CHECK(has_warning(without, warning));
    CHECK(ignored_suffix(without.features) == "; ignored: KHR_materials_sheen");
    CHECK(feature(without, "KHR_materials_clearcoat")->support == Support::Supported);
}

TEST_CASE("--ignore-extension: a name the file does not use warns and changes nothing") {
    const auto path = velvet_coat().write(test::temp_dir("extension_off_names"), "velvet.gltf");
    Scene s = import_scene(path);
    CHECK(turn_off_extension(s, "KHR_materials_iridescence") ==
          path.string() +
              ": --ignore-extension KHR_materials_iridescence: the file does not use it");
    CHECK(s.materials[0].uses_sheen());
    CHECK(s.materials[0].uses_clearcoat());
    CHECK(!feature(s, "KHR_materials_iridescence"));
    CHECK(!is_switchable_extension("KHR_texture_transform"));
    CHECK(is_switchable_extension("KHR_materials_volume"));
    CHECK(switchable_extensions().size() == 9);
    CHECK_THROWS_AS(turn_off_extension(s, "KHR_texture_transform"), std::invalid_argument);
}

TEST_CASE("--ignore-extension: every switchable extension resets to a default Material's fields") {
    Scene s;
    Material m;
    m.ior = 1.8f;
    m.specular_strength = 0.3f;
    m.specular_color = glm::vec3(0.5f);
    m.clearcoat_factor = 1.0f;
    m.sheen_color = glm::vec3(1.0f);
    m.transmission_factor = 1.0f;
    m.thickness_factor = 2.0f;
    m.attenuation_distance = 0.5f;
    m.attenuation_color = glm::vec3(0.2f);
    m.iridescence_factor = 1.0f;
    m.anisotropy_strength = 0.8f;
    m.emissive_strength = 4.0f;
    s.materials.push_back(m);
    for (const auto& name : switchable_extensions()) {
        FileFeature f;
        f.kind = "extension";
        f.name = name;
        f.support = Support::Supported;
        s.features.push_back(f);
        CHECK(turn_off_extension(s, name).find("is turned off (--ignore-extension)") !=
              std::string::npos);
    }
    const Material& r = s.materials[0];
    CHECK(!r.uses_specular_ext());
    CHECK(!r.uses_clearcoat());
    CHECK(!r.uses_sheen());
    CHECK(!r.uses_transmission());
    CHECK(!r.uses_iridescence());
    CHECK(!r.uses_anisotropy());
    CHECK(r.thickness_factor == 0.0f);
    CHECK(r.attenuation_distance == Material{}.attenuation_distance);
    CHECK(r.attenuation_color == glm::vec3(1.0f));
    CHECK(r.emissive_strength == 1.0f);
    for (const auto& f : s.features)
        CHECK(f.support == Support::Ignored);
}
