#pragma once
#include "graph/pass_registry.h"

namespace facet::passes {

// Every built-in pass type, registered once (passes/registry.cpp lists them, one line each).
const graph::PassRegistry& builtin_registry();

}  // namespace facet::passes
