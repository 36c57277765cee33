// `facet graph`: compile a pipeline without a GPU and print the plan; export dot / plan.json.
#include <fstream>

#include "app/cli.h"
#include "app/command_util.h"
#include "app/commands.h"
#include "app/errors.h"
#include "app/pipeline_load.h"
#include "app/registry_text.h"
#include "app/scene_loader.h"
#include "graph/compiler.h"
#include "graph/registry_docs.h"
#include "passes/registry.h"
#include "passes/shadow_sets.h"

namespace facet::app {

const CommandSpec& graph_spec() {
    static const CommandSpec spec = [] {
        CommandSpec s;
        s.name = "graph";
        s.summary =
            "Compile a pipeline (no GPU needed) and print the plan: pass order, culled passes,\n"
            "each resource's lifetime and physical texture, bytes with and without aliasing.";
        s.synopsis = {"graph PIPELINE [--scene PATH | --lights N] [--size WxH] [--dot FILE] "
                      "[--json FILE]",
                      "graph [PIPELINE] --params [--markdown]"};
        s.positionals = {"PIPELINE"};
        s.optional_positionals = 1;  // --params alone needs no pipeline (checked below)
        s.options = {
            {"--scene", "PATH", "take the number of shadow-casting lights from this model"},
            {"--lights", "N", "number of shadow-casting lights (default: the built-in scene's, 2)"},
            {"--size", "WxH", "screen size for screen-sized resources (default 1280x720)"},
            {"--dot", "FILE", "write the plan as Graphviz dot ('-' = stdout instead of the text)"},
            {"--json", "FILE", "write the plan as plan.json ('-' = stdout instead of the text)"},
            {"--params", "", "list every pass type's slots and declared parameters"},
            {"--markdown", "", "with --params: print the reference as Markdown (docs/passes.md)"},
        };
        add_pipeline_options(s.options, /*pipeline_flag=*/false);  // PIPELINE is positional
        add_debug_options(s.options);
        s.notes = "Example:\n  facet graph pipelines/forward.json --lights 3 --dot plan.dot && "
                  "dot -Tsvg plan.dot > plan.svg\n";
        return s;
    }();
    return spec;
}

int cmd_graph(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    (void)err;
    const CommandSpec& spec = graph_spec();
    const ParsedArgs a = parse_args(spec, args);
    if (a.help) {
        out << format_help(spec);
        return kExitOk;
    }
    if (a.has("--markdown") && !a.has("--params"))
        throw input_error("--markdown goes with --params (the pass reference as Markdown)");
    if (a.has("--params")) {
        if (a.has("--markdown"))
            out << graph::registry_to_markdown(passes::builtin_registry());
        else
            out << describe_pass_types(passes::builtin_registry());
        if (a.positionals.empty()) return kExitOk;
    }
    if (a.positionals.empty())
        throw input_error("missing PIPELINE; usage: facet " + spec.synopsis.front());
    if (a.has("--scene") && a.has("--lights"))
        throw input_error("--scene and --lights both give the light count: use one of them");

    graph::CompileOptions options;
    if (auto s = a.get("--size")) options.screen = parse_size(*s, "--size");
    if (auto n = a.get("--lights")) {
        // N directional shadow casters (no point lights).
        options.repeat_sets = passes::builtin_registry().set_sizes(nullptr);
        options.repeat_sets[passes::kShadowLightsSet] = parse_int(*n, "--lights", 0, 64);
    } else {
        SceneSetup setup;
        setup.path = a.get_or("--scene", "");
        const Scene scene = load_scene(setup);
        options.repeat_sets = passes::builtin_registry().set_sizes(&scene);
    }
    options.cull = !a.has("--no-cull");
    options.alias = !a.has("--no-alias");
    options.poison_transients = a.has("--poison");

    const std::string path = a.positionals.front();
    graph::PipelineDesc desc;
    std::vector<graph::Diagnostic> diags;
    if (!load_edited_pipeline(path, a.all("--set"), a.all("--disable"), desc, diags))
        throw pipeline_load_error(path, diags);
    auto result = graph::compile(desc, passes::builtin_registry(), options);
    if (!result.ok()) throw pipeline_compile_error(path, result.diagnostics);

    const auto dot = a.get("--dot"), json = a.get("--json");
    const bool text_to_stdout = dot != "-" && json != "-";
    if (text_to_stdout) out << graph::plan_to_text(*result.graph);
    if (dot) write_output(*dot, graph::plan_to_dot(*result.graph), out);
    if (json) write_output(*json, graph::plan_to_json(*result.graph), out);
    return kExitOk;
}

}  // namespace facet::app
