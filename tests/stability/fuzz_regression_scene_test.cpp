// Inputs that fuzz_scene found, each a crash in Debian's Assimp 5.2.5 made harmless on Facet's
// side (core/scene/assimp_safe_io.h): Assimp is a system library, so it is not patched itself.
// Without the fix each of these is a SEGV of the whole process (a test-binary crash here).
#include <doctest/doctest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/scene/assimp_safe_io.h"
#include "core/scene/import.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

std::vector<std::uint8_t> bytes(const std::string& s) {
    return {s.begin(), s.end()};
}

void write(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

// fuzz_scene's crash-5cf20454053f761c57cd813f12d68e8272d8dd57 (281 bytes), as found: an .obj
// naming a library that cannot be found from memory, so Assimp parses the .obj itself as an
// .mtl, where `map_Ps` comes before any `newmtl`.
const std::string kCrash5cf2 =
    "# facet fuzz seed:' a cube with normals, Kvs, groups and a material refe2ence\n"
    "mtllib cube.mtl\n"
    "o cube\n"
    "v -1 -1 -1\n"
    "v 1 -1 -1\n"
    "v 1 1 -1\n"
    "v -1 1 -1\n"
    "v -0 -1 1\n"
    "v 1nce\n"
    "mtllib cube.mtl\n"
    "o cub e\n"
    "v -1-1 -1\n"
    "v 1 -1 -1\n"
    "v 1 1 -1\n"
    "v -1 1 -1\n"
    "v -1 -1 1\n"
    "v 1nce\n"
    "map_Ps 8//5 4//5\n"
    "f -\xff"
    "\xff"
    "\xff"
    "\xff"
    " -6//6 -2//6 -3//6\n";

}  // namespace

