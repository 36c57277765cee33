#pragma once
// A pipeline file with the command line's edits applied: load_pipeline, then every --set and
// --disable in order. Shared by the Host (render, view, hot reload) and `facet graph`.
#include <optional>
#include <string>
#include <vector>

#include "graph/diagnostics.h"
#include "graph/pipeline_desc.h"

namespace facet::app {

// False (with every problem in `diagnostics`) when the file cannot be read or parsed or an
// edit does not apply. All edits are tried, so one run reports every bad --set.
bool load_edited_pipeline(const std::string& path, const std::vector<std::string>& sets,
                          const std::vector<std::string>& disables, graph::PipelineDesc& out,
                          std::vector<graph::Diagnostic>& diagnostics);

// The same with --env / --no-cache applied first (see app/environment_setup.h), so an explicit
// --set still wins. An environment for a pipeline without an EnvironmentCubemap pass is an error.
bool load_edited_pipeline(const std::string& path, const std::optional<std::string>& env,
                          bool no_cache, const std::vector<std::string>& sets,
                          const std::vector<std::string>& disables, graph::PipelineDesc& out,
                          std::vector<graph::Diagnostic>& diagnostics);

}  // namespace facet::app
