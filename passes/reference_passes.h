#pragma once
// The pass types of the speed/accuracy work (ReferenceShadow, ShadowMask, Downsample), declared
// like every built-in (passes/registry.cpp lists them too).
#include <vector>

#include "core/gl/shader.h"
#include "graph/pass_registry.h"

namespace facet::passes {

graph::PassType declare_ReferenceShadow();
graph::PassType declare_ShadowMask();
graph::PassType declare_Downsample();
std::vector<gl::ProgramDesc> programs_ReferenceShadow();
std::vector<gl::ProgramDesc> programs_ShadowMask();
std::vector<gl::ProgramDesc> programs_Downsample();

// builtin_registry() plus whichever of the three it does not list yet (one registry for the
// benchmark and the stability suite, whatever the state of registry.cpp).
const graph::PassRegistry& reference_registry();

}  // namespace facet::passes
