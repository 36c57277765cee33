// Bad input: every case gives a SceneError naming the file and what is wrong, never a crash;
// a bad texture referenced by a model is a warning with a neutral fallback.
#include <doctest/doctest.h>

#include <fstream>

#include "core/log.h"
#include "core/scene/import.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {
std::string error_of(const fs::path& p, const ImportOptions& o = {}) {
    try {
        import_scene(p, o);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "<no error>";
}
std::vector<std::uint8_t> read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), {});
}
void write_bytes(const fs::path& p, const std::vector<std::uint8_t>& b, std::size_t n) {
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(b.data()), std::streamsize(n));
}
// A one-triangle glTF whose buffer is a file "tri.bin" (36 bytes of float positions).
const char* kTriGltf = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
 "nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
 "buffers":[{"byteLength":36,"uri":"tri.bin"}],"bufferViews":[{"buffer":0,"byteLength":36}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
void write_tri_bin(const fs::path& p, std::size_t bytes = 36) {
    const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(v), std::streamsize(bytes));
}
}  // namespace

TEST_CASE("bad input: missing file, directory, non-model, empty") {
    const fs::path dir = test::temp_dir("scene-errors-basic");
    CHECK(error_of(dir / "nope.gltf") == (dir / "nope.gltf").string() + ": file not found");
    CHECK(error_of(dir) == dir.string() + ": is a directory, not a model file");
    test::write_text(dir / "notes.txt", "just some text, not a model\n");
    CHECK(error_of(dir / "notes.txt").find("notes.txt: not a model file that Facet can read") !=
          std::string::npos);
    test::write_text(dir / "empty.obj", "");
    CHECK(error_of(dir / "empty.obj") ==
          (dir / "empty.obj").string() + ": empty file, not a model");
    // A PNG renamed .fbx is not a model either.
    const std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n',
                                           0,    0,   0,   13,  'I',  'H',  'D',  'R'};
    write_bytes(dir / "image.fbx", png, png.size());
    const std::string e = error_of(dir / "image.fbx");
    CHECK(e.find((dir / "image.fbx").string() + ": ") == 0);
}

