#include "app/culled_warnings.h"

#include "core/log.h"

namespace facet::app {

std::vector<std::string> culled_pass_warnings(const graph::CompiledGraph& plan,
                                              const std::string& pipeline_name) {
    std::vector<std::string> out;
    for (const graph::CulledPass& c : plan.culled) {
        if (c.reason == "disabled") continue;  // the user asked for it
        // A repeat over an empty set (no point lights in this scene): nothing to run, and
        // nothing the user would change.
        if (c.reason.rfind("repeat \"", 0) == 0) continue;
        out.push_back(log::format("pipeline {}: pass '{}' ({}) is enabled but does not run: {} "
                                  "(`facet graph {}` shows the plan)",
                                  pipeline_name, c.name, c.type_name, c.reason, pipeline_name));
    }
    return out;
}

}  // namespace facet::app
