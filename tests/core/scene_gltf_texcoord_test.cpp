// Every texCoord set a material uses: the (at most two) sets of a material go into Facet's two
// uv slots, the slots' uv_set follows; a material using more sets is warned about by name.
#include <doctest/doctest.h>

#include "core/scene/import.h"
#include "tests/core/gltf_test_writer.h"
#include "tests/core/material_test_writer.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using nlohmann::json;

using test::material_named;

TEST_CASE("texCoord sets beyond 1 are remapped into the two uv slots") {
    test::GltfWriter w;
    const int p = w.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
    // Each set holds its own number in u, so the slot's source is visible.
    const int t0 = w.floats({0, 0, 0, 0, 0, 0}, "VEC2", 2);
    const int t1 = w.floats({1, 0, 1, 0, 1, 0}, "VEC2", 2);
    const int t2 = w.floats({2, 0, 2, 0, 2, 0}, "VEC2", 2);
    const json attrs = {
        {"POSITION", p}, {"TEXCOORD_0", t0}, {"TEXCOORD_1", t1}, {"TEXCOORD_2", t2}};
    w.doc["images"] = {{{"uri", test::kWhitePng}}};
    w.doc["textures"] = {{{"source", 0}}};
    w.doc["materials"] = {
        {{"name", "sets 0 and 2"},
         {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"texCoord", 2}}}}},
         {"normalTexture", {{"index", 0}}}},
        {{"name", "sets 0, 1 and 2"},
         {"pbrMetallicRoughness",
          {{"baseColorTexture", {{"index", 0}, {"texCoord", 2}}},
           {"metallicRoughnessTexture", {{"index", 0}, {"texCoord", 1}}}}},
         {"occlusionTexture", {{"index", 0}}}},
        {{"name", "set 1 only"}, {"emissiveTexture", {{"index", 0}, {"texCoord", 1}}}}};
    w.doc["meshes"] = {{{"primitives", {{{"attributes", attrs}, {"material", 0}}}}},
                       {{"primitives", {{{"attributes", attrs}, {"material", 1}}}}},
                       {{"primitives", {{{"attributes", attrs}, {"material", 2}}}}}};
    w.doc["nodes"] = {{{"mesh", 0}}, {{"mesh", 1}}, {{"mesh", 2}}};
    w.doc["scenes"] = {{{"nodes", {0, 1, 2}}}};
    const Scene s = import_scene(w.write(test::temp_dir("gltf_texcoord"), "sets.gltf"));
    REQUIRE(s.meshes.size() == 3);
    auto mesh_of = [&](const Material* m) -> const MeshData& {
        for (const auto& mesh : s.meshes)
            if (&s.materials[std::size_t(mesh.material)] == m) return mesh;
        FAIL("no mesh");
        return s.meshes[0];
    };

    const Material* a = material_named(s, "sets 0 and 2");
    REQUIRE(a);
    CHECK(a->normal.uv_set == 0);
    CHECK(a->base_color.uv_set == 1);
    CHECK(mesh_of(a).vertices[0].uv0.x == 0.0f);
    CHECK(mesh_of(a).vertices[0].uv1.x == 2.0f);

    // Three sets: 0 and 1 keep their slots, 2 is read as set 0, and the warning says so.
    const Material* b = material_named(s, "sets 0, 1 and 2");
    REQUIRE(b);
    CHECK(b->occlusion.uv_set == 0);
    CHECK(b->metallic_roughness.uv_set == 1);
    CHECK(b->base_color.uv_set == 0);
    CHECK(mesh_of(b).vertices[0].uv1.x == 1.0f);
    REQUIRE(s.warnings.size() == 1);
    CHECK(
        s.warnings[0].find(
            "sets.gltf: /materials/1: uses 3 texCoord sets; Facet has two uv slots, so TEXCOORD_2 "
            "reads TEXCOORD_0") != std::string::npos);

    // One set: identity (set 1 stays in slot 1).
    const Material* c = material_named(s, "set 1 only");
    REQUIRE(c);
    CHECK(c->emissive.uv_set == 1);
    CHECK(mesh_of(c).vertices[0].uv1.x == 1.0f);
    // TEXCOORD_2 is reported as supported.
    for (const auto& f : s.features)
        if (f.name == "TEXCOORD_2") CHECK(f.support == Support::Supported);
}
