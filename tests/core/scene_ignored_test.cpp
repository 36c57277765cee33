// Issue 16 "nothing dropped in silence": the importer's per-file report of what Facet ignores.
#include <doctest/doctest.h>

#include <algorithm>

#include "core/scene/import.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

const std::string kMore = "gltf_khronos_more/";

const FileFeature* find(const Scene& s, const std::string& kind, const std::string& name) {
    for (const auto& f : s.features)
        if (f.kind == kind && f.name == name) return &f;
    return nullptr;
}

int entries(const Scene& s, const std::string& kind, const std::string& name) {
    return int(std::count_if(s.features.begin(), s.features.end(), [&](const FileFeature& f) {
        return f.kind == kind && f.name == name;
    }));
}

// The warnings naming `text` (each feature is warned about once per file).
int warned(const Scene& s, const std::string& text) {
    return int(std::count_if(s.warnings.begin(), s.warnings.end(), [&](const std::string& w) {
        return w.find(text) != std::string::npos;
    }));
}

Scene load(const fs::path& p, bool allow = false) {
    ImportOptions o;
    o.allow_unsupported = allow;
    return import_scene(p, o);
}

// A one-triangle glTF with `extra` JSON members spliced into the top level.
std::string triangle_gltf(const std::string& extra) {
    return R"({"asset":{"version":"2.0"},)" + extra + R"("scene":0,"scenes":[{"nodes":[0]}],
"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
"bufferViews":[{"buffer":0,"byteLength":36}],
"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
}

}  // namespace

TEST_CASE(
    "ignored features: SheenChair reports KHR_materials_sheen and its variants as supported") {
    const auto p = test::asset_or_skip(kMore + "SheenChair/SheenChair.gltf");
    if (p.empty()) return;
    const Scene s = load(p);
    for (const char* ext : {"KHR_materials_sheen", "KHR_materials_variants"}) {
        CAPTURE(ext);
        CHECK(entries(s, "extension", ext) == 1);
        REQUIRE(find(s, "extension", ext));
        CHECK(find(s, "extension", ext)->support == Support::Supported);
        CHECK(warned(s, ext) == 0);
    }
    CHECK(!s.variants.empty());
    CHECK(find(s, "extension", "KHR_materials_sheen")->unit == "materials");
    CHECK(find(s, "extension", "KHR_materials_sheen")->count > 0);
    CHECK(find(s, "extension", "KHR_texture_transform")->support == Support::Supported);
    CHECK(warned(s, "KHR_texture_transform") == 0);
    CHECK(ignored_suffix(s.features).empty());
    // The velvet is read: sheen colour and roughness of the fabric.
    bool sheen = false;
    for (const Material& m : s.materials)
        sheen = sheen || m.uses_sheen();
    CHECK(sheen);
}

TEST_CASE(
    "ignored features: IridescenceLamp's iridescence, transmission and volume are supported") {
    const auto p = test::asset_or_skip(kMore + "IridescenceLamp/IridescenceLamp.gltf");
    if (p.empty()) return;
    const Scene s = load(p);
    CHECK(ignored_suffix(s.features).empty());
    bool film = false;
    for (const Material& m : s.materials)
        film = film || m.uses_iridescence();
    CHECK(film);
    for (const char* ext :
         {"KHR_materials_iridescence", "KHR_materials_transmission", "KHR_materials_volume"}) {
        CAPTURE(ext);
        REQUIRE(find(s, "extension", ext));
        CHECK(find(s, "extension", ext)->support == Support::Supported);
        CHECK(warned(s, ext) == 0);
    }
}

TEST_CASE(
    "ignored features: ToyCar's transmission, sheen and clearcoat are supported: nothing ignored") {
    const auto p = test::asset_or_skip(kMore + "ToyCar/ToyCar.gltf");
    if (p.empty()) return;
    const Scene s = load(p);
    CHECK(ignored_suffix(s.features).empty());
    for (const char* ext :
         {"KHR_materials_sheen", "KHR_materials_clearcoat", "KHR_materials_transmission"}) {
        CAPTURE(ext);
        CHECK(find(s, "extension", ext)->support == Support::Supported);
        CHECK(warned(s, ext) == 0);
    }
}

TEST_CASE("ignored features: LightsPunctualLamp's point lights are supported, not ignored") {
    const auto p = test::asset_or_skip(kMore + "LightsPunctualLamp/LightsPunctualLamp.gltf");
    if (p.empty()) return;
    const Scene s = load(p);
    const FileFeature* point = find(s, "light", "point");
    REQUIRE(point);
    CHECK(point->count == 5);  // five nodes use a point light (the file has no other kind)
    CHECK(point->support == Support::Supported);
    CHECK(warned(s, "point light") == 0);
    MESSAGE("LightsPunctualLamp: " << ignored_suffix(s.features));
    CHECK(find(s, "extension", "KHR_lights_punctual")->support == Support::Supported);
    CHECK(ignored_suffix(s.features).empty());  // its transmissive shade is supported too
}

TEST_CASE("ignored features: SpecGlossVsMetalRough requires a supported extension: it loads") {
    const auto p = test::asset_or_skip(kMore + "SpecGlossVsMetalRough/SpecGlossVsMetalRough.gltf");
    if (p.empty()) return;
    const Scene s = load(p);  // no --allow-unsupported needed
    const FileFeature* f = find(s, "extension", "KHR_materials_pbrSpecularGlossiness");
    REQUIRE(f);
    CHECK(f->required_index == 0);
    CHECK(f->support == Support::Supported);
    CHECK(warned(s, "KHR_materials_pbrSpecularGlossiness") == 0);
}

