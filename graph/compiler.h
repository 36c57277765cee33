#pragma once
// The render-graph compiler: PipelineDesc + pass registry + scene summary → CompiledGraph.
// Phases: expand (repeat, disabled), bind and check slots/params, version and order, cull,
// lifetimes, alias. Plain C++: no GL, no files. All errors of a file are collected.
#include <optional>
#include <vector>

#include "graph/diagnostics.h"
#include "graph/pipeline_desc.h"
#include "graph/plan.h"

namespace facet::graph {

struct CompileResult {
    std::optional<CompiledGraph> graph;  // set iff diagnostics is empty
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return graph.has_value(); }
};

CompileResult compile(const PipelineDesc& desc, const PassRegistry& registry,
                      const CompileOptions& options);

// Command-line edits applied to a desc before compiling (`--set pass.param=value`,
// `--disable pass`). Values parse by the param's declared type. Errors are E030/E031.
struct Override {
    std::string pass, param, value;  // for --set
};
std::vector<Diagnostic> apply_set(PipelineDesc& desc, const PassRegistry& registry,
                                  const std::string& assignment /* "pass.param=value" */);
std::vector<Diagnostic> apply_disable(PipelineDesc& desc, const std::string& pass_name);
// Parses a value string by declared type ("0,0,0" for colours, enum names, true/false).
std::optional<ParamValue> parse_param_value(const ParamDecl& decl, const std::string& text,
                                            std::string& error);

}  // namespace facet::graph
