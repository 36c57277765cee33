// FBX import. No FBX file ships with the shared assets, so the test makes one: Assimp's own FBX
// exporter writes helmet_obj (the OBJ + loose maps layout) as an ASCII .fbx (its binary writer
// makes files its own reader rejects: "block offset is out of range") next to links to the maps,
// and Facet imports that through Assimp's FBX reader. The FBX path must give the same geometry and
// the same six maps in the same slots and colour spaces as the OBJ.
#include <doctest/doctest.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>

#include "core/scene/import.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
namespace fs = std::filesystem;

TEST_CASE("import FBX: helmet_obj written as ASCII FBX keeps its geometry and all six maps") {
    const auto obj = test::asset_or_skip("helmet_obj/helmet.obj");
    if (obj.empty()) return;
    const fs::path dir = test::temp_dir("fbx-helmet");
    for (const auto& e : fs::directory_iterator(obj.parent_path())) {
        const std::string ext = e.path().extension().string();
        if (ext == ".jpg" || ext == ".png") fs::create_symlink(e.path(), dir / e.path().filename());
    }

    Assimp::Importer reader;
    const aiScene* ai = reader.ReadFile(obj.string(), aiProcess_Triangulate);
    REQUIRE_MESSAGE(ai != nullptr, reader.GetErrorString());
    Assimp::Exporter writer;
    const fs::path fbx = dir / "helmet.fbx";
    REQUIRE_MESSAGE(writer.Export(ai, "fbxa", fbx.string()) == AI_SUCCESS, writer.GetErrorString());
    REQUIRE(fs::file_size(fbx) > 100000);

    const Scene from_obj = import_scene(obj);
    const Scene s = import_scene(fbx);
    CHECK(s.triangle_count() == from_obj.triangle_count());
    // Coordinates of about ±1 through Assimp's FBX writer and reader: float rounding, 1e-5
    // absolute (was epsilon(1e-3), 1e-3..2e-3 absolute).
    for (int a = 0; a < 3; ++a) {
        CHECK_ABS(s.bounds.min[a], from_obj.bounds.min[a], 1e-5);
        CHECK_ABS(s.bounds.max[a], from_obj.bounds.max[a], 1e-5);
    }
    CHECK(test::bad_frames(s) == 0);
    REQUIRE(s.materials.size() == 1);
    const Material& m = s.materials[0];
    CHECK(test::texture_name(s, m.base_color) == "diffuse.jpg");
    CHECK(test::texture_name(s, m.normal) == "normal.png");
    CHECK(test::texture_name(s, m.metallic) == "specular.jpg");
    CHECK(test::texture_name(s, m.roughness) == "roughness.jpg");
    CHECK(test::texture_name(s, m.occlusion) == "ao.jpg");
    CHECK(test::texture_name(s, m.emissive) == "emissive.jpg");
    CHECK(s.textures[std::size_t(m.base_color.texture)].srgb);
    CHECK(s.textures[std::size_t(m.emissive.texture)].srgb);
    for (const TextureSlot* t : {&m.normal, &m.metallic, &m.roughness, &m.occlusion})
        CHECK_FALSE(s.textures[std::size_t(t->texture)].srgb);
    // Same uvs: the FBX's first vertices read the OBJ's texture coordinates.
    REQUIRE(!s.meshes.empty());
    REQUIRE(!from_obj.meshes.empty());
    double uv_sum_fbx = 0.0, uv_sum_obj = 0.0;
    for (const auto& v : s.meshes[0].vertices)
        uv_sum_fbx += double(v.uv0.x) + v.uv0.y;
    for (const auto& v : from_obj.meshes[0].vertices)
        uv_sum_obj += double(v.uv0.x) + v.uv0.y;
    // The mean of u + v over the vertices (~1): the same uvs give the same mean up to float
    // rounding. 1e-5 absolute (was epsilon(1e-2), ±0.02: a shift of 1 % of the texture).
    CHECK_ABS(uv_sum_fbx / double(s.meshes[0].vertices.size()),
              uv_sum_obj / double(from_obj.meshes[0].vertices.size()), 1e-5);
}
