#include "core/gl/program_uniforms.h"

#include <algorithm>
#include <stdexcept>

#include "core/gl/gl.h"
#include "core/gl/program_reflect.h"

namespace facet::gl {

bool is_image_type(unsigned type) {
    static constexpr GLenum kImages[] = {
        GL_IMAGE_1D,
        GL_IMAGE_2D,
        GL_IMAGE_3D,
        GL_IMAGE_CUBE,
        GL_IMAGE_1D_ARRAY,
        GL_IMAGE_2D_ARRAY,
        GL_IMAGE_CUBE_MAP_ARRAY,
        GL_IMAGE_2D_MULTISAMPLE,
        GL_IMAGE_2D_MULTISAMPLE_ARRAY,
        GL_IMAGE_BUFFER,
        GL_IMAGE_2D_RECT,
        GL_INT_IMAGE_2D,
        GL_INT_IMAGE_3D,
        GL_INT_IMAGE_2D_ARRAY,
        GL_INT_IMAGE_CUBE,
        GL_UNSIGNED_INT_IMAGE_2D,
        GL_UNSIGNED_INT_IMAGE_3D,
        GL_UNSIGNED_INT_IMAGE_2D_ARRAY,
        GL_UNSIGNED_INT_IMAGE_CUBE,
    };
    return std::find(std::begin(kImages), std::end(kImages), GLenum(type)) != std::end(kImages);
}

std::vector<ActiveUniform> program_uniforms(unsigned program) {
    std::vector<ActiveUniform> out;
    if (program == 0) return out;
    GLint count = 0;
    glGetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    const GLenum props[] = {GL_TYPE, GL_LOCATION, GL_NAME_LENGTH};
    for (GLint i = 0; i < count; ++i) {
        GLint values[3] = {0, -1, 0};
        glGetProgramResourceiv(program, GL_UNIFORM, GLuint(i), 3, props, 3, nullptr, values);
        if (values[1] < 0) continue;  // a uniform-block member: no location of its own
        std::string name(std::size_t(std::max(values[2], 1)), '\0');
        GLsizei length = 0;
        glGetProgramResourceName(program, GL_UNIFORM, GLuint(i), GLsizei(name.size()), &length,
                                 name.data());
        name.resize(std::size_t(length));
        if (name.ends_with("[0]")) name.resize(name.size() - 3);
        out.push_back({std::move(name), values[1], unsigned(values[0])});
    }
    return out;
}

namespace {

bool takes_unit(const ActiveUniform& u) {
    return is_sampler_type(u.type) || is_image_type(u.type);
}

// "a, b, c" of the uniforms that do (or do not) take a unit, for the error messages.
std::string names_of(const std::vector<ActiveUniform>& uniforms, bool units) {
    std::string names;
    for (const auto& u : uniforms)
        if (takes_unit(u) == units) names += (names.empty() ? "" : ", ") + u.name;
    return names.empty() ? "none" : names;
}

}  // namespace

ProgramUniforms::ProgramUniforms(unsigned program, std::string label)
    : program_(program), label_(std::move(label)), uniforms_(program_uniforms(program)) {}

int ProgramUniforms::optional_location(std::string_view name) const {
    for (const auto& u : uniforms_)
        if (u.name == name && !takes_unit(u)) return u.location;
    return -1;
}

int ProgramUniforms::location(std::string_view name) const {
    const int loc = optional_location(name);
    if (loc < 0)
        throw std::logic_error(label_ + ": the shaders have no active uniform '" +
                               std::string(name) + "' (they have: " + names_of(uniforms_, false) +
                               ")");
    return loc;
}

void ProgramUniforms::bind_units(std::initializer_list<UnitBinding> units) const {
    std::vector<int> location;
    for (const UnitBinding& b : units) {
        int loc = -1;
        for (const auto& u : uniforms_)
            if (u.name == b.name && takes_unit(u)) loc = u.location;
        if (loc < 0)
            throw std::logic_error(label_ + ": the shaders have no active sampler or image '" +
                                   std::string(b.name) +
                                   "' (they have: " + names_of(uniforms_, true) + ")");
        location.push_back(loc);
    }
    for (const auto& u : uniforms_) {
        if (!takes_unit(u)) continue;
        bool fed = false;
        for (const UnitBinding& b : units)
            fed = fed || u.name == b.name;
        if (!fed)
            throw std::logic_error(label_ + ": " +
                                   (is_image_type(u.type) ? "image '" : "sampler '") + u.name +
                                   "' is used by the shaders but the pass binds nothing to it");
    }
    std::size_t k = 0;
    for (const UnitBinding& b : units)
        glProgramUniform1i(GLuint(program_), location[k++], GLint(b.unit));
}

}  // namespace facet::gl
