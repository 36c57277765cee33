// libFuzzer target: pipeline JSON → parse_pipeline → (--set / --disable edits) → compile against
// the built-in pass declarations → every plan export. No GL: declaring pass types only builds
// PassType structs.
//
// Input: optional leading lines "@set pass.param=value" / "@disable pass" (the command line's
// edits), then the JSON text. The input's length picks the compile options (screen size, number
// of shadow lights, cull / alias switches) so they vary without spending bytes.
//
// Nothing here may throw: every problem is a Diagnostic. Checked contracts: diagnostics iff no
// graph; to_json_text() of a parsed desc parses again to the same text.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_common.h"
#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/plan.h"
#include "passes/registry.h"

namespace {

using namespace facet::graph;

struct Edit {
    bool disable = false;
    std::string text;
};

// Splits the "@..." edit lines off the front; returns the JSON text that follows.
std::string split_edits(const std::string& input, std::vector<Edit>& edits) {
    std::size_t pos = 0;
    while (pos < input.size() && input[pos] == '@' && edits.size() < 8) {
        std::size_t end = input.find('\n', pos);
        if (end == std::string::npos) end = input.size();
        const std::string line = input.substr(pos, end - pos);
        if (line.rfind("@set ", 0) == 0)
            edits.push_back({false, line.substr(5)});
        else if (line.rfind("@disable ", 0) == 0)
            edits.push_back({true, line.substr(9)});
        pos = end < input.size() ? end + 1 : end;
    }
    return input.substr(pos);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    facet::fuzz::quiet_logs();
    (void)facet::passes::builtin_registry();  // built once, outside the timed runs
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    std::vector<Edit> edits;
    const std::string text = split_edits(input, edits);

    const PassRegistry& registry = facet::passes::builtin_registry();
    std::vector<Diagnostic> diagnostics;
    std::optional<PipelineDesc> desc = parse_pipeline(text, "fuzz.json", diagnostics);
    if (!desc) {
        if (diagnostics.empty()) __builtin_trap();  // a refusal must say why
        (void)format_all(diagnostics);
        return 0;
    }

    // The Save button's round trip: what we write must read back as the same pipeline.
    const std::string saved = to_json_text(*desc);
    {
        std::vector<Diagnostic> again;
        const auto reparsed = parse_pipeline(saved, "saved.json", again);
        if (!reparsed || to_json_text(*reparsed) != saved) __builtin_trap();
    }

    for (const Edit& e : edits) {
        auto d = e.disable ? apply_disable(*desc, e.text) : apply_set(*desc, registry, e.text);
        (void)format_all(d);
    }

    CompileOptions options;
    const std::size_t k = size % 7;
    static const Extent kScreens[] = {{1280, 720}, {1, 1}, {16384, 16384}, {3, 5000}};
    options.screen = kScreens[k % 4];
    options.with_set("shadow_lights", int(k % 5))
        .with_set("transmissive_scene", int(k % 2));  // 0..4
    options.with_set("point_shadow_lights", int(k / 5 % 3));
    options.cull = k != 5;
    options.alias = k != 6;
    const CompileResult result = compile(*desc, registry, options);
    if (result.ok() != result.diagnostics.empty()) __builtin_trap();
    (void)format_all(result.diagnostics);
    if (result.graph) {
        (void)plan_to_text(*result.graph);
        (void)plan_to_dot(*result.graph);
        (void)plan_to_json(*result.graph);
    }
    return 0;
}