TEST_CASE("fuzz regression (scene): an in-memory .obj with mtllib is not read as its own .mtl") {
    REQUIRE(kCrash5cf2.size() == 281);
    // As found: refused (its faces are garbage), not a SEGV.
    CHECK_THROWS_AS(import_scene_from_memory(bytes(kCrash5cf2), "obj"), SceneError);
    // Minimal: nothing to draw at all, which is what Assimp's validation then says.
    CHECK_THROWS_WITH_AS(
        import_scene_from_memory(bytes("mtllib cube.mtl\nmap_Ps 8//5 4//5"), "obj"),
        "<memory>.obj: cannot import: Validation failed: aiScene::mNumMeshes is "
        "0. At least one mesh must be there",
        SceneError);
    // A real triangle next to the same lines still imports, with the default material.
    const Scene s = import_scene_from_memory(
        bytes("mtllib x.mtl\nmap_Kd a.png\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "obj");
    CHECK(s.triangle_count() == 1);
}

TEST_CASE("fuzz regression (scene): an .mtl file with a map before newmtl imports") {
    // The same Assimp bug through a real file: a downloaded model whose .mtl starts badly.
    const auto dir = test::temp_dir("fuzz-regression-mtl");
    write(dir / "x.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
    write(dir / "m.mtl", "# exported\n  map_Ps 8//5 4//5\nKd 0 1 0\nnewmtl red\nKd 1 0 0\n");
    const Scene s = import_scene(dir / "x.obj");
    CHECK(s.triangle_count() == 1);
    REQUIRE(s.meshes.size() == 1);
    const Material& m = s.materials.at(std::size_t(s.meshes[0].material));
    CHECK(m.base_color_factor.r == 1.0f);  // newmtl red's Kd still applies (parsed: exact)
    CHECK(m.base_color_factor.g == 0.0f);
}

TEST_CASE("fuzz regression (scene): what the Assimp guards change, exactly") {
    auto mtl = bytes("# c\n\nmap_Kd a.png\n\tKd 1 1 1\nnewmtl a\nmap_Kd b.png\n");
    assimp_safe::comment_out_orphan_mtl_statements(mtl);
    CHECK(std::string(mtl.begin(), mtl.end()) ==
          "# c\n\n#ap_Kd a.png\n\t#d 1 1 1\nnewmtl a\nmap_Kd b.png\n");
    auto obj = bytes("mtllib a.mtl\n  mtllib\nv 0 0 0\nmtllibx\n# mtllib\n");
    assimp_safe::comment_out_mtllib(obj);
    CHECK(std::string(obj.begin(), obj.end()) ==
          "#tllib a.mtl\n  #tllib\nv 0 0 0\nmtllibx\n# mtllib\n");
}

// fuzz_scene's leak-f3aafc3b362acab5e01767915aeaeff3b7557d5a (740 bytes): a cube whose face
// names vertex 38 of 8. Assimp allocated the output mesh, then threw "OBJ: vertex index out of
// range" from inside it, leaking the mesh (1504 bytes; LeakSanitizer fails the sanitizer suite
// on this test without the check). Now refused before Assimp, with the line.
TEST_CASE("fuzz regression (scene): an .obj face naming a vertex that does not exist is refused by "
          "line") {
    const std::string cube =
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
    CHECK_THROWS_WITH_AS(
        import_scene_from_memory(bytes(cube + "f 1 2 3\nf 4/1/4 8/2/4 7/3/4 38/4/2\n"), "obj"),
        "<memory>.obj: line 10: a face uses vertex 38, but the file defines 8 vertices",
        SceneError);
    // Relative indices count the vertices defined before the face.
    CHECK_THROWS_WITH_AS(
        import_scene_from_memory(bytes("v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n"), "obj"),
        "<memory>.obj: line 3: a face uses vertex -3, but the file defines 3 vertices "
        "(2 before this line)",
        SceneError);
    // The same from a file, named in the message.
    const auto dir = test::temp_dir("fuzz-regression-obj-index");
    write(dir / "bad.obj", cube + "f 1 2 9\n");
    CHECK_THROWS_WITH_AS(import_scene(dir / "bad.obj"),
                         ((dir / "bad.obj").string() +
                          ": line 9: a face uses vertex 9, but the file defines 8 vertices")
                             .c_str(),
                         SceneError);
    // What is in range still imports: the last vertex, relative indices, v/vt/vn corners, a
    // forward reference to a vertex defined later (Assimp checks the final count).
    const Scene s =
        import_scene_from_memory(bytes(cube + "vt 0 0\nvn 0 0 1\nf 8 7 6\nf -1 -2 -3\nf 1/1/1 "
                                              "2/1/1 3/1/1\nf 1//1 2//1 9//1\nv 2 2 2\n"),
                                 "obj");
    CHECK(s.triangle_count() == 4);
    CHECK(assimp_safe::obj_face_index_error(bytes("f 1 2 3\n")) ==
          "line 1: a face uses vertex 1, but the file defines 0 vertices");
    CHECK(assimp_safe::obj_face_index_error(bytes("v 1 1 1\nf 1 1 1\nfoo 9\nf\n")).empty());
}

// fuzz_scene's leak-74d4ae8cdfc8c5a1200cea2e2efc7c6f5dd74645 (464 bytes, found by CI's own
// 60 s run): the same Assimp leak through faces only Assimp's tokenizer reads as such (a line
// that merely starts with `f`, NUL bytes). The pre-check cannot see it; Assimp refuses the file
// and leaks its half-built mesh, which scripts/sanitizers/lsan.supp names (the one Assimp rule).
// What this asserts: a clean SceneError with Assimp's reason, no crash.
static const char kLeak74d4[] =
    "v 0 0 0\n"
    "v 1 0 0\n"
    "v 1 1 0# facet fuzz seed: a cube with normals, uvs, groups and a material reference\n"
    "mtllib cube.mtl\n"
    "o cube\n"
    "v -1 -1 -1\n"
    "v 1 -1 -1\n"
    "v 1 1 -1\n"
    "v 1 0\n"
    "vt 1 1\n"
    "vt 0 1\n"
    "vn 0 0 -1\n"
    "vn 0 0 1\n"
    "vn 0 -1 0\n"
    "vn 0 1 0\n"
    "vn -1 0 0\n"
    "vn 1 0 0\n"
    "g front\n"
    "usemtl red\n"
    "f 1/1/1 4/4/1 3/3/1 2/2/1\n"
    "f\"mat\x00"
    "\x00"
    "\x00"
    "\x00"
    "\x00"
    "\x00"
    "\x00"
    "\x00"
    "erials\"2 7/3/2 3/4/2\n"
    "g sides\n"
    "usemtl blue\n"
    "s 1\n"
    "f 1/1/3 2/2/3 6/3/3 5/4/3\n"
    "f 4/1/\n"
    "v 0 1 1\n"
    "\"mate4 8/2/4 7/3/4 3/4/4\n"
    "f 1//5 5//5 8\x00"
    "\x00"
    "//5 4//5\n"
    "\x00"
    "\xf6"
    "s\"f -7//6 -6//\n"
    "f 1 6 -2 3 4\n"
    "2//6 -3//6\n";

TEST_CASE("fuzz regression (scene): faces only Assimp reads as faces give a clean error") {
    const std::string text(kLeak74d4, sizeof(kLeak74d4) - 1);  // it holds NUL bytes
    REQUIRE(text.size() == 464);
    CHECK(assimp_safe::obj_face_index_error(bytes(text)).empty());  // beyond the pre-check
    CHECK_THROWS_WITH_AS(import_scene_from_memory(bytes(text), "obj"),
                         "<memory>.obj: cannot import: OBJ: vertex index out of range", SceneError);
}
