// Issue 9's limits: inputs beyond sane bounds are refused with a clear message instead of
// being tried. One case per limit that exists (texture edge, pipeline passes and instances,
// screen / --size, the GL's own texture limits); each checks the boundary value is still
// accepted.
#include <doctest/doctest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "app/errors.h"
#include "app/host.h"
#include "app/options.h"
#include "core/image/image.h"
#include "core/scene/import.h"
#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/gl_limits.h"
#include "passes/registry.h"
#include "tests/app/app_test_support.h"
#include "tests/stability/stability_support.h"

using namespace facet;

TEST_CASE("limits: a texture over 16384 pixels on a side is refused from its header") {
    // 16385 x 1 grayscale: a valid PNG whose pixels would fit easily; only the edge is too long.
    const auto too_wide = test::png_gray(16385, 1);
    try {
        (void)decode_image(too_wide, "wide.png");
        FAIL("a 16385-pixel-wide image was decoded");
    } catch (const ImageError& e) {
        CHECK(std::string(e.what()) ==
              "wide.png: image is 16385x1, larger than the 16384 pixel limit");
    }
    const auto too_tall = test::png_gray(1, 16385);
    CHECK_THROWS_WITH_AS(decode_image(too_tall, "tall.png"),
                         "tall.png: image is 1x16385, larger than the 16384 pixel limit",
                         ImageError);
    // The limit itself is accepted.
    const Image ok = decode_image(test::png_gray(16384, 1), "edge.png");
    CHECK(ok.width == 16384);
    CHECK(ok.height == 1);
}

TEST_CASE("limits: a model's oversized texture becomes a warning, strict mode an error") {
    const auto glb = test::glb_quad_with_png(test::png_gray(16385, 1));
    const Scene scene = import_scene_from_memory(glb, "glb");
    CHECK(scene.textures.empty());
    bool warned = false;
    for (const auto& w : scene.warnings)
        warned = warned || w.find("larger than the 16384 pixel limit") != std::string::npos;
    CHECK_MESSAGE(warned, "warnings: " << scene.warnings.size());

    ImportOptions strict;
    strict.strict_textures = true;
    try {
        (void)import_scene_from_memory(glb, "glb", strict);
        FAIL("strict import accepted an oversized texture");
    } catch (const SceneError& e) {
        CHECK(std::string(e.what()).find("larger than the 16384 pixel limit") != std::string::npos);
    }
}

namespace {

std::string pipeline_with_passes(std::size_t n, const char* pass_json) {
    std::string json = R"({"pipeline": "many", "passes": [)";
    for (std::size_t i = 0; i < n; ++i) {
        if (i) json += ",";
        json += pass_json;
    }
    json += R"(], "output": "ldr"})";
    return json;
}

}  // namespace

TEST_CASE("limits: a pipeline over 10000 passes is refused when read") {
    std::vector<graph::Diagnostic> diags;
    const auto desc = graph::parse_pipeline(
        pipeline_with_passes(graph::kMaxPasses + 1, R"({"name": "p", "type": "Tonemap"})"),
        "many.json", diags);
    CHECK_FALSE(desc.has_value());
    REQUIRE(diags.size() == 1);
    CHECK(diags[0].code == graph::ErrorCode::LimitExceeded);
    CHECK(diags[0].message == "10001 passes exceed the limit of 10000");
    CHECK(diags[0].format().find("error E028 limit: 10001 passes exceed the limit of 10000") !=
          std::string::npos);
}

TEST_CASE("limits: the compiler refuses a desc over 10000 passes built in code") {
    // The viewer's panel edits a desc directly, so the compiler checks again.
    graph::PipelineDesc desc;
    desc.name = "many";
    desc.output = "ldr";
    desc.passes.resize(graph::kMaxPasses + 1);
    for (std::size_t i = 0; i < desc.passes.size(); ++i) {
        desc.passes[i].name = "p" + std::to_string(i);
        desc.passes[i].type = "Tonemap";
    }
    const auto result = graph::compile(desc, passes::builtin_registry(), {});
    CHECK_FALSE(result.ok());
    REQUIRE(result.diagnostics.size() == 1);
    CHECK(result.diagnostics[0].message == "10001 passes exceed the limit of 10000");
}

