#include "app/pipeline_load.h"

#include "app/environment_setup.h"
#include "graph/compiler.h"
#include "passes/registry.h"

namespace facet::app {

bool load_edited_pipeline(const std::string& path, const std::vector<std::string>& sets,
                          const std::vector<std::string>& disables, graph::PipelineDesc& out,
                          std::vector<graph::Diagnostic>& diagnostics) {
    return load_edited_pipeline(path, std::nullopt, false, sets, disables, out, diagnostics);
}

bool load_edited_pipeline(const std::string& path, const std::optional<std::string>& env,
                          bool no_cache, const std::vector<std::string>& sets,
                          const std::vector<std::string>& disables, graph::PipelineDesc& out,
                          std::vector<graph::Diagnostic>& diagnostics) {
    const std::size_t before = diagnostics.size();
    auto desc = graph::load_pipeline(path, diagnostics);
    if (!desc) {
        if (diagnostics.size() == before)
            diagnostics.push_back({graph::ErrorCode::MalformedJson, path, "", 0, 0,
                                   "cannot read the pipeline file", ""});
        return false;
    }
    if (std::string message; !apply_environment(*desc, env, no_cache, message))
        diagnostics.push_back({graph::ErrorCode::BadOverride, path, "", 0, 0, message, ""});
    for (const auto& s : sets) {
        auto d = graph::apply_set(*desc, passes::builtin_registry(), s);
        diagnostics.insert(diagnostics.end(), d.begin(), d.end());
    }
    for (const auto& p : disables) {
        auto d = graph::apply_disable(*desc, p);
        diagnostics.insert(diagnostics.end(), d.begin(), d.end());
    }
    if (diagnostics.size() != before) return false;
    out = std::move(*desc);
    return true;
}

}  // namespace facet::app
