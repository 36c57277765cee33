// A real HDR (../shared/assets/hdri) through the IBL chain lights a sphere without NaN, and the
// pipeline pipelines/forward_ibl.json compiles (the four products persistent, never aliased),
// runs, and precomputes only in its first frame.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <doctest/doctest.h>

#include "core/build_paths.h"
#include "core/scene/default_scene.h"
#include "graph/compiler.h"
#include "graph/runtime/executor.h"
#include "passes/ibl_common.h"
#include "passes/registry.h"
#include "tests/passes/ibl_test_support.h"
#include "tests/passes/test_scene.h"

using namespace facet;

TEST_CASE("IBL: an HDR from the shared assets lights a sphere without NaN") {
    test::GlErrorGuard guard;
    const auto hdr = test::asset_or_skip("hdri/royal_esplanade_1k.hdr");
    if (hdr.empty()) return;
    test::use_temp_cache("ibl-hdr");
    test::IblSizes sizes;
    sizes.env = 64;
    test::IblChain chain(hdr.string(), "sky", sizes);
    chain.run();

    const std::vector<float> env = test::read_layers(chain.env_view);
    double mean = 0.0;
    for (std::size_t i = 0; i < env.size(); i += 4) {
        REQUIRE(std::isfinite(env[i]));
        mean += env[i];
    }
    mean /= double(env.size() / 4);
    CHECK(mean > 0.01);  // an outdoor HDR is not black

    const Camera cam = test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f, 40.0f);
    const graph::Extent size{48, 48};
    for (const float metallic : {0.0f, 1.0f}) {
        Scene scene;
        scene.source = "<hdr sphere>";
        test::add_object(scene, make_uv_sphere(1.0f, 64, 32),
                         test::flat_material(glm::vec3(0.8f), metallic, 0.3f), glm::mat4(1.0f));
        auto frame = test::make_frame(std::move(scene), cam, size);
        test::PassHarness forward("PBRForward");
        forward.input("irradiance", chain.irradiance_view);
        forward.input("prefiltered", chain.prefiltered_view);
        forward.input("brdf_lut", chain.lut_view);
        forward.set("ibl_rotation", 90.0f);
        const auto& color =
            forward.output("color", {graph::Format::RGBA32F, size.width, size.height, 1, 1});
        forward.output("depth", {graph::Format::Depth32F, size.width, size.height, 1, 1});
        forward.run(frame->frame);
        const std::vector<float> px = test::read_rgba(color);
        const std::size_t centre =
            (std::size_t(size.height / 2) * std::size_t(size.width) + std::size_t(size.width / 2)) *
            4;
        int nonfinite = 0;
        for (float v : px)
            nonfinite += !std::isfinite(v);
        CHECK(nonfinite == 0);
        INFO("metallic " << metallic);
        CHECK(px[centre] > 0.01f);
        CHECK(px[centre + 1] > 0.01f);
    }
}

