#pragma once
// What a linked program declares, read back from GL (program interface queries), so passes bind
// by the names their shaders use instead of numbers mirrored between C++ and GLSL.
#include <string>
#include <string_view>
#include <vector>

namespace facet::gl {

struct SamplerUniform {
    std::string name;  // "u_src"
    int location = -1;
    unsigned type = 0;  // GL_SAMPLER_2D, …
};

// The program's active sampler uniforms (those the linker kept), in GL's order.
std::vector<SamplerUniform> program_samplers(unsigned program);

// True for GLSL sampler types (float, int and unsigned, shadow, array, cube, multisample).
bool is_sampler_type(unsigned type);

}  // namespace facet::gl
