// `--dump`: every attachment written right after its pass, files read back with stb/tinyexr
// and compared with a direct readback of the same textures; the manifest; --dump-pass.
#include <cmath>
#include <fstream>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <stb_image.h>
#include <tinyexr.h>

#include "graph/runtime/executor.h"
#include "tests/runtime/runtime_support.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
using namespace facet::graph;
using namespace facet::test::rt;
namespace fs = std::filesystem;

namespace {

struct Dumped {
    PlanBuilder builder{"dumped", {8, 4}};
    int ldr, hdr, shadow, zpre, msaa, layers, mask;
    Dumped() {
        auto& b = builder;
        ldr = b.resource("ldr", Format::RGBA8);
        hdr = b.resource("hdr", Format::RGBA16F);
        shadow = b.resource("shadow_map[1]", Format::Depth32F);
        zpre = b.resource("zbuf", Format::Depth24);
        msaa = b.resource("msaa", Format::RGBA16F, 0, 0, 4);
        layers = b.resource("cascades", Format::RGBA8, 0, 0, 1, 2);
        mask = b.resource("mask", Format::R8);
        b.output(b.pass("fill8", fill_type(), fill_params({0.2f, 0.4f, 0.6f}, 0.8f)), "out", {ldr});
        ParamSet s;
        s.set("scale", 4.0f);
        b.output(b.pass("gradient", gradient_type(), s), "out", {hdr});
        b.output(b.instance("shadow", 1, depth_ramp_type()), "depth", {shadow}, LoadOp::Clear);
        b.output(b.pass("zpre", depth_ramp_type()), "depth", {zpre}, LoadOp::Clear);
        b.output(b.pass("ms", fill_type(), fill_params({1.5f, 0.5f, 0.25f}, 1)), "out", {msaa});
        b.output(b.pass("layered", nothing_type()), "out", {layers}, LoadOp::Clear).clear_color = {
            1, 0.4f, 0, 1};
        b.output(b.pass("masker", fill_type(), fill_params({0.6f, 0, 0})), "out", {mask});
        b.set_output(ldr);
    }
};

nlohmann::json read_json(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

std::vector<std::uint8_t> png8(const fs::path& p, int& w, int& h, int& n) {
    unsigned char* data = stbi_load(p.string().c_str(), &w, &h, &n, 0);
    REQUIRE_MESSAGE(data, "stb cannot read " << p);
    std::vector<std::uint8_t> v(data, data + std::size_t(w) * std::size_t(h) * std::size_t(n));
    stbi_image_free(data);
    return v;
}

std::vector<float> exr_rgba(const fs::path& p, int& w, int& h) {
    float* rgba = nullptr;
    const char* err = nullptr;
    const int rc = LoadEXR(&rgba, &w, &h, p.string().c_str(), &err);
    REQUIRE_MESSAGE(rc == TINYEXR_SUCCESS, "tinyexr cannot read " << p << ": " << (err ? err : ""));
    std::vector<float> v(rgba, rgba + std::size_t(w) * std::size_t(h) * 4);
    free(rgba);
    return v;
}

std::uint8_t to_byte(float v) {
    return std::uint8_t(std::lround(v * 255.0f));
}

}  // namespace

TEST_CASE("dump round trip: every attachment's file equals a direct readback of its texture") {
    test::GlErrorGuard guard;
    Dumped d;
    const CompiledGraph g = d.builder.build(false);
    Executor ex;
    ex.set_plan(g, nullptr);
    FrameData frame;
    frame.camera.znear = 0.5f;
    frame.camera.zfar = 10.0f;
    const fs::path dir = test::temp_dir("runtime-dump");
    const auto files = ex.execute_with_dump(frame, {dir, ""});

    std::vector<std::string> names;
    for (const auto& f : files)
        names.push_back(f.filename().string());
    const std::vector<std::string> expected = {"00_fill8.out.png",
                                               "01_gradient.out.exr",
                                               "02_shadow_1.depth.exr",
                                               "02_shadow_1.depth.preview.png",
                                               "03_zpre.depth.exr",
                                               "03_zpre.depth.preview.png",
                                               "04_ms.out.exr",
                                               "05_layered.out.layer0.png",
                                               "05_layered.out.layer1.png",
                                               "06_masker.out.png",
                                               "manifest.json"};
    CHECK(names == expected);
    for (const auto& f : files)
        CHECK(fs::exists(f));

    SUBCASE("8-bit colour → PNG, exact bytes (alpha included)") {
        int w, h, n;
        const auto bytes = png8(dir / "00_fill8.out.png", w, h, n);
        const Image rb = ex.read_back(d.ldr);
        REQUIRE(w == 8);
        REQUIRE(h == 4);
        REQUIRE(n == 4);
        for (std::size_t i = 0; i < bytes.size(); ++i)
            REQUIRE(bytes[i] == to_byte(rb.f32[i]));
        CHECK(bytes[3] == 204);
    }
    SUBCASE("R8 → one-channel PNG") {
        int w, h, n;
        const auto bytes = png8(dir / "06_masker.out.png", w, h, n);
        const Image rb = ex.read_back(d.mask);
        REQUIRE(n == 1);
        for (std::size_t i = 0; i < bytes.size(); ++i)
            REQUIRE(bytes[i] == to_byte(rb.f32[i * 4]));
        CHECK(bytes[0] == 153);
    }
    SUBCASE("float colour → EXR: values above 1 survive exactly") {
        int w, h;
        const auto v = exr_rgba(dir / "01_gradient.out.exr", w, h);
        const Image rb = ex.read_back(d.hdr);
        REQUIRE(w == 8);
        REQUIRE(h == 4);
        REQUIRE(v.size() == rb.f32.size());
        for (std::size_t i = 0; i < v.size(); ++i)
            REQUIRE(v[i] == rb.f32[i]);
        CHECK(*std::max_element(v.begin(), v.end()) > 3.0f);
        // Top row of the file is the top row of the image (GL's highest y).
        // 3.5 is exact in half float; one half ulp at 3.5 (2^-9) allows the shader's rounding
        // (was epsilon(1e-3): ±4.5e-3).
        CHECK_ABS(v[1], 3.5, 1.0 / 512.0);
    }
    SUBCASE("multisampled → a resolved copy, flagged in the manifest") {
        int w, h;
        const auto v = exr_rgba(dir / "04_ms.out.exr", w, h);
        const Image rb = ex.read_back(d.msaa);
        for (std::size_t i = 0; i < v.size(); ++i)
            REQUIRE(v[i] == rb.f32[i]);
        CHECK(v[0] == 1.5f);
    }
    SUBCASE("layered → one file per layer") {
        for (int layer = 0; layer < 2; ++layer) {
            int w, h, n;
            const auto bytes =
                png8(dir / ("05_layered.out.layer" + std::to_string(layer) + ".png"), w, h, n);
            const Image rb = ex.read_back(d.layers, layer);
            for (std::size_t i = 0; i < bytes.size(); ++i)
                REQUIRE(bytes[i] == to_byte(rb.f32[i]));
            CHECK(bytes[1] == 102);
        }
    }
    SUBCASE("depth → raw EXR plus a normalized 16-bit preview") {
        const Image raw = load_exr(dir / "02_shadow_1.depth.exr");
        const Image rb = ex.read_back(d.shadow);
        REQUIRE(raw.channels == 1);
        for (std::size_t i = 0; i < raw.pixel_count(); ++i)
            REQUIRE(raw.f32[i] == rb.f32[i * 4]);
        CHECK(raw.f32[0] == 0.0625f);  // (0 + 0.5) / 8
        CHECK(raw.f32[7] == 1.0f);     // right half: cleared

        int w, h, n;
        stbi_us* p16 =
            stbi_load_16((dir / "02_shadow_1.depth.preview.png").string().c_str(), &w, &h, &n, 0);
        REQUIRE(p16);
        REQUIRE(n == 1);
        // Per-light pass: raw depth, min..max of the written values → 0..65535; cleared white.
        CHECK(p16[0] == 0);
        CHECK(p16[3] == 65535);
        CHECK(p16[1] == 21845);  // (3/16 - 1/16) / (7/16 - 1/16) = 1/3
        CHECK(p16[7] == 65535);
        stbi_image_free(p16);

        stbi_us* z16 =
            stbi_load_16((dir / "03_zpre.depth.preview.png").string().c_str(), &w, &h, &n, 0);
        REQUIRE(z16);
        CHECK(z16[0] == 0);
        CHECK(z16[1] < z16[2]);
        CHECK(z16[3] == 65535);
        stbi_image_free(z16);
    }
    SUBCASE("manifest.json lists pass, slot, resource, format, size, samples and files") {
        const auto m = read_json(dir / "manifest.json");
        CHECK(m["pipeline"] == "dumped");
        const auto& a = m["attachments"];
        REQUIRE(a.size() == 7);
        CHECK(a[0]["pass"] == "fill8");
        CHECK(a[0]["slot"] == "out");
        CHECK(a[0]["resource"] == "ldr");
        CHECK(a[0]["format"] == "rgba8");
        CHECK(a[0]["width"] == 8);
        CHECK(a[0]["height"] == 4);
        CHECK(a[0]["samples"] == 1);
        CHECK(a[0]["files"] == nlohmann::json::array({"00_fill8.out.png"}));
        CHECK(a[2]["pass"] == "shadow[1]");
        CHECK(a[2]["resource"] == "shadow_map[1]");
        CHECK(a[2]["preview"]["mapping"] == "raw");
        CHECK(a[3]["preview"]["mapping"] == "linear-view-z");
        CHECK(a[4]["samples"] == 4);
        CHECK(a[4]["resolved_from_samples"] == 4);
        CHECK_FALSE(a[0].contains("resolved_from_samples"));
        CHECK(a[5]["layers"] == 2);
        CHECK(a[5]["files"].size() == 2);
    }
}

TEST_CASE(
    "a dump captures each attachment right after its pass, before aliasing reuses the texture") {
    test::GlErrorGuard guard;
    PlanBuilder b("alias-dump", {4, 4});
    const int red = b.resource("red", Format::RGBA32F);
    const int copy = b.resource("copy", Format::RGBA32F);
    const int blue = b.resource("blue", Format::RGBA32F);
    const int out = b.resource("out", Format::RGBA32F);
    b.output(b.pass("make_red", fill_type(), fill_params({1, 0, 0})), "out", {red});
    int p = b.pass("copy_red", add_type());
    b.input(p, "a", {red});
    b.fallback(p, "b");
    b.output(p, "out", {copy});
    b.output(b.pass("make_blue", fill_type(), fill_params({0, 0, 1})), "out", {blue});
    p = b.pass("sum", add_type());
    b.input(p, "a", {copy});
    b.input(p, "b", {blue});
    b.output(p, "out", {out});
    b.set_output(out);
    const CompiledGraph g = b.build(true);
    REQUIRE(g.resources[std::size_t(red)].physical == g.resources[std::size_t(blue)].physical);

    Executor ex;
    ex.set_plan(g, nullptr);
    FrameData frame;
    const fs::path dir = test::temp_dir("runtime-dump-alias");
    ex.execute_with_dump(frame, {dir, ""});
    int w, h;
    const auto r = exr_rgba(dir / "00_make_red.out.exr", w, h);
    CHECK(r[0] == 1.0f);
    CHECK(r[2] == 0.0f);
    const Image now = ex.read_back(red);  // the shared texture now holds "blue"
    CHECK(now.f32[2] == 1.0f);
    const auto s = exr_rgba(dir / "03_sum.out.exr", w, h);
    CHECK(s[0] == 1.0f);
    CHECK(s[2] == 1.0f);
}

TEST_CASE("--dump-pass limits the dump to one pass, by base or instance name") {
    test::GlErrorGuard guard;
    Dumped d;
    Executor ex;
    ex.set_plan(d.builder.build(false), nullptr);
    FrameData frame;
    for (const std::string name : {"shadow", "shadow[1]"}) {
        const fs::path dir = test::temp_dir("runtime-dump-one");
        const auto files = ex.execute_with_dump(frame, {dir, name});
        REQUIRE(files.size() == 3);
        CHECK(files[0].filename() == "02_shadow_1.depth.exr");
        CHECK(files[1].filename() == "02_shadow_1.depth.preview.png");
        CHECK(files[2].filename() == "manifest.json");
        CHECK(read_json(dir / "manifest.json")["attachments"].size() == 1);
    }
    const fs::path dir = test::temp_dir("runtime-dump-none");
    CHECK_THROWS_WITH_AS(ex.execute_with_dump(frame, {dir, "nope"}),
                         doctest::Contains("--dump-pass 'nope': no such pass"), std::runtime_error);
}