TEST_CASE("limits: repeat may not expand a pipeline past 10000 pass instances") {
    // 2501 repeated ShadowDepth passes x 4 shadow lights = 10004 instances.
    std::vector<graph::Diagnostic> diags;
    std::string json = R"({"pipeline": "rep", "passes": [)";
    for (int i = 0; i < 2501; ++i) {
        if (i) json += ",";
        json += R"({"name": "s)" + std::to_string(i) +
                R"(", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "m)" +
                std::to_string(i) + R"([]"}})";
    }
    json += R"(], "output": "m0[]"})";
    const auto desc = graph::parse_pipeline(json, "rep.json", diags);
    REQUIRE_MESSAGE(desc.has_value(), graph::format_all(diags));
    graph::CompileOptions options;
    options.with_set("shadow_lights", 4)
        .with_set("transmissive_scene", 0)
        .with_set("sheen_scene", 0);
    const auto result = graph::compile(*desc, passes::builtin_registry(), options);
    CHECK_FALSE(result.ok());
    REQUIRE_FALSE(result.diagnostics.empty());
    CHECK(result.diagnostics[0].code == graph::ErrorCode::LimitExceeded);
    CHECK(result.diagnostics[0].message ==
          "repeat expands the pipeline to 10004 pass instances, more than the limit of 10000");
}

TEST_CASE("limits: a screen size outside 1..16384 is refused by the compiler") {
    std::vector<graph::Diagnostic> diags;
    const auto desc = graph::load_pipeline(
        (test::source_root() / "pipelines/forward_noshadow.json").string(), diags);
    REQUIRE_MESSAGE(desc.has_value(), graph::format_all(diags));
    for (const graph::Extent bad : {graph::Extent{0, 720}, graph::Extent{100000, 100000},
                                    graph::Extent{1280, -1}, graph::Extent{16385, 1}}) {
        graph::CompileOptions options;
        options.screen = bad;
        const auto result = graph::compile(*desc, passes::builtin_registry(), options);
        CHECK_FALSE(result.ok());
        REQUIRE(result.diagnostics.size() == 1);
        CHECK(result.diagnostics[0].message == "screen size " + std::to_string(bad.width) + "x" +
                                                   std::to_string(bad.height) +
                                                   " is outside 1..16384");
    }
    graph::CompileOptions edge;
    edge.screen = {16384, 1};
    edge.with_set("transmissive_scene", 0)
        .with_set("sheen_scene", 0);  // its opaque passes repeat over it
    CHECK(graph::compile(*desc, passes::builtin_registry(), edge).ok());
}

TEST_CASE("limits: --size 0 or 100000 is refused before any work") {
    CHECK_THROWS_WITH_AS(app::parse_size("0x720", "--size"),
                         "--size 0x720: width and height must each be between 1 and 16384 pixels",
                         app::CliError);
    CHECK_THROWS_WITH_AS(
        app::parse_size("100000x100000", "--size"),
        "--size 100000x100000: width and height must each be between 1 and 16384 pixels",
        app::CliError);
    CHECK_THROWS_WITH_AS(app::parse_size("0", "--size"),
                         "--size: expected WIDTHxHEIGHT in pixels (e.g. 1280x720), got '0'",
                         app::CliError);
    CHECK(app::parse_size("16384x1", "--size") == graph::Extent{16384, 1});

    // Through the command line: exit 2 (bad input) and the message on stderr, no frame written.
    for (const char* size : {"0x0", "100000x100000", "1x100000"}) {
        const auto out = test::temp_dir("limits-size") / "frame.png";
        const auto r = test::run_facet({"render", "--size", size, "--out", out.string()});
        CHECK(r.code == 2);
        CHECK_MESSAGE(r.err.find("width and height must each be between 1 and 16384 pixels") !=
                          std::string::npos,
                      r.err);
        CHECK_FALSE(std::filesystem::exists(out));
    }
}

TEST_CASE("limits: the host refuses a screen outside 1..16384 set in code") {
    for (const graph::Extent bad : {graph::Extent{0, 0}, graph::Extent{100000, 10}}) {
        app::HostConfig config;
        config.pipeline.path = (test::source_root() / "pipelines/forward_noshadow.json").string();
        config.screen = bad;
        CHECK_THROWS_AS(app::Host{config}, app::CliError);
    }
}

