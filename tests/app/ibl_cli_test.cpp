// Image-based lighting from the command line: --env selects pipelines/forward_ibl.json, a
// procedural sky needs no file, the second render loads the precompute from the disk cache
// (bit-identical frame), --no-cache recomputes, bad --env values exit 2, and `facet graph` shows
// the IBL products as persistent, unaliased resources.
#include <algorithm>
#include <cstdlib>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "app/environment_setup.h"
#include "passes/ibl_common.h"
#include "tests/app/app_test_support.h"

using namespace facet;
using test::run_facet;

namespace {

// Tiny IBL products so a render stays well under a second on llvmpipe.
const std::vector<std::string> kSmallIbl = {"--size", "48x32",
                                            "--set",  "environment.size=16",
                                            "--set",  "irradiance.size=8",
                                            "--set",  "prefilter.size=16",
                                            "--set",  "prefilter.levels=4",
                                            "--set",  "prefilter.samples=32",
                                            "--set",  "brdf_lut.size=16",
                                            "--set",  "brdf_lut.samples=32",
                                            "--set",  "shadow.resolution=256"};

std::filesystem::path use_temp_cache(const std::string& name) {
    const auto dir = test::temp_dir(name);
    setenv("XDG_CACHE_HOME", dir.c_str(), 1);
    unsetenv("FACET_NO_CACHE");
    return dir;
}

struct IblRun {
    test::CliRun cli;
    std::vector<passes::IblBakeRecord> records;  // what this render baked or loaded
    std::string summary;                         // the log line about it
    Image image;
};

IblRun render_env(const std::filesystem::path& out, std::vector<std::string> extra) {
    test::use_test_context();
    std::vector<std::string> args = {"render", "--out", out.string()};
    args.insert(args.end(), kSmallIbl.begin(), kSmallIbl.end());
    args.insert(args.end(), extra.begin(), extra.end());
    const std::size_t first = passes::ibl_bake_log().size();
    IblRun r;
    r.cli = run_facet(args);
    const auto& log = passes::ibl_bake_log();
    r.records.assign(log.begin() + std::ptrdiff_t(first), log.end());
    r.summary = app::ibl_summary(first);
    if (r.cli.code == 0) r.image = load_image(out, 3);
    return r;
}

std::size_t hits(const IblRun& r) {
    return std::size_t(std::count_if(r.records.begin(), r.records.end(),
                                     [](const auto& rec) { return rec.cache_hit; }));
}

}  // namespace

TEST_CASE(
    "render --env sky: forward_ibl.json, then a cache hit with the same frame, --no-cache bakes") {
    test::GlErrorGuard guard;
    const auto cache = use_temp_cache("app-ibl-cache");
    const auto dir = test::temp_dir("app-ibl-sky");

    const IblRun first = render_env(dir / "first.png", {"--env", "sky"});
    REQUIRE_MESSAGE(first.cli.code == 0, first.cli.err);
    CHECK(first.cli.out == "wrote " + (dir / "first.png").string() + "\n");
    // The four producers of forward_ibl.json ran (the default pipeline has none) and baked.
    REQUIRE(first.records.size() == 4);
    std::vector<std::string> types;
    for (const auto& r : first.records)
        types.push_back(r.type);
    std::sort(types.begin(), types.end());
    CHECK(types == std::vector<std::string>{"BRDFLut", "DiffuseIrradiance", "EnvironmentCubemap",
                                            "SpecularPrefilter"});
    CHECK(hits(first) == 0);
    CHECK(first.summary.find("4 of 4 products computed, 0 loaded from the disk cache") !=
          std::string::npos);
    for (const auto& r : first.records)
        if (r.type == "EnvironmentCubemap")
            CHECK(r.key.find("procedural:sky") != std::string::npos);
    int entries = 0;
    for (const auto& e : std::filesystem::directory_iterator(cache / "facet" / "ibl"))
        entries += e.path().extension() == ".bin";
    CHECK(entries == 4);

    const IblRun second = render_env(dir / "second.png", {"--env", "sky"});
    REQUIRE_MESSAGE(second.cli.code == 0, second.cli.err);
    CHECK(second.records.size() == 4);
    CHECK(hits(second) == 4);
    CHECK(second.summary.find("all 4 products loaded from the disk cache") != std::string::npos);
    CHECK(second.image.u8 == first.image.u8);  // the cache holds the bake's exact half floats

    const IblRun forced = render_env(dir / "forced.png", {"--env", "sky", "--no-cache"});
    REQUIRE_MESSAGE(forced.cli.code == 0, forced.cli.err);
    CHECK(forced.records.size() == 4);
    CHECK(hits(forced) == 0);
    CHECK(forced.image.u8 == first.image.u8);

    // The environment lights the scene: without IBL (forward.json) the frame is darker.
    test::use_test_context();
    auto plain = run_facet({"render", "--out", (dir / "plain.png").string(), "--size", "48x32",
                            "--set", "shadow.resolution=256"});
    REQUIRE_MESSAGE(plain.code == 0, plain.err);
    CHECK(test::mean_luminance(first.image) >
          test::mean_luminance(load_image(dir / "plain.png", 3)) + 5.0);
}