TEST_CASE("IBL: forward_ibl.json compiles, keeps the products persistent, precomputes once") {
    test::GlErrorGuard guard;
    test::use_temp_cache("ibl-pipeline");
    std::vector<graph::Diagnostic> diags;
    auto desc =
        graph::load_pipeline(std::string(FACET_SOURCE_ROOT) + "/pipelines/forward_ibl.json", diags);
    REQUIRE(desc);
    const auto& registry = passes::builtin_registry();
    for (const char* set : {"environment.size=32", "prefilter.size=32", "prefilter.samples=32",
                            "brdf_lut.size=32", "brdf_lut.samples=64", "shadow.resolution=256"}) {
        const auto d = graph::apply_set(*desc, registry, set);
        CHECK_MESSAGE(d.empty(), set);
    }
    Scene scene = make_default_scene();
    graph::CompileOptions options;
    options.screen = {64, 48};
    options.repeat_sets = passes::builtin_registry().set_sizes(&scene);
    const auto result = graph::compile(*desc, registry, options);
    for (const auto& d : result.diagnostics)
        MESSAGE(d.message);
    REQUIRE(result.ok());
    const graph::CompiledGraph& plan = *result.graph;
    for (const char* name : {"env_cube", "irradiance_cube", "prefiltered_cube", "brdf_lut"}) {
        const int r = plan.find_resource(name);
        REQUIRE_MESSAGE(r >= 0, name);
        const auto& res = plan.resources[std::size_t(r)];
        CHECK_MESSAGE(res.persistent, name);
        REQUIRE(res.physical >= 0);
        // Never aliased: the texture holds this resource (and its mip levels) only.
        for (const int other : plan.physical[std::size_t(res.physical)].resources) {
            const std::string& n = plan.resources[std::size_t(other)].name;
            CHECK_MESSAGE((n == name || n.rfind(std::string(name) + ".mip[", 0) == 0), n);
        }
    }
    // The prefiltered roughnesses are the mip levels of one cube.
    const auto& pre =
        plan
            .physical[std::size_t(
                plan.resources[std::size_t(plan.find_resource("prefiltered_cube"))].physical)]
            .desc;
    CHECK(pre.layers == 6);
    CHECK(pre.mips == 6);
    CHECK(plan.bytes_persistent > 0);

    const Camera cam = test::look_camera({0, 1.5f, 4}, {0, 0.5f, 0}, 0.1f, 50.0f, 45.0f);
    auto frame = test::make_frame(std::move(scene), cam, options.screen);
    graph::Executor ex;
    ex.set_plan(plan, &frame->scene);
    std::size_t mark = passes::ibl_bake_log().size();
    ex.execute(frame->frame);
    CHECK(passes::ibl_bake_log().size() - mark == 4);
    mark = passes::ibl_bake_log().size();
    ex.execute(frame->frame);
    CHECK(passes::ibl_bake_log().size() == mark);  // frame 2: nothing recomputed
    const Image out = ex.read_back(plan.output);
    REQUIRE(out.f32.size() == std::size_t(64 * 48 * 4));
    int nonfinite = 0;
    double top = 0.0;  // the top row is sky (the skybox), not the clear colour (0.03 → sRGB 0.19)
    for (float v : out.f32)
        nonfinite += !std::isfinite(v);
    for (int x = 0; x < 64; ++x)
        top += out.f32[std::size_t(x) * 4 + 2];
    CHECK(nonfinite == 0);
    CHECK(top / 64.0 > 0.5);
}

// The one-time precompute cost at the declared default sizes for a 1k HDR, printed per pass:
// the first run bakes every product, the second loads each from the disk cache and is far cheaper
// (seconds against milliseconds on llvmpipe; the check allows the cached run a quarter of the
// cold one, a margin of about 100x over what it needs).
TEST_CASE("IBL: precompute cost of a 1k HDR at the default sizes") {
    test::GlErrorGuard guard;
    const auto hdr = test::asset_or_skip("hdri/royal_esplanade_1k.hdr");
    if (hdr.empty()) return;
    test::use_temp_cache("ibl-timing");
    const auto& registry = passes::builtin_registry();
    auto def = [&](const char* type, const char* param) {
        return std::get<int>(registry.find(type)->find_param(param)->default_value);
    };
    test::IblSizes s;
    s.env = def("EnvironmentCubemap", "size");
    s.irradiance = def("DiffuseIrradiance", "size");
    s.prefiltered = def("SpecularPrefilter", "size");
    s.levels = def("SpecularPrefilter", "levels");
    s.samples = def("SpecularPrefilter", "samples");
    s.lut = def("BRDFLut", "size");
    s.lut_samples = def("BRDFLut", "samples");
    double bake_ms[2] = {0.0, 0.0};
    for (const bool cached : {false, true}) {
        const std::size_t mark = passes::ibl_bake_log().size();
        const auto t0 = std::chrono::steady_clock::now();
        test::IblChain chain(hdr.string(), "sky", s);
        chain.run();
        glFinish();
        const double total =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        std::printf("IBL precompute, %s (%s):\n",
                    cached ? "second run, from the disk cache" : "first run, baked",
                    hdr.filename().string().c_str());
        const auto& log = passes::ibl_bake_log();
        CHECK(log.size() - mark ==
              4);  // EnvironmentCubemap, DiffuseIrradiance, SpecularPrefilter, BRDFLut
        for (std::size_t i = mark; i < log.size(); ++i) {
            std::printf("  %-20s %9.1f ms%s\n", log[i].type.c_str(), log[i].ms,
                        log[i].cache_hit ? " (cache hit)" : "");
            CHECK(log[i].cache_hit == cached);
            bake_ms[cached] += log[i].ms;
        }
        std::printf("  %-20s %9.1f ms (including shader builds)\n", "total", total);
    }
    CHECK(bake_ms[1] < 0.25 * bake_ms[0]);
}