TEST_CASE("bad input: OBJ with no faces") {
    const fs::path dir = test::temp_dir("scene-errors-obj");
    test::write_text(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    CHECK(error_of(dir / "points.obj") ==
          (dir / "points.obj").string() + ": the file contains no triangles (no faces to draw)");
    test::write_text(dir / "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
    CHECK(error_of(dir / "lines.obj") ==
          (dir / "lines.obj").string() + ": the file contains no triangles (no faces to draw)");
}

TEST_CASE("bad input: malformed glTF JSON, missing and truncated buffers") {
    const fs::path dir = test::temp_dir("scene-errors-gltf");
    test::write_text(dir / "broken.gltf", R"({"asset":{"version":"2.0"}, "meshes": [ )");
    const std::string broken = error_of(dir / "broken.gltf");
    CHECK(broken.find((dir / "broken.gltf").string() + ": malformed glTF JSON: ") == 0);

    test::write_text(dir / "v1.gltf", R"({"asset":{"version":"1.0"}})");
    CHECK(error_of(dir / "v1.gltf") ==
          (dir / "v1.gltf").string() + ": not a glTF 2.0 file: asset.version must be \"2.x\"");

    test::write_text(dir / "tri.gltf", kTriGltf);
    CHECK(error_of(dir / "tri.gltf") ==
          (dir / "tri.gltf").string() + ": buffer 0: buffer file 'tri.bin' is missing");
    write_tri_bin(dir / "tri.bin", 20);
    CHECK(error_of(dir / "tri.gltf") ==
          (dir / "tri.gltf").string() +
              ": buffer 0: buffer file 'tri.bin' is truncated: 20 bytes, byteLength is 36");
    write_tri_bin(dir / "tri.bin");
    const Scene ok = import_scene(dir / "tri.gltf");
    CHECK(ok.triangle_count() == 1);

    // Accessor beyond its view; index out of range; a node cycle.
    std::string s = kTriGltf;
    s.replace(s.find("\"count\":3"), 9, "\"count\":4");
    test::write_text(dir / "acc.gltf", s);
    CHECK(error_of(dir / "acc.gltf") ==
          (dir / "acc.gltf").string() +
              ": accessor 0: 4 elements need 48 bytes, bufferView 0 has 36");
    s = kTriGltf;
    s.replace(s.find("\"nodes\":[{\"mesh\":0}]"), 20,
              "\"nodes\":[{\"mesh\":0,\"children\":[1]},{\"children\":[0]}]");
    test::write_text(dir / "cycle.gltf", s);
    CHECK(error_of(dir / "cycle.gltf") ==
          (dir / "cycle.gltf").string() +
              ": node 0 is reached twice (a cycle, or a root that is also a child)");
    s = kTriGltf;
    s.replace(s.find("\"nodes\":[{\"mesh\":0}]"), 20,
              "\"nodes\":[{\"mesh\":0,\"children\":[2]},{\"children\":[2]},{}]");
    test::write_text(dir / "parents.gltf", s);
    CHECK(error_of(dir / "parents.gltf") ==
          (dir / "parents.gltf").string() + ": node 2 has two parents (0 and 1)");
    s = kTriGltf;
    s.replace(s.find("\"mesh\":0"), 8, "\"mesh\":7");
    test::write_text(dir / "ref.gltf", s);
    CHECK(error_of(dir / "ref.gltf") ==
          (dir / "ref.gltf").string() + ": node 0: 'mesh' refers to mesh 7, but the file has 1");
}

TEST_CASE("bad input: truncated .glb") {
    const auto src = test::asset_or_skip("gltf_tests/BoxTextured/glTF-Binary/BoxTextured.glb");
    if (src.empty()) return;
    const fs::path dir = test::temp_dir("scene-errors-glb");
    const auto bytes = read_bytes(src);
    write_bytes(dir / "half.glb", bytes, bytes.size() / 2);
    CHECK(error_of(dir / "half.glb") ==
          log::format("{}: truncated .glb: the header says {} bytes, the file has {}",
                      (dir / "half.glb").string(), bytes.size(), bytes.size() / 2));
    write_bytes(dir / "tiny.glb", bytes, 7);
    CHECK(error_of(dir / "tiny.glb") ==
          (dir / "tiny.glb").string() + ": truncated .glb: 7 bytes, a header needs 12");
    // From memory too (the fuzzer's entry point).
    for (std::size_t n : {std::size_t(0), std::size_t(12), std::size_t(20), bytes.size() - 1}) {
        std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(n));
        CHECK_THROWS_AS(import_scene_from_memory(cut, "glb"), SceneError);
    }
}

TEST_CASE("bad textures: a text file as a texture warns and falls back; strict mode throws") {
    const fs::path dir = test::temp_dir("scene-errors-texture");
    test::write_text(
        dir / "quad.obj",
        "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "usemtl painted\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    test::write_text(dir / "quad.mtl",
                     "newmtl painted\nKd 1 1 1\nmap_Kd paint.png\nmap_Bump missing_normal.png\n");
    test::write_text(dir / "paint.png", "this is not a png\n");
    ImportOptions o;
    o.sibling_maps = false;
    const Scene s = import_scene(dir / "quad.obj", o);
    REQUIRE(s.materials.size() == 1);
    CHECK(!s.materials[0].base_color.valid());  // neutral fallback (white in the shader)
    CHECK(!s.materials[0].normal.valid());
    REQUIRE(s.warnings.size() == 2);
    CHECK(s.warnings[0].find("texture for material 'painted' (albedo)") != std::string::npos);
    CHECK(s.warnings[0].find("paint.png: not an image") != std::string::npos);
    CHECK(s.warnings[1].find("missing_normal.png: file not found") != std::string::npos);
    CHECK(s.triangle_count() == 2);

    o.strict_textures = true;
    CHECK(error_of(dir / "quad.obj", o).find("albedo map for material 'painted': ") !=
          std::string::npos);
    ImportOptions ov;
    add_map_override(ov, "normal=" + (dir / "paint.png").string());
    const std::string e = error_of(dir / "quad.obj", ov);
    CHECK(e.find("normal map for material 'painted': ") != std::string::npos);
    CHECK(e.find("paint.png: not an image") != std::string::npos);
}

TEST_CASE("a glTF camera and directional light import with their node transforms and values") {
    const fs::path dir = test::temp_dir("scene-camera-light");
    // Camera: at (1, 2, 10), turned 90 degrees about +Y (looks along -X). Light: turned -90
    // degrees about +X (shines straight down), 5 lux, orange.
    const std::string gltf = R"({"asset":{"version":"2.0"},
 "extensionsUsed":["KHR_lights_punctual"],
 "extensions":{"KHR_lights_punctual":{"lights":[{"type":"directional","color":[1,0.5,0.25],"intensity":5,"name":"sun"},
                                                 {"type":"point","intensity":100,"name":"bulb"}]}},
 "scene":0,"scenes":[{"nodes":[0,1,2,3]}],
 "nodes":[{"mesh":0,"name":"tri"},
          {"camera":0,"name":"cam","translation":[1,2,10],"rotation":[0,0.70710678,0,0.70710678]},
          {"name":"sunnode","rotation":[-0.70710678,0,0,0.70710678],"extensions":{"KHR_lights_punctual":{"light":0}}},
          {"name":"bulbnode","extensions":{"KHR_lights_punctual":{"light":1}}}],
 "cameras":[{"type":"perspective","perspective":{"yfov":0.7,"aspectRatio":1.5,"znear":0.05,"zfar":50}}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
 "buffers":[{"byteLength":36,"uri":"tri.bin"}],"bufferViews":[{"buffer":0,"byteLength":36}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
    test::write_text(dir / "lit.gltf", gltf);
    write_tri_bin(dir / "tri.bin");
    const Scene s = import_scene(dir / "lit.gltf");
    REQUIRE(s.lights.size() == 2);  // the point light too (tests/core/scene_lights_test.cpp)
    const Light& l = s.lights[0];
    CHECK(l.type == LightType::Directional);
    CHECK(l.name == "sun");
    // Values from the file, through Assimp's float transforms: 1e-6 relative (float rounding;
    // the default Approx allowed 1.2e-5 · (1 + |x|)); components that are 0: 1e-6 absolute.
    CHECK_REL(l.intensity, 5.0, 1e-6);  // lux, not premultiplied into the colour
    CHECK(l.color == glm::vec3(1, 0.5f, 0.25f));
    CHECK_ABS(l.direction.x, 0.0, 1e-6);
    CHECK_REL(l.direction.y, -1.0, 1e-6);
    CHECK_ABS(l.direction.z, 0.0, 1e-6);
    CHECK(l.casts_shadow);
    CHECK(s.lights[1].type == LightType::Point);
    CHECK(s.lights[1].name == "bulb");
    CHECK(s.warnings.empty());  // every light kind is drawn: nothing to report

    REQUIRE(s.cameras.size() == 1);
    const Camera& c = s.cameras[0];
    CHECK_REL(c.position.x, 1.0, 1e-6);  // not doubled by Assimp's camera position
    CHECK_REL(c.position.y, 2.0, 1e-6);
    CHECK_REL(c.position.z, 10.0, 1e-6);
    CHECK_REL(c.forward().x, -1.0, 1e-6);
    CHECK_REL(c.up.y, 1.0, 1e-6);
    CHECK_REL(c.yfov, 0.7, 1e-6);
    REQUIRE(c.aspect.has_value());
    CHECK_REL(*c.aspect, 1.5, 1e-6);
    CHECK_REL(c.znear, 0.05, 1e-6);
    CHECK_REL(c.zfar, 50.0, 1e-6);

    // The same file from memory cannot resolve tri.bin: a clear message.
    const std::vector<std::uint8_t> bytes(gltf.begin(), gltf.end());
    CHECK_THROWS_WITH_AS(
        import_scene_from_memory(bytes, "gltf"),
        "<memory>.gltf: buffer 0: external buffer 'tri.bin' cannot be resolved from memory",
        SceneError);
}