TEST_CASE("render --env FILE.hdr bakes that file (keyed by its content), unlike the sky") {
    test::GlErrorGuard guard;
    const auto hdr = test::asset_or_skip("hdri/venice_sunset_1k.hdr");
    if (hdr.empty()) return;
    use_temp_cache("app-ibl-hdr");
    const auto dir = test::temp_dir("app-ibl-hdr-out");
    const IblRun file = render_env(dir / "file.png", {"--env", hdr.string()});
    REQUIRE_MESSAGE(file.cli.code == 0, file.cli.err);
    REQUIRE(file.records.size() == 4);
    bool keyed = false;
    for (const auto& r : file.records)
        if (r.type == "EnvironmentCubemap")
            keyed = r.key.find("hdr:" + passes::file_hash_hex(hdr)) != std::string::npos;
    CHECK(keyed);
    const IblRun sky = render_env(dir / "sky.png", {"--env", "sky"});
    REQUIRE(sky.cli.code == 0);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < sky.image.u8.size(); ++i)
        differ += std::abs(int(sky.image.u8[i]) - int(file.image.u8[i])) > 8;
    CHECK(differ > sky.image.u8.size() / 10);
    // A copy of the file elsewhere has the same content: a cache hit.
    const auto copy = dir / "copy.hdr";
    std::filesystem::copy_file(hdr, copy, std::filesystem::copy_options::overwrite_existing);
    const IblRun again = render_env(dir / "again.png", {"--env", copy.string()});
    REQUIRE(again.cli.code == 0);
    CHECK(hits(again) == 4);
    CHECK(again.image.u8 == file.image.u8);
}

TEST_CASE("bad --env values exit 2 with a message naming the flag, before any GL work") {
    const auto dir = test::temp_dir("app-ibl-bad");
    const auto missing = (dir / "nope.hdr").string();
    auto r = run_facet({"render", "--env", missing, "--out", (dir / "x.png").string()});
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(r.err == "facet render: --env " + missing +
                       ": no such file (give a Radiance .hdr, or 'sky' for the procedural sky)\n");
    CHECK(!std::filesystem::exists(dir / "x.png"));

    const auto png = dir / "not.hdr";
    test::write_text(png, "\x89PNG\r\n\x1a\n0000");
    r = run_facet({"render", "--env", png.string()});
    CHECK(r.code == 2);
    CHECK(r.err.find("--env " + png.string() + ": not a Radiance .hdr file") != std::string::npos);

    r = run_facet({"render", "--env", dir.string()});
    CHECK(r.code == 2);
    CHECK(r.err ==
          "facet render: --env " + dir.string() + ": is a folder, not a Radiance .hdr file\n");

    r = run_facet({"render", "--env="});
    CHECK(r.code == 2);
    CHECK(r.err == "facet render: --env: empty value; give FILE.hdr, 'sky', 'neutral' or 'none'\n");

    // A pipeline without an EnvironmentCubemap pass cannot take an environment.
    const auto forward = (test::source_root() / "pipelines" / "forward.json").string();
    r = run_facet({"render", "--env", "sky", "--pipeline", forward});
    CHECK(r.code == 2);
    CHECK(r.err.find("--env sky: pipeline '" + forward + "' has no EnvironmentCubemap pass") !=
          std::string::npos);
}

