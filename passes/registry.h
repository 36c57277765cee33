#pragma once
#include <string>
#include <vector>

#include "core/gl/shader.h"
#include "graph/pass_registry.h"

namespace facet::passes {

// Every built-in pass type, registered once (passes/registry.cpp lists them, one line each).
const graph::PassRegistry& builtin_registry();

// Every GL program a built-in pass can build (each define variant), with its pass type: what
// the offline shader check (glslangValidator) and the compile-all test go through.
struct PassProgram {
    std::string pass_type;
    gl::ProgramDesc desc;
};
std::vector<PassProgram> builtin_programs();
// Programs that belong to no pass type: the bench's shading floor (bench/lib/bench_floor.cpp).
// Listed so the offline GLSL checks and the every-shader-is-used test see them.
gl::ProgramDesc shading_floor_program();

}  // namespace facet::passes
