#pragma once
// Reference documentation generated from the declarations themselves (the README's pass
// reference and error list are produced from these, so they cannot drift from the code).
#include <string>

#include "graph/pass_registry.h"

namespace facet::graph {

// One section per pass type (sorted by name): help, a slots table (direction, kind, access,
// samples, required/fallback, array, init, help) and a params table (type, default, range or
// choices, help). GitHub-flavoured Markdown, deterministic.
std::string registry_to_markdown(const PassRegistry& registry);

// The error catalogue as a Markdown table: code, name, meaning.
std::string errors_to_markdown();

}  // namespace facet::graph
