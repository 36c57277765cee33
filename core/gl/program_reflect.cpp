#include "core/gl/program_reflect.h"

#include <algorithm>

#include "core/gl/gl.h"
#include "core/gl/program_uniforms.h"

namespace facet::gl {

bool is_sampler_type(unsigned type) {
    static constexpr GLenum kSamplers[] = {
        GL_SAMPLER_1D,
        GL_SAMPLER_2D,
        GL_SAMPLER_3D,
        GL_SAMPLER_CUBE,
        GL_SAMPLER_1D_SHADOW,
        GL_SAMPLER_2D_SHADOW,
        GL_SAMPLER_1D_ARRAY,
        GL_SAMPLER_2D_ARRAY,
        GL_SAMPLER_1D_ARRAY_SHADOW,
        GL_SAMPLER_2D_ARRAY_SHADOW,
        GL_SAMPLER_2D_MULTISAMPLE,
        GL_SAMPLER_2D_MULTISAMPLE_ARRAY,
        GL_SAMPLER_CUBE_SHADOW,
        GL_SAMPLER_BUFFER,
        GL_SAMPLER_2D_RECT,
        GL_SAMPLER_2D_RECT_SHADOW,
        GL_SAMPLER_CUBE_MAP_ARRAY,
        GL_SAMPLER_CUBE_MAP_ARRAY_SHADOW,
        GL_INT_SAMPLER_2D,
        GL_INT_SAMPLER_3D,
        GL_INT_SAMPLER_CUBE,
        GL_INT_SAMPLER_2D_ARRAY,
        GL_UNSIGNED_INT_SAMPLER_2D,
        GL_UNSIGNED_INT_SAMPLER_3D,
        GL_UNSIGNED_INT_SAMPLER_CUBE,
        GL_UNSIGNED_INT_SAMPLER_2D_ARRAY,
    };
    return std::find(std::begin(kSamplers), std::end(kSamplers), GLenum(type)) !=
           std::end(kSamplers);
}

std::vector<SamplerUniform> program_samplers(unsigned program) {
    // The samplers among the active uniforms (one interface query, core/gl/program_uniforms.h).
    std::vector<SamplerUniform> out;
    for (ActiveUniform& u : program_uniforms(program))
        if (is_sampler_type(u.type)) out.push_back({std::move(u.name), u.location, u.type});
    return out;
}

}  // namespace facet::gl
