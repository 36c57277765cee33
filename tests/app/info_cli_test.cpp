// `facet info` and `--allow-unsupported` (issue 16: nothing dropped in silence).
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/app/app_test_support.h"

using namespace facet;
namespace fs = std::filesystem;

TEST_CASE("facet info lists what IridescenceLamp and ToyCar use, all supported") {
    const auto lamp = test::asset_or_skip("gltf_khronos_more/IridescenceLamp/IridescenceLamp.gltf");
    if (lamp.empty()) return;
    const auto l = test::run_facet({"info", lamp.string()});
    INFO(l.out << l.err);
    REQUIRE(l.code == 0);
    CHECK(l.out.find("KHR_materials_iridescence (2 materials): supported: ") != std::string::npos);
    CHECK(l.out.find("KHR_materials_transmission (1 material): supported: ") != std::string::npos);
    CHECK(l.out.find("KHR_materials_volume (1 material): supported: ") != std::string::npos);
    CHECK(l.out.find("  ignored: nothing\n") != std::string::npos);

    const auto p = test::asset_or_skip("gltf_khronos_more/ToyCar/ToyCar.gltf");
    if (p.empty()) return;
    const auto r = test::run_facet({"info", p.string()});
    INFO(r.out << r.err);
    REQUIRE(r.code == 0);
    CHECK(r.out.find("KHR_materials_transmission (1 material): supported: ") != std::string::npos);
    CHECK(r.out.find("KHR_texture_transform") != std::string::npos);
    CHECK(r.out.find("POSITION (") != std::string::npos);
    // The layered extensions Facet shades are listed as supported, not ignored.
    CHECK(r.out.find("  ignored: nothing\n") != std::string::npos);

    const auto j = test::run_facet({"info", p.string(), "--json"});
    REQUIRE(j.code == 0);
    const auto doc = nlohmann::json::parse(j.out);
    CHECK(doc["meshes"].get<int>() > 0);
    int transmission = 0, layered = 0;
    for (const auto& f : doc["features"]) {
        if (f["name"] == "KHR_materials_transmission") {
            ++transmission;
            CHECK(f["support"] == "supported");
        }
        if (f["name"] == "KHR_materials_sheen" || f["name"] == "KHR_materials_clearcoat") {
            ++layered;
            CHECK(f["support"] == "supported");
        }
    }
    CHECK(transmission == 1);
    CHECK(layered == 2);
}

TEST_CASE("a glTF requiring an unsupported extension exits 2 unless --allow-unsupported") {
    test::use_test_context();
    const fs::path dir = test::temp_dir("allow_unsupported");
    // One triangle requiring KHR_materials_dispersion (SpecGlossVsMetalRough, then
    // KHR_materials_sheen and KHR_materials_dispersion, which this test used, are supported now).
    const fs::path p = dir / "requires_dispersion.gltf";
    std::ofstream(p) << R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_materials_dispersion"],
"extensionsRequired":["KHR_materials_dispersion"],"scene":0,"scenes":[{"nodes":[0]}],
"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
"bufferViews":[{"buffer":0,"byteLength":36}],
"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
    const std::vector<std::string> base = {
        "render", "--scene", p.string(), "--size", "64x64", "--out", (dir / "out.png").string()};
    const auto refused = test::run_facet(base);
    CHECK(refused.code == 2);
    CHECK(refused.err.find(p.string() + ": /extensionsRequired/0: the file requires "
                                        "KHR_materials_dispersion") != std::string::npos);
    CHECK(refused.err.find("--allow-unsupported") != std::string::npos);
    CHECK(!fs::exists(dir / "out.png"));

    auto allowed_args = base;
    allowed_args.push_back("--allow-unsupported");
    const auto allowed = test::run_facet(allowed_args);
    INFO(allowed.err);
    CHECK(allowed.code == 0);
    CHECK(fs::exists(dir / "out.png"));

    // info lists it as required instead of refusing it.
    const auto info = test::run_facet({"info", p.string()});
    CHECK(info.code == 0);
    CHECK(info.out.find("extension KHR_materials_dispersion [required]: ignored: ") !=
          std::string::npos);
}

TEST_CASE("facet info: bad input exits 2 with the JSON pointer") {
    const fs::path dir = test::temp_dir("info_bad");
    const fs::path p = dir / "bad.gltf";
    std::ofstream(p)
        << R"({"asset":{"version":"2.0"},"extensionsRequired":[3],"scenes":[{"nodes":[]}]})";
    const auto r = test::run_facet({"info", p.string()});
    CHECK(r.code == 2);
    CHECK(r.err.find(p.string() + ": /extensionsRequired/0: must be a string") !=
          std::string::npos);
    const auto missing = test::run_facet({"info", (dir / "none.gltf").string()});
    CHECK(missing.code == 2);
    CHECK(missing.err.find("file not found") != std::string::npos);
}

TEST_CASE("a bad KHR_materials_iridescence value exits 2 with the file and JSON pointer") {
    test::use_test_context();
    const fs::path dir = test::temp_dir("iridescence_bad_cli");
    const fs::path p = dir / "bad_film.gltf";
    std::ofstream(p)
        << R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_materials_iridescence"],
"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"materials":[{"extensions":{"KHR_materials_iridescence":{"iridescenceFactor":1,"iridescenceIor":0.5}}}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
"bufferViews":[{"buffer":0,"byteLength":36}],
"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
    const auto r = test::run_facet(
        {"render", "--scene", p.string(), "--size", "16x16", "--out", (dir / "out.png").string()});
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find(p.string()) != std::string::npos);
    CHECK(r.err.find("/materials/0/extensions/KHR_materials_iridescence/iridescenceIor: must be at "
                     "least 1 (is 0.5)") != std::string::npos);
    CHECK(!fs::exists(dir / "out.png"));
}
