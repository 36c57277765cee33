// glTF accessors read by Facet: KHR_mesh_quantization (normalized and plain integer attributes),
// sparse accessors (with and without a base bufferView), triangle strips and fans, flat normals
// for primitives without NORMAL, and bounds-checked errors naming the JSON pointer.
#include <doctest/doctest.h>

#include <cstdint>

#include "core/scene/import.h"
#include "tests/core/gltf_test_writer.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
using nlohmann::json;

namespace {

void check_vec(glm::vec3 a, glm::vec3 b, double tol) {
    for (int k = 0; k < 3; ++k)
        CHECK_ABS(a[k], b[k], tol);
}

// One primitive of mesh 0 on node 0 with these attributes (and indices, if >= 0).
void one_primitive(test::GltfWriter& w, const json& attributes, int indices = -1, int mode = 4) {
    json prim = {{"attributes", attributes}};
    if (indices >= 0) prim["indices"] = indices;
    if (mode != 4) prim["mode"] = mode;
    w.doc["meshes"] = {{{"primitives", {prim}}}};
    w.doc["nodes"] = {{{"mesh", 0}}};
}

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

}  // namespace

TEST_CASE("KHR_mesh_quantization: normalized shorts, bytes and plain integer attributes") {
    test::GltfWriter w;
    w.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    w.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    // Positions as normalized SHORT (4-byte aligned elements: stride 8).
    const std::vector<std::int16_t> pos = {0, 0, 0, 0, 32767, 0, 0, 0, 0, -16384, 0, 0};
    const int p = w.accessor(w.view(test::GltfWriter::bytes_of(pos), 8), 5122, "VEC3", 3, true);
    // Normals as normalized BYTE, -128 clamps to -1 (the spec's max(c / 127, -1)).
    const std::vector<std::int8_t> nrm = {0, 0, 127, 0, 0, 0, -128, 0, 0, 127, 0, 0};
    const int n = w.accessor(w.view(test::GltfWriter::bytes_of(nrm), 4), 5120, "VEC3", 3, true);
    // uvs as normalized UNSIGNED_BYTE; a second set as plain UNSIGNED_SHORT (integer values).
    const std::vector<std::uint8_t> uv = {0, 255, 0, 0, 51, 0, 0, 0, 255, 255, 0, 0};
    const int t0 = w.accessor(w.view(test::GltfWriter::bytes_of(uv), 4), 5121, "VEC2", 3, true);
    const std::vector<std::uint16_t> uv1 = {1, 2, 3, 4, 5, 6};
    const int t1 = w.accessor(w.view(test::GltfWriter::bytes_of(uv1)), 5123, "VEC2", 3);
    one_primitive(w, {{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", t0}, {"TEXCOORD_1", t1}});
    const Scene s = import_scene(w.write(test::temp_dir("gltf_quant"), "quant.gltf"));
    REQUIRE(s.meshes.size() == 1);
    const MeshData& m = s.meshes[0];
    REQUIRE(m.vertices.size() == 3);
    check_vec(m.vertices[0].position, {0, 0, 0}, 0);
    check_vec(m.vertices[1].position, {1, 0, 0}, 0);
    check_vec(m.vertices[2].position, {0, -16384.0 / 32767.0, 0}, 1e-7);
    check_vec(m.vertices[0].normal, {0, 0, 1}, 0);
    check_vec(m.vertices[1].normal, {0, 0, -1}, 0);
    check_vec(m.vertices[2].normal, {0, 1, 0}, 0);
    CHECK_ABS(m.vertices[0].uv0.y, 1.0, 0);
    CHECK_ABS(m.vertices[1].uv0.x, 0.2, 1e-7);
    CHECK(m.vertices[2].uv1 == glm::vec2(5, 6));
    // Supported: no warning, no ignored entry.
    CHECK(s.warnings.empty());
    CHECK(ignored_suffix(s.features).empty());
}

TEST_CASE("sparse accessors: substitutions over a bufferView and over zeros") {
    test::GltfWriter w;
    const int base =
        w.view(test::GltfWriter::bytes_of(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}));
    const int si = w.view(test::GltfWriter::bytes_of(std::vector<std::uint8_t>{1, 3}));
    const int sv = w.view(test::GltfWriter::bytes_of(std::vector<float>{2, 0, 0, 2, 2, 0}));
    json pos = {{"bufferView", base},
                {"componentType", 5126},
                {"type", "VEC3"},
                {"count", 4},
                {"sparse",
                 {{"count", 2},
                  {"indices", {{"bufferView", si}, {"componentType", 5121}}},
                  {"values", {{"bufferView", sv}}}}}};
    w.doc["accessors"].push_back(pos);
    // Normals: no bufferView, so zeros, then the substitutions (every one here: (0, 0, 1)).
    const int ni = w.view(test::GltfWriter::bytes_of(std::vector<std::uint16_t>{0, 1, 2, 3}));
    const int nv =
        w.view(test::GltfWriter::bytes_of(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}));
    w.doc["accessors"].push_back({{"componentType", 5126},
                                  {"type", "VEC3"},
                                  {"count", 4},
                                  {"sparse",
                                   {{"count", 4},
                                    {"indices", {{"bufferView", ni}, {"componentType", 5123}}},
                                    {"values", {{"bufferView", nv}}}}}});
    const int idx = w.indices({0, 1, 2, 2, 1, 3});
    one_primitive(w, {{"POSITION", 0}, {"NORMAL", 1}}, idx);
    const auto dir = test::temp_dir("gltf_sparse");
    const Scene s = import_scene(w.write(dir, "sparse.gltf"));
    const MeshData& m = s.meshes.at(0);
    REQUIRE(m.vertices.size() == 4);
    check_vec(m.vertices[0].position, {0, 0, 0}, 0);
    check_vec(m.vertices[1].position, {2, 0, 0}, 0);
    check_vec(m.vertices[2].position, {0, 1, 0}, 0);
    check_vec(m.vertices[3].position, {2, 2, 0}, 0);
    for (const auto& v : m.vertices)
        check_vec(v.normal, {0, 0, 1}, 0);

    // A substitution past the end is an error naming the accessor's sparse indices.
    w.doc["accessors"][0]["sparse"]["indices"]["bufferView"] =
        w.view(test::GltfWriter::bytes_of(std::vector<std::uint8_t>{1, 9}));
    const std::string e = import_error(w.write(dir, "bad.gltf"));
    CHECK(e.find("bad.gltf: /accessors/0/sparse/indices: substitution 1 targets element 9, the "
                 "accessor has 4") != std::string::npos);
}

TEST_CASE("SimpleSparseAccessor: the sparse substitutions lift the middle vertices") {
    const auto p =
        test::asset_or_skip("gltf_khronos_more/SimpleSparseAccessor/SimpleSparseAccessor.gltf");
    if (p.empty()) return;
    const Scene s = import_scene(p);
    // From the file (an independent python decode): 14 vertices, y of vertices 8, 10 and 12
    // substituted to 2, 4 and 2 (the others 0 or 1); bounds (0, 0, 0) to (6, 4, 0).
    check_vec(s.bounds.min, {0, 0, 0}, 0);
    check_vec(s.bounds.max, {6, 4, 0}, 0);
}

TEST_CASE("glTF strips, fans and missing normals") {
    const auto dir = test::temp_dir("gltf_modes");
    // A unit square as a strip (0 1 2 3) and as a fan (0 1 3 2); no normals: flat ones (+Z).
    const std::vector<float> quad = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    for (int mode : {5, 6}) {
        CAPTURE(mode);
        test::GltfWriter w;
        const int p = w.floats(quad, "VEC3", 3);
        const int idx = mode == 5 ? w.indices({0, 1, 2, 3}) : w.indices({0, 1, 3, 2});
        one_primitive(w, {{"POSITION", p}}, idx, mode);
        const Scene s = import_scene(w.write(dir, "mode.gltf"));
        const MeshData& m = s.meshes.at(0);
        REQUIRE(m.indices.size() == 6);
        for (std::size_t f = 0; f < 6; f += 3) {
            const glm::vec3 a = m.vertices[m.indices[f]].position,
                            b = m.vertices[m.indices[f + 1]].position,
                            c = m.vertices[m.indices[f + 2]].position;
            CHECK(glm::cross(b - a, c - a).z > 0.0f);  // both triangles face +Z
        }
        for (const auto& v : m.vertices)
            check_vec(v.normal, {0, 0, 1}, 0);
        CHECK(test::bad_frames(s) == 0);
    }
    // Points and lines are not drawn, and the file says so.
    test::GltfWriter w;
    const int p = w.floats(quad, "VEC3", 3);
    w.doc["meshes"] = {{{"primitives",
                         {{{"attributes", {{"POSITION", p}}}},
                          {{"attributes", {{"POSITION", p}}}, {"mode", 1}}}}}};
    w.doc["nodes"] = {{{"mesh", 0}}};
    const Scene s = import_scene(w.write(dir, "lines.gltf"));
    CHECK(s.meshes.size() == 1);
    REQUIRE(s.warnings.size() == 1);
    CHECK(s.warnings[0].find("lines.gltf: 1 primitive of points or lines not drawn") !=
          std::string::npos);
}

TEST_CASE("glTF geometry errors name the file and the JSON pointer") {
    const auto dir = test::temp_dir("gltf_geometry_errors");
    test::GltfWriter w;
    const int p = w.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
    const int n = w.floats({0, 0, 1, 0, 0, 1}, "VEC3", 3);  // 2 normals for 3 vertices
    one_primitive(w, {{"POSITION", p}, {"NORMAL", n}});
    std::string e = import_error(w.write(dir, "count.gltf"));
    CHECK(e.find(
              "count.gltf: /meshes/0/primitives/0/attributes/NORMAL: 2 elements, POSITION has 3") !=
          std::string::npos);

    test::GltfWriter w2;
    const int p2 = w2.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
    const int j = w2.accessor(
        w2.view(std::vector<std::uint8_t>{0, 0, 0, 0, 5, 0, 0, 0, 0, 0, 0, 0}), 5121, "VEC4", 3);
    const int wt = w2.floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4", 4);
    one_primitive(w2, {{"POSITION", p2}, {"JOINTS_0", j}, {"WEIGHTS_0", wt}});
    w2.doc["nodes"] = {{{"mesh", 0}, {"skin", 0}}, json::object()};
    w2.doc["skins"] = {{{"joints", {1}}}};
    e = import_error(w2.write(dir, "joint.gltf"));
    CHECK(e.find("joint.gltf: /meshes/0/primitives/0/attributes/JOINTS_0: vertex 1 names joint 5, "
                 "skin 0 has 1") != std::string::npos);

    // Positions with no data at all (zeros by the spec) are refused rather than drawn as nothing.
    test::GltfWriter w3;
    one_primitive(w3, {{"POSITION", w3.accessor(-1, 5126, "VEC3", 3)}});
    e = import_error(w3.write(dir, "empty.gltf"));
    CHECK(e.find(
              "empty.gltf: /meshes/0/primitives/0/attributes/POSITION: the accessor has no data") !=
          std::string::npos);
}
