// KHR_draco_mesh_compression and EXT_meshopt_compression: Facet decodes neither. A file that
// requires one is refused naming it (exit 2 in the CLI); one that only uses it draws the
// uncompressed fallback and says so; a primitive or view with no fallback is an error naming
// the JSON pointer and the extension.
#include <doctest/doctest.h>

#include "core/scene/import.h"
#include "tests/core/gltf_test_writer.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"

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

int warned(const Scene& s, const std::string& text) {
    int n = 0;
    for (const auto& w : s.warnings) n += w.find(text) != std::string::npos;
    return n;
}

// A triangle whose primitive carries a Draco extension (a payload that is not Draco data:
// nothing may try to decode it). `fallback`: the accessors keep their bufferViews.
test::GltfWriter draco_triangle(bool fallback, bool required) {
    test::GltfWriter w;
    const int p = w.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
    if (!fallback) w.doc["accessors"][std::size_t(p)].erase("bufferView");
    const int payload = w.view(std::vector<std::uint8_t>(16, 0xAB));
    w.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    if (required) w.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    w.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", p}}},
                                         {"extensions", {{"KHR_draco_mesh_compression",
                                                          {{"bufferView", payload}, {"attributes", {{"POSITION", 0}}}}}}}}}}}};
    w.doc["nodes"] = {{{"mesh", 0}}};
    return w;
}

// A triangle whose position view is meshopt-compressed; `fallback`: the view's own buffer holds
// the plain data, else it is the extension's fallback buffer (no uri, no bytes).
test::GltfWriter meshopt_triangle(bool fallback, bool required) {
    test::GltfWriter w;
    const int p = w.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
    w.doc["extensionsUsed"] = {"EXT_meshopt_compression"};
    if (required) w.doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    json& view = w.doc["bufferViews"][0];
    view["extensions"] = {{"EXT_meshopt_compression",
                           {{"buffer", 0}, {"byteLength", 36}, {"byteStride", 12}, {"count", 3}, {"mode", "ATTRIBUTES"}}}};
    if (!fallback) {
        view["buffer"] = 1;
        w.doc["extra_buffer"] = true;  // replaced below, after text()
    }
    w.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", p}}}}}}}};
    w.doc["nodes"] = {{{"mesh", 0}}};
    return w;
}

std::filesystem::path write_meshopt(test::GltfWriter& w, const std::filesystem::path& dir, const std::string& name) {
    json d = json::parse(w.text());
    if (d.contains("extra_buffer")) {
        d.erase("extra_buffer");
        d["buffers"].push_back({{"byteLength", 36}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    }
    const auto p = dir / name;
    test::write_text(p, d.dump());
    return p;
}

}  // namespace

TEST_CASE("KHR_draco_mesh_compression: required is refused, used draws the fallback, none is an error") {
    const auto dir = test::temp_dir("gltf_draco");
    auto w = draco_triangle(true, true);
    std::string e = import_error(w.write(dir, "required.gltf"));
    CHECK(e.find((dir / "required.gltf").string() + ": /extensionsRequired/0: the file requires KHR_draco_mesh_compression") == 0);
    CHECK(e.find("--allow-unsupported") != std::string::npos);

    auto used = draco_triangle(true, false);
    const Scene s = import_scene(used.write(dir, "used.gltf"));
    CHECK(s.triangle_count() == 1);
    CHECK(warned(s, "extension KHR_draco_mesh_compression (1 mesh) is not supported") == 1);
    CHECK(warned(s, "the uncompressed fallback accessors are drawn") == 1);

    auto none = draco_triangle(false, false);
    e = import_error(none.write(dir, "none.gltf"));
    CHECK(e == (dir / "none.gltf").string() +
                   ": /meshes/0/primitives/0/extensions/KHR_draco_mesh_compression: compressed with "
                   "KHR_draco_mesh_compression, which Facet does not decode, and the primitive has no "
                   "uncompressed fallback");
}

TEST_CASE("EXT_meshopt_compression: required is refused, used draws the fallback, none is an error") {
    const auto dir = test::temp_dir("gltf_meshopt");
    auto w = meshopt_triangle(true, true);
    std::string e = import_error(write_meshopt(w, dir, "required.gltf"));
    CHECK(e.find((dir / "required.gltf").string() + ": /extensionsRequired/0: the file requires EXT_meshopt_compression") == 0);

    auto used = meshopt_triangle(true, false);
    const Scene s = import_scene(write_meshopt(used, dir, "used.gltf"));
    CHECK(s.triangle_count() == 1);
    CHECK(warned(s, "EXT_meshopt_compression") == 1);
    CHECK(warned(s, "the uncompressed fallback buffers are drawn") == 1);

    auto none = meshopt_triangle(false, true);
    e = import_error(write_meshopt(none, dir, "none.gltf"), /*allow=*/true);
    CHECK(e == (dir / "none.gltf").string() +
                   ": /bufferViews/0: compressed with EXT_meshopt_compression, which Facet does not decode, and "
                   "buffer 1 holds no uncompressed fallback");
}