TEST_CASE("limits: a texture over the GL's limits is refused by name, before any GL call") {
    // The compiler's bounds are fixed; the driver's may be lower. Checked with made-up limits so
    // every branch runs on any machine.
    const graph::GlLimits small{8192, 256, 4, 2};
    const auto desc = [](int w, int h, int samples, int layers, graph::Format f) {
        graph::ResolvedDesc d;
        d.format = f;
        d.width = w;
        d.height = h;
        d.samples = samples;
        d.layers = layers;
        return d;
    };
    using F = graph::Format;
    CHECK(graph::check_gl_limits(desc(8192, 8192, 4, 1, F::RGBA16F), "hdr", small).empty());
    CHECK(graph::check_gl_limits(desc(8193, 720, 1, 1, F::RGBA8), "hdr", small) ==
          "resource 'hdr' is 8193x720, larger than this GL's GL_MAX_TEXTURE_SIZE (8192)");
    CHECK(graph::check_gl_limits(desc(64, 8193, 1, 1, F::RGBA8), "a / b", small) ==
          "resource 'a / b' is 64x8193, larger than this GL's GL_MAX_TEXTURE_SIZE (8192)");
    CHECK(graph::check_gl_limits(desc(64, 64, 1, 257, F::Depth32F), "shadow_map", small) ==
          "resource 'shadow_map' has 257 layers, more than this GL's GL_MAX_ARRAY_TEXTURE_LAYERS "
          "(256)");
    CHECK(graph::check_gl_limits(desc(64, 64, 8, 1, F::RGBA16F), "hdr_ms", small) ==
          "resource 'hdr_ms' has 8 samples, more than this GL's GL_MAX_COLOR_TEXTURE_SAMPLES (4)");
    CHECK(
        graph::check_gl_limits(desc(64, 64, 4, 1, F::Depth32F), "depth_ms", small) ==
        "resource 'depth_ms' has 4 samples, more than this GL's GL_MAX_DEPTH_TEXTURE_SAMPLES (2)");

    // The real limits: what the compiler allows (16384, 2048 layers) must be checked against.
    test::GlErrorGuard guard;
    const graph::GlLimits& gl = graph::gl_limits();
    CHECK(gl.max_texture_size >= 1024);  // GL 4.5 minimums
    CHECK(gl.max_array_layers >= 256);
    CHECK(gl.max_color_samples >= 1);
    MESSAGE("this GL: GL_MAX_TEXTURE_SIZE "
            << gl.max_texture_size << ", layers " << gl.max_array_layers << ", colour samples "
            << gl.max_color_samples << ", depth samples " << gl.max_depth_samples);
}

TEST_CASE("limits: a pipeline asking for more MSAA samples than the GL has exits 2 with the name") {
    test::GlErrorGuard guard;  // refused before glTextureStorage: no GL error either
    test::use_test_context();
    const graph::GlLimits& gl = graph::gl_limits();
    if (gl.max_color_samples >= 8) {
        test::skip("this GL allows " + std::to_string(gl.max_color_samples) +
                   " samples, the compiler's maximum: nothing to refuse");
        return;
    }
    // forward.json with its MSAA targets at 8 samples (the compiler accepts 1, 2, 4 or 8).
    std::ifstream in(test::source_root() / "pipelines/forward.json");
    std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    REQUIRE(json.find("\"samples\": 4") != std::string::npos);
    for (std::size_t at; (at = json.find("\"samples\": 4")) != std::string::npos;)
        json.replace(at, 12, "\"samples\": 8");
    const auto dir = test::temp_dir("limits-samples");
    const auto pipeline = dir / "forward8.json";
    std::ofstream(pipeline) << json;
    const auto out = dir / "frame.png";
    const auto r = test::run_facet(
        {"render", "--size", "64x64", "--pipeline", pipeline.string(), "--out", out.string()});
    CHECK(r.code == 2);
    CHECK_MESSAGE(r.err.find("resource 'hdr_ms' has 8 samples, more than this GL's "
                             "GL_MAX_COLOR_TEXTURE_SAMPLES (" +
                             std::to_string(gl.max_color_samples) + ")") != std::string::npos,
                  r.err);
    CHECK_FALSE(std::filesystem::exists(out));
}
