#pragma once
// Warnings for the passes a pipeline file enables but its plan does not run. A user who wrote a
// pass expects it to do something: DebugView listed before Tonemap writes an `ldr` that Tonemap
// overwrites, so it is culled, and without a word that looks like DebugView being broken.
// Passes the user disabled (in the file or with --disable) are not warned about.
#include <string>
#include <vector>

#include "graph/plan.h"

namespace facet::app {

// One line per culled, enabled pass: "pipeline debug.json: pass 'debug' (DebugView) is enabled
// but does not run: <the compiler's reason> (facet graph shows the plan)".
std::vector<std::string> culled_pass_warnings(const graph::CompiledGraph& plan,
                                              const std::string& pipeline_name);

}  // namespace facet::app
