// Vertex colours on import: glTF COLOR_0 as float, normalized UNSIGNED_BYTE / UNSIGNED_SHORT,
// VEC3 (alpha 1) and VEC4, from the shared Khronos samples and a file written here. Expected
// values were decoded from the files' buffers independently (python3 struct).
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "core/scene/import.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

const MeshData* mesh_named(const Scene& s, const std::string& name) {
    for (const auto& m : s.meshes)
        if (m.name == name) return &m;
    return nullptr;
}

// The colour of the first vertex of `m` at `p` (positions are mesh-local).
std::optional<glm::vec4> color_at(const MeshData& m, glm::vec3 p) {
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
        if (glm::length(m.vertices[i].position - p) < 1e-4f) return m.colors.at(i);
    return std::nullopt;
}

void check_color(const MeshData& m, glm::vec3 p, glm::vec4 expected) {
    const auto c = color_at(m, p);
    REQUIRE(c.has_value());
    for (int k = 0; k < 4; ++k)
        CHECK_ABS((*c)[k], expected[k], 1e-6);
}

}  // namespace

TEST_CASE("BoxVertexColors: float VEC3 COLOR_0 is imported per vertex with alpha 1") {
    const auto path = test::asset_or_skip("gltf_khronos_more/BoxVertexColors/BoxVertexColors.gltf");
    if (path.empty()) return;
    const Scene s = import_scene(path);
    REQUIRE(s.meshes.size() == 1);
    const MeshData& m = s.meshes[0];
    REQUIRE(m.colors.size() == m.vertices.size());
    // The file colours each corner of the unit cube by its position: (1, 0, 1) is magenta.
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        const glm::vec3 p = m.vertices[i].position;
        for (int k = 0; k < 3; ++k)
            CHECK_ABS(m.colors[i][k], p[k], 1e-6);
        CHECK(m.colors[i].a == 1.0f);
    }
    check_color(m, {1, 0, 1}, {1, 0, 1, 1});
    check_color(m, {0, 1, 1}, {0, 1, 1, 1});
}

TEST_CASE("VertexColorTest: the checks mesh has its COLOR_0, the labels mesh has none") {
    const auto path = test::asset_or_skip("gltf_khronos_more/VertexColorTest/VertexColorTest.gltf");
    if (path.empty()) return;
    const Scene s = import_scene(path);
    const MeshData* labels = mesh_named(s, "LabelMesh");
    const MeshData* checks = mesh_named(s, "VertexColorTestMesh");
    REQUIRE(labels);
    REQUIRE(checks);
    CHECK(labels->colors.empty());
    REQUIRE(checks->colors.size() == checks->vertices.size());
    // Accessor 10 (float VEC4), vertices 24, 28, 32, 40 and 4.
    check_color(*checks, {0.2312217354774475f, 0.5717264413833618f, 0.48742246627807617f},
                {0, 1, 0, 1});
    check_color(*checks, {0.8234037756919861f, 0.5717264413833618f, 0.48742246627807617f},
                {0, 0, 1, 1});
    check_color(*checks, {-0.3165467381477356f, 0.5717264413833618f, 0.48742246627807617f},
                {1, 0, 0, 1});
    check_color(*checks, {0.8234037756919861f, -0.2968601584434509f, 0.48742246627807617f},
                {0.9960784316062927f, 0.9960784316062927f, 1, 1});
}

namespace {

template <typename T> void append(std::vector<std::uint8_t>& out, const T& v) {
    const auto* b = reinterpret_cast<const std::uint8_t*>(&v);
    out.insert(out.end(), b, b + sizeof(T));
}

}  // namespace

TEST_CASE("normalized UNSIGNED_BYTE VEC3 and UNSIGNED_SHORT VEC4 colours are scaled to 0..1") {
    const auto dir = test::temp_dir("vertex-colors");
    // Buffer: positions of two triangles (72 bytes), ubyte rgb at stride 4 (12), ushort rgba (24).
    std::vector<std::uint8_t> bin;
    const float pos[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 3, 0, 0, 2, 1, 0};
    for (float f : pos)
        append(bin, f);
    const std::uint8_t ub[12] = {255, 0, 0, 0, 0, 128, 0, 0, 0, 0, 51, 0};
    for (auto b : ub)
        append(bin, b);
    const std::uint16_t us[12] = {65535, 0, 0, 65535, 0, 32768, 0, 16384, 0, 0, 65535, 0};
    for (auto u : us)
        append(bin, u);
    REQUIRE(bin.size() == 108);
    test::write_text(dir / "colors.bin", std::string(bin.begin(), bin.end()));
    test::write_text(dir / "colors.gltf", R"({
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0, 1]}],
  "nodes": [{"mesh": 0}, {"mesh": 1}],
  "meshes": [
    {"name": "ubyte", "primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 2}}]},
    {"name": "ushort", "primitives": [{"attributes": {"POSITION": 1, "COLOR_0": 3}}]}],
  "buffers": [{"uri": "colors.bin", "byteLength": 108}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 72, "byteStride": 12},
    {"buffer": 0, "byteOffset": 72, "byteLength": 12, "byteStride": 4},
    {"buffer": 0, "byteOffset": 84, "byteLength": 24, "byteStride": 8}],
  "accessors": [
    {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 3, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 0, "byteOffset": 36, "componentType": 5126, "count": 3, "type": "VEC3",
     "min": [2, 0, 0], "max": [3, 1, 0]},
    {"bufferView": 1, "componentType": 5121, "normalized": true, "count": 3, "type": "VEC3"},
    {"bufferView": 2, "componentType": 5123, "normalized": true, "count": 3, "type": "VEC4"}]
})");
    const Scene s = import_scene(dir / "colors.gltf");
    const MeshData* ub_mesh = mesh_named(s, "ubyte");
    const MeshData* us_mesh = mesh_named(s, "ushort");
    REQUIRE(ub_mesh);
    REQUIRE(us_mesh);
    REQUIRE(ub_mesh->colors.size() == 3);
    REQUIRE(us_mesh->colors.size() == 3);
    check_color(*ub_mesh, {0, 0, 0}, {1, 0, 0, 1});
    check_color(*ub_mesh, {1, 0, 0}, {0, 128.0f / 255.0f, 0, 1});
    check_color(*ub_mesh, {0, 1, 0}, {0, 0, 0.2f, 1});
    check_color(*us_mesh, {2, 0, 0}, {1, 0, 0, 1});
    check_color(*us_mesh, {3, 0, 0}, {0, 32768.0f / 65535.0f, 0, 16384.0f / 65535.0f});
    check_color(*us_mesh, {2, 1, 0}, {0, 0, 1, 0});
}
