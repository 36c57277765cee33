#include "core/gl/program_reflect.h"

#include <algorithm>

#include "core/gl/gl.h"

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
    std::vector<SamplerUniform> out;
    if (program == 0) return out;
    GLint count = 0;
    glGetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    const GLenum props[] = {GL_TYPE, GL_LOCATION, GL_NAME_LENGTH};
    for (GLint i = 0; i < count; ++i) {
        GLint values[3] = {0, -1, 0};
        glGetProgramResourceiv(program, GL_UNIFORM, GLuint(i), 3, props, 3, nullptr, values);
        if (!is_sampler_type(unsigned(values[0])) || values[1] < 0) continue;
        std::string name(std::size_t(std::max(values[2], 1)), '\0');
        GLsizei length = 0;
        glGetProgramResourceName(program, GL_UNIFORM, GLuint(i), GLsizei(name.size()), &length,
                                 name.data());
        name.resize(std::size_t(length));
        out.push_back({std::move(name), values[1], unsigned(values[0])});
    }
    return out;
}

}  // namespace facet::gl
