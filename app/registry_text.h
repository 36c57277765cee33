#pragma once
// `facet graph --params`: every pass type's declared slots and parameters as plain text, read
// from the registry (the same declarations the compiler, --set and the panel use).
#include <string>

#include "graph/pass_registry.h"

namespace facet::app {

std::string describe_pass_types(const graph::PassRegistry& registry);
// "int 64..8192", "float 0..10", "enum reinhard|aces|...", "color", "bool".
std::string describe_param_type(const graph::ParamDecl& param);

}  // namespace facet::app