TEST_CASE("features: skins and morph targets are supported (rest pose), animations ignored") {
    struct Case {
        std::string rel, kind;
        Support support;
    };
    const Case cases[] = {
        {"CesiumMan/CesiumMan.gltf", "skin", Support::Supported},
        {"CesiumMan/CesiumMan.gltf", "animation", Support::Ignored},
        {"RiggedSimple/RiggedSimple.gltf", "skin", Support::Supported},
        {"RiggedSimple/RiggedSimple.gltf", "animation", Support::Ignored},
        {"MorphPrimitivesTest/MorphPrimitivesTest.gltf", "morph targets", Support::Supported},
    };
    for (const auto& c : cases) {
        CAPTURE(c.rel);
        CAPTURE(c.kind);
        const auto p = test::asset_or_skip(kMore + c.rel);
        if (p.empty()) continue;
        const Scene s = load(p);
        REQUIRE(entries(s, c.kind, "") == 1);
        const FileFeature& f = *find(s, c.kind, "");
        CHECK(f.support == c.support);
        CHECK(f.count > 0);
        const bool ignored = c.support != Support::Supported;
        CHECK(warned(s, describe(f)) == (ignored ? 1 : 0));
        CHECK((ignored_suffix(s.features).find(short_label(f)) != std::string::npos) == ignored);
    }
    // The joints' attributes are supported with the skin, not warned about.
    if (const auto p = test::asset_or_skip(kMore + "CesiumMan/CesiumMan.gltf"); !p.empty()) {
        const Scene s = load(p);
        for (const char* a : {"JOINTS_0", "WEIGHTS_0"}) {
            const FileFeature* f = find(s, "attribute", a);
            REQUIRE(f);
            CHECK(f->support == Support::Supported);
        }
    }
}

TEST_CASE("ignored features: DamagedHelmet reports nothing") {
    const auto p = test::asset_or_skip("damaged_helmet/glTF-Binary/DamagedHelmet.glb");
    if (p.empty()) return;
    const Scene s = load(p);
    CHECK(ignored_suffix(s.features).empty());
    CHECK(s.warnings.empty());
    CHECK(find(s, "attribute", "POSITION"));
}

TEST_CASE("ignored features: synthetic extensionsRequired / extensionsUsed") {
    const fs::path dir = test::temp_dir("ignored_features");
    struct Case {
        const char* extra;
        const char* error;  // "" = loads
    };
    const Case cases[] = {
        {R"("extensionsRequired":"KHR_materials_unlit",)",
         ": /extensionsRequired: must be an array"},
        {R"("extensionsRequired":["KHR_texture_transform",7],)",
         ": /extensionsRequired/1: must be a string"},
        {R"("extensionsUsed":[{"name":"x"}],)", ": /extensionsUsed/0: must be a string"},
        {R"("extensionsUsed":["KHR_texture_transform","EXT_made_up"],"extensionsRequired":["KHR_texture_transform","EXT_made_up"],)",
         ": /extensionsRequired/1: the file requires EXT_made_up, which Facet does not support"},
        {R"("extensionsUsed":["KHR_texture_transform"],"extensionsRequired":["KHR_texture_transform"],)",
         ""},
    };
    for (const auto& c : cases) {
        CAPTURE(c.extra);
        const fs::path p = dir / "t.gltf";
        test::write_text(p, triangle_gltf(c.extra));
        std::string what;
        try {
            load(p);
        } catch (const SceneError& e) {
            what = e.what();
        }
        if (*c.error)
            CHECK(what.find(p.string() + c.error) == 0);
        else
            CHECK(what.empty());
    }
    // The override loads the unknown required extension and warns once.
    const fs::path p = dir / "made_up.gltf";
    test::write_text(
        p,
        triangle_gltf(R"("extensionsUsed":["EXT_made_up"],"extensionsRequired":["EXT_made_up"],)"));
    const Scene s = load(p, true);
    REQUIRE(s.warnings.size() == 1);
    CHECK(s.warnings[0] ==
          p.string() + ": extension EXT_made_up is not supported: not known to Facet; ignored "
                       "(the file lists it in extensionsRequired)");
    CHECK(ignored_suffix(s.features) == "; ignored: EXT_made_up");
}

TEST_CASE(
    "ignored features: vertex colours (COLOR_0, an OBJ's first set) are supported, not reported") {
    const fs::path dir = test::temp_dir("ignored_features_obj");
    test::write_text(dir / "tri.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n");
    const Scene obj = load(dir / "tri.obj");
    CHECK(obj.features.empty());
    CHECK(obj.warnings.empty());
    REQUIRE(obj.meshes.size() == 1);
    CHECK(obj.meshes[0].colors.size() == obj.meshes[0].vertices.size());

    const auto p = test::asset_or_skip(kMore + "VertexColorTest/VertexColorTest.gltf");
    if (p.empty()) return;
    const Scene s = load(p);
    const FileFeature* f = find(s, "attribute", "COLOR_0");
    REQUIRE(f);
    CHECK(f->support == Support::Supported);
    CHECK(warned(s, "COLOR_0") == 0);
    CHECK(ignored_suffix(s.features).find("COLOR_0") == std::string::npos);
}
