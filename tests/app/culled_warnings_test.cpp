// A pass the file enables but the plan culls is a warning for `facet render` / `view`, with the
// compiler's reason; a pass the user disabled is not.
#include <doctest/doctest.h>

#include "app/culled_warnings.h"
#include "core/build_paths.h"
#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "passes/registry.h"

using namespace facet;

namespace {

graph::CompiledGraph compile_text(const std::string& text) {
    std::vector<graph::Diagnostic> diags;
    auto desc = graph::parse_pipeline(text, "late.json", diags);
    REQUIRE_MESSAGE(desc, graph::format_all(diags));
    graph::CompileOptions opt;
    opt.screen = {64, 48};
    opt.with_set("shadow_lights", 1)
        .with_set("point_shadow_lights", 0)
        .with_set("transmissive_scene", 0)
        .with_set("sheen_scene", 0);
    auto result = graph::compile(*desc, passes::builtin_registry(), opt);
    REQUIRE_MESSAGE(result.ok(), graph::format_all(result.diagnostics));
    return std::move(*result.graph);
}

// DebugView before Tonemap: Tonemap's later write of `ldr` is what reaches the output.
const char* kDebugBeforeTonemap = R"({
  "pipeline": "late",
  "passes": [
    {"name": "forward", "type": "PBRForward", "outputs": {"color": "hdr", "depth": "depth"}},
    {"name": "debug", "type": "DebugView", "inputs": {"hdr": "hdr"},
     "outputs": {"ldr": "ldr", "depth": "debug_depth"}, "params": {"view": "normal"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hdr"}, "outputs": {"ldr": "ldr"}},
    {"name": "grade", "type": "Tonemap", "enabled": false, "inputs": {"hdr": "hdr"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})";

}  // namespace

TEST_CASE(
    "culled warnings: an enabled pass that cannot reach the output is named with the reason") {
    const auto plan = compile_text(kDebugBeforeTonemap);
    const auto lines = app::culled_pass_warnings(plan, "late.json");
    REQUIRE(lines.size() == 1);  // "grade" is disabled: no warning for it
    CHECK(lines[0] ==
          "pipeline late.json: pass 'debug' (DebugView) is enabled but does not run: nothing it "
          "writes (ldr, debug_depth) reaches the output 'ldr' (`facet graph late.json` shows the "
          "plan)");
}

TEST_CASE("culled warnings: none for the shipped debug pipeline, whose DebugView comes last") {
    std::vector<graph::Diagnostic> diags;
    auto desc =
        graph::load_pipeline(std::string(FACET_SOURCE_ROOT) + "/pipelines/debug.json", diags);
    REQUIRE(desc);
    graph::CompileOptions opt;
    opt.screen = {64, 48};
    opt.with_set("shadow_lights", 2)
        .with_set("point_shadow_lights", 0)
        .with_set("transmissive_scene", 0)
        .with_set("sheen_scene", 0);
    auto result = graph::compile(*desc, passes::builtin_registry(), opt);
    REQUIRE(result.ok());
    CHECK(app::culled_pass_warnings(*result.graph, "debug.json").empty());
}