TEST_CASE("facet graph pipelines/forward_ibl.json: the IBL products are persistent and unaliased") {
    const auto pipeline = (test::source_root() / "pipelines" / "forward_ibl.json").string();
    auto r = run_facet({"graph", pipeline, "--json", "-"});
    REQUIRE_MESSAGE(r.code == 0, r.err);
    const auto plan = nlohmann::json::parse(r.out);
    std::map<std::string, nlohmann::json> resources;
    for (const auto& res : plan["resources"])
        resources[res["name"].get<std::string>()] = res;
    // A product with mip levels (the environment's chain, the prefiltered roughnesses) is listed
    // level by level ("env_cube.mip[0]" ...), all in one texture.
    auto parts_of = [&](const std::string& name) {
        nlohmann::json parts = nlohmann::json::array();
        for (const auto& [n, res] : resources)
            if (n == name || n.rfind(name + ".mip[", 0) == 0) parts.push_back(n);
        return parts;
    };
    for (const char* name : {"env_cube", "irradiance_cube", "prefiltered_cube", "brdf_lut"}) {
        INFO(name);
        const nlohmann::json parts = parts_of(name);
        REQUIRE(!parts.empty());
        const int physical = resources[parts[0].get<std::string>()]["physical"].get<int>();
        REQUIRE(physical >= 0);
        for (const auto& part : parts) {
            const auto& res = resources[part.get<std::string>()];
            CHECK(res["persistent"] == true);
            CHECK(res["physical"].get<int>() == physical);
        }
        const auto& texture = plan["physical"][std::size_t(physical)];
        CHECK(texture["persistent"] == true);
        CHECK(texture["resources"] == parts);  // shared with nothing else
    }
    CHECK(parts_of("env_cube").size() > 1);           // the environment's mip chain
    CHECK(parts_of("prefiltered_cube").size() == 6);  // a roughness per level
    CHECK(plan["memory"]["bytes_persistent"].get<long long>() > 0);

    // The text form says so on each product's line.
    auto text = run_facet({"graph", pipeline});
    REQUIRE(text.code == 0);
    const auto table = text.out.find("resources (");
    REQUIRE(table != std::string::npos);
    for (const char* name : {"env_cube", "irradiance_cube", "prefiltered_cube", "brdf_lut"}) {
        auto at = text.out.find("\n  " + std::string(name) + " ", table);
        if (at == std::string::npos)
            at = text.out.find("\n  " + std::string(name) + ".mip[0] ", table);
        REQUIRE_MESSAGE(at != std::string::npos, name);
        const auto line = text.out.substr(at + 1, text.out.find('\n', at + 1) - at - 1);
        CHECK_MESSAGE(line.find("(persistent)") != std::string::npos, line);
    }
}

TEST_CASE("the sky stays behind alpha-blended surfaces (they write no depth)") {
    test::GlErrorGuard guard;
    // Sketchfab's cat: its body is an alpha BLEND material (coverage 1).
    const auto cat = test::asset_or_skip("sketchfab_cat/scene.gltf");
    if (cat.empty()) return;
    use_temp_cache("app-ibl-blend");
    const auto dir = test::temp_dir("app-ibl-blend-out");
    // A dim sky (the lighting stays uniform white): a pixel the sky painted over has its exact
    // colour, the lit white fur is far brighter.
    const std::vector<std::string> view = {
        "--scene", cat.string(), "--orbit", "30,10",
        "--env",   "uniform",    "--set",   "skybox.intensity=0.2"};
    auto none_args = view;
    none_args.insert(none_args.end(), {"--set", "skybox.background=none"});
    const IblRun none = render_env(dir / "none.png", none_args);
    REQUIRE_MESSAGE(none.cli.code == 0, none.cli.err);
    const IblRun sky = render_env(dir / "sky.png", view);
    REQUIRE_MESSAGE(sky.cli.code == 0, sky.cli.err);
    const std::uint8_t* s0 = &sky.image.u8[0];  // a corner: sky only
    CHECK(int(s0[0]) > 20);
    std::size_t model = 0, sky_coloured = 0;
    for (std::size_t i = 0; i < none.image.pixel_count(); ++i) {
        const auto* a = &none.image.u8[i * 3];
        const auto* b = &sky.image.u8[i * 3];
        if (a[0] + a[1] + a[2] < 30) continue;  // background (black without a sky)
        ++model;
        if (std::abs(int(b[0]) - int(s0[0])) + std::abs(int(b[1]) - int(s0[1])) +
                std::abs(int(b[2]) - int(s0[2])) <=
            6)
            ++sky_coloured;
    }
    CHECK(model > none.image.pixel_count() / 20);
    CHECK_MESSAGE(sky_coloured < model / 10,
                  sky_coloured << " of " << model << " model pixels show the sky");
}
