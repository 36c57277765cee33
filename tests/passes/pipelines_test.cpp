// Every pipeline in pipelines/ compiles against scenes with 0, 1 and 2 shadow-casting lights
// and renders a frame with the real compiler and executor without GL errors and with a sane
// image; the default pipeline's structure is as documented.
#include <filesystem>
#include <set>

#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "passes/registry.h"
#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> pipeline_files() {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(fs::path(FACET_SOURCE_ROOT) / "pipelines"))
        if (e.path().extension() == ".json") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

std::optional<graph::CompiledGraph> compile_file(const fs::path& file, int lights, graph::Extent size) {
    std::vector<graph::Diagnostic> diags;
    auto desc = graph::load_pipeline(file.string(), diags);
    if (!desc) {
        FAIL_CHECK(graph::format_all(diags));
        return std::nullopt;
    }
    graph::CompileOptions opt;
    opt.screen = size;
    opt.shadow_lights = lights;
    auto result = graph::compile(*desc, passes::builtin_registry(), opt);
    if (!result.ok()) {
        FAIL_CHECK(graph::format_all(result.diagnostics));
        return std::nullopt;
    }
    return std::move(*result.graph);
}

Scene scene_with_lights(int n) {
    Scene s = make_default_scene();
    s.lights.resize(std::size_t(n));
    return s;
}

}  // namespace

TEST_CASE("every pipeline compiles against 0, 1 and 2 lights and renders without GL errors") {
    test::GlErrorGuard guard;
    const auto files = pipeline_files();
    REQUIRE(files.size() >= 4);
    const graph::Extent size{64, 48};
    for (const auto& file : files) {
        for (int lights : {0, 1, 2}) {
            CAPTURE(file.filename().string());
            CAPTURE(lights);
            // To stderr at once, so that a driver crash still names the pipeline.
            std::fprintf(stderr, "pipeline %s, %d lights\n", file.filename().c_str(), lights);
            auto g = compile_file(file, lights, size);
            if (!g) continue;
            Scene scene = scene_with_lights(lights);
            const Camera cam = scene.cameras[0];
            auto tf = test::make_frame(std::move(scene), cam, size);
            graph::Executor ex;
            ex.set_plan(*g, &tf->scene);
            for (int frame = 0; frame < 2; ++frame) ex.execute(tf->frame);
            const Image img = ex.read_back(g->output);
            REQUIRE(img.width == size.width);
            REQUIRE(img.height == size.height);
            REQUIRE(img.is_float);
            std::set<int> values;
            bool finite = true;
            for (float v : img.f32) {
                finite = finite && std::isfinite(v) && v >= 0.0f && v <= 1.0f;
                values.insert(int(v * 255.0f + 0.5f));
            }
            CHECK(finite);
            // A picture, not a cleared target (with no light only the ambient term, if any, shades it).
            CHECK(values.size() > (lights > 0 ? 8u : 1u));
            // ShadowDepth × N: N comes from the scene.
            int shadow_passes = 0;
            for (const auto& p : g->passes) shadow_passes += p.type_name == "ShadowDepth";
            const bool uses_shadows = file.filename() != "forward_noshadow.json" &&
                                      std::any_of(g->passes.begin(), g->passes.end(), [](const auto& p) {
                                          return p.type_name == "PBRForward" || p.type_name == "DebugView";
                                      });
            // reference.json replaces shadow maps with exact visibility (ReferenceShadow).
            const bool reference = file.filename() == "reference.json";
            if (reference)
                CHECK(std::any_of(g->passes.begin(), g->passes.end(),
                                  [](const auto& p) { return p.type_name == "ReferenceShadow"; }));
            else if (uses_shadows && file.filename() != "forward_ibl.json")
                CHECK(shadow_passes == lights);
        }
    }
}

TEST_CASE("forward.json is ShadowDepth x N -> PBRForward at 4x MSAA -> MSAAResolve -> Tonemap") {
    auto g = compile_file(fs::path(FACET_SOURCE_ROOT) / "pipelines" / "forward.json", 2, {64, 48});
    REQUIRE(g);
    std::vector<std::string> types;
    for (const auto& p : g->passes) types.push_back(p.type_name);
    CHECK(types == std::vector<std::string>{"ShadowDepth", "ShadowDepth", "PBRForward", "MSAAResolve", "Tonemap"});
    const auto& fw = g->passes[std::size_t(g->find_pass("forward"))];
    const auto* color = fw.output("color");
    REQUIRE(color);
    CHECK(g->resources[std::size_t(color->resources[0])].desc.samples == 4);
    const auto& sh = g->passes[std::size_t(g->find_pass("shadow[0]"))];
    const auto& map = g->resources[std::size_t(sh.output("depth")->resources[0])].desc;
    CHECK(map.format == graph::Format::Depth32F);
    CHECK(map.width == 2048);
    const auto& out = g->resources[std::size_t(g->output)].desc;
    CHECK(out.format == graph::Format::RGBA8);
    CHECK(out.samples == 1);
}
