// KHR_draco_mesh_compression is decoded (libdraco; the payloads here are encoded by libdraco in
// the test); a payload that does not decode is an error naming the pointer. EXT_meshopt_compression
// is decoded too (libmeshoptimizer; payloads encoded by it here), with its fallback buffer
// holding no bytes; data that does not decode is an error naming the view's pointer.
#include <doctest/doctest.h>

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <meshoptimizer.h>

#include "core/scene/import.h"
#include "tests/core/gltf_test_writer.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
using nlohmann::json;

namespace {

std::string import_error(const std::filesystem::path& p, bool allow = false) {
    ImportOptions o;
    o.allow_unsupported = allow;
    try {
        import_scene(p, o);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

// A triangle (positions, normals, uvs) as a Draco payload; the attribute ids in `ids`.
std::vector<std::uint8_t> draco_payload(int ids[3]) {
    draco::TriangleSoupMeshBuilder b;
    b.Start(1);
    const int pos = b.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    const int nrm = b.AddAttribute(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32);
    const int uv = b.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
    const float p[3][3] = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}}, n[3] = {0, 0, 1},
                t[3][2] = {{0, 0}, {1, 0}, {0, 1}};
    b.SetAttributeValuesForFace(pos, draco::FaceIndex(0), p[0], p[1], p[2]);
    b.SetAttributeValuesForFace(nrm, draco::FaceIndex(0), n, n, n);
    b.SetAttributeValuesForFace(uv, draco::FaceIndex(0), t[0], t[1], t[2]);
    const std::unique_ptr<draco::Mesh> mesh = b.Finalize();
    REQUIRE(mesh);
    ids[0] = int(mesh->attribute(pos)->unique_id());
    ids[1] = int(mesh->attribute(nrm)->unique_id());
    ids[2] = int(mesh->attribute(uv)->unique_id());
    draco::Encoder enc;
    draco::EncoderBuffer out;
    REQUIRE(enc.EncodeMeshToBuffer(*mesh, &out).ok());
    return std::vector<std::uint8_t>(out.data(), out.data() + out.size());
}

// A Draco-only triangle (the accessors have no bufferView: no fallback), required.
test::GltfWriter draco_triangle(const std::vector<std::uint8_t>& payload, const int ids[3]) {
    test::GltfWriter w;
    const int view = w.view(payload);
    const int p = w.accessor(-1, 5126, "VEC3", 3), n = w.accessor(-1, 5126, "VEC3", 3),
              t = w.accessor(-1, 5126, "VEC2", 3);
    const int idx = w.accessor(-1, 5123, "SCALAR", 3);
    w.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    w.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    w.doc["meshes"] = {
        {{"primitives",
          {{{"attributes", {{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", t}}},
            {"indices", idx},
            {"extensions",
             {{"KHR_draco_mesh_compression",
               {{"bufferView", view},
                {"attributes",
                 {{"POSITION", ids[0]}, {"NORMAL", ids[1]}, {"TEXCOORD_0", ids[2]}}}}}}}}}}}};
    w.doc["nodes"] = {{{"mesh", 0}}};
    return w;
}

// A triangle whose position and index views are meshopt-compressed into buffer 0; the views
// themselves point into buffer 1, the extension's fallback buffer (no uri, no bytes).
test::GltfWriter meshopt_triangle(std::vector<std::uint8_t> vertex_data) {
    test::GltfWriter w;
    const std::vector<float> pos = {0, 0, 0, 2, 0, 0, 0, 3, 0};
    const std::vector<std::uint16_t> idx = {0, 1, 2};
    if (vertex_data.empty()) {
        vertex_data.resize(meshopt_encodeVertexBufferBound(3, 12));
        vertex_data.resize(
            meshopt_encodeVertexBuffer(vertex_data.data(), vertex_data.size(), pos.data(), 3, 12));
    }
    std::vector<std::uint8_t> index_data(meshopt_encodeIndexBufferBound(3, 3));
    index_data.resize(
        meshopt_encodeIndexBuffer(index_data.data(), index_data.size(), idx.data(), 3));
    const int pv = w.view(vertex_data), iv = w.view(index_data);
    auto compress = [&](int v, std::size_t fallback_offset, std::size_t length, int stride,
                        const char* mode) {
        json& view = w.doc["bufferViews"][std::size_t(v)];
        view["extensions"] = {{"EXT_meshopt_compression",
                               {{"buffer", 0},
                                {"byteOffset", view["byteOffset"]},
                                {"byteLength", view["byteLength"]},
                                {"byteStride", stride},
                                {"count", 3},
                                {"mode", mode}}}};
        view["buffer"] = 1;
        view["byteOffset"] = fallback_offset;
        view["byteLength"] = length;
        if (stride == 12) view["byteStride"] = 12;
    };
    compress(pv, 0, 36, 12, "ATTRIBUTES");
    compress(iv, 36, 6, 2, "TRIANGLES");
    const int p = w.accessor(pv, 5126, "VEC3", 3), i = w.accessor(iv, 5123, "SCALAR", 3);
    w.doc["extensionsUsed"] = {"EXT_meshopt_compression"};
    w.doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    w.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", p}}}, {"indices", i}}}}}};
    w.doc["nodes"] = {{{"mesh", 0}}};
    return w;
}

std::filesystem::path write_meshopt(test::GltfWriter& w, const std::filesystem::path& dir,
                                    const std::string& name) {
    json d = json::parse(w.text());
    d["buffers"].push_back(
        {{"byteLength", 44}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    const auto p = dir / name;
    test::write_text(p, d.dump());
    return p;
}

}  // namespace

TEST_CASE("KHR_draco_mesh_compression: decoded; a payload that does not decode names the pointer") {
    const auto dir = test::temp_dir("gltf_draco");
    int ids[3];
    const auto payload = draco_payload(ids);
    auto w = draco_triangle(payload, ids);
    const Scene s = import_scene(w.write(dir, "draco.gltf"));
    REQUIRE(s.meshes.size() == 1);
    const MeshData& m = s.meshes[0];
    REQUIRE(m.indices.size() == 3);
    // Draco may reorder the points: each corner is found by its uv, which names it.
    for (const auto& v : m.vertices) {
        const glm::vec3 expected = v.uv0 == glm::vec2(1, 0)   ? glm::vec3(2, 0, 0)
                                   : v.uv0 == glm::vec2(0, 1) ? glm::vec3(0, 3, 0)
                                                              : glm::vec3(0);
        for (int k = 0; k < 3; ++k)
            CHECK_ABS(v.position[k], expected[k], 0);
        CHECK(v.normal == glm::vec3(0, 0, 1));
    }
    CHECK(glm::cross(m.vertices[m.indices[1]].position - m.vertices[m.indices[0]].position,
                     m.vertices[m.indices[2]].position - m.vertices[m.indices[0]].position)
              .z > 0.0f);
    CHECK(s.warnings.empty());  // supported: nothing to say

    auto bad = draco_triangle(std::vector<std::uint8_t>(16, 0xAB), ids);
    std::string e = import_error(bad.write(dir, "bad.gltf"));
    CHECK(e == (dir / "bad.gltf").string() +
                   ": /meshes/0/primitives/0/extensions/KHR_draco_mesh_compression: the "
                   "KHR_draco_mesh_compression "
                   "payload is not a Draco triangle mesh");
    const int wrong[3] = {ids[0], 7, ids[2]};
    auto missing = draco_triangle(payload, wrong);
    e = import_error(missing.write(dir, "missing.gltf"));
    CHECK(e == (dir / "missing.gltf").string() +
                   ": /meshes/0/primitives/0/extensions/KHR_draco_mesh_compression: "
                   "attributes/NORMAL: the payload "
                   "has no attribute 7");
}

TEST_CASE("EXT_meshopt_compression: vertex and index views decoded; bad data names the view") {
    const auto dir = test::temp_dir("gltf_meshopt");
    auto w = meshopt_triangle({});
    const Scene s = import_scene(write_meshopt(w, dir, "meshopt.gltf"));
    REQUIRE(s.meshes.size() == 1);
    const MeshData& m = s.meshes[0];
    REQUIRE(m.vertices.size() == 3);
    CHECK(m.vertices[1].position == glm::vec3(2, 0, 0));
    CHECK(m.vertices[2].position == glm::vec3(0, 3, 0));
    CHECK(m.indices == std::vector<std::uint32_t>{0, 1, 2});
    CHECK(s.warnings.empty());  // supported, required or not

    auto bad = meshopt_triangle(std::vector<std::uint8_t>(16, 0xAB));
    const std::string e = import_error(write_meshopt(bad, dir, "bad.gltf"));
    CHECK(e.find((dir / "bad.gltf").string() +
                 ": /bufferViews/0/extensions/EXT_meshopt_compression: the ATTRIBUTES "
                 "data does not decode (libmeshoptimizer returned ") == 0);
}
