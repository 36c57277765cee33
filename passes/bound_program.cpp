#include "passes/bound_program.h"

#include <algorithm>
#include <stdexcept>

#include "core/gl/gl.h"
#include "core/gl/program_reflect.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

const NamedUnit* entry_for(const std::vector<NamedUnit>& table, std::string_view name) {
    for (const NamedUnit& e : table)
        if (e.name == name) return &e;
    return nullptr;
}

std::string resource_name(GLuint program, GLenum interface, GLuint index) {
    const GLenum prop = GL_NAME_LENGTH;
    GLint length = 0;
    glGetProgramResourceiv(program, interface, index, 1, &prop, 1, nullptr, &length);
    std::string name(std::size_t(std::max(length, 1)), '\0');
    GLsizei written = 0;
    glGetProgramResourceName(program, interface, index, GLsizei(name.size()), &written,
                             name.data());
    name.resize(std::size_t(written));
    return name;
}

// The active blocks of one interface (GL_UNIFORM_BLOCK, GL_SHADER_STORAGE_BLOCK): index, name.
std::vector<std::pair<GLuint, std::string>> active_blocks(GLuint program, GLenum interface) {
    GLint count = 0;
    glGetProgramInterfaceiv(program, interface, GL_ACTIVE_RESOURCES, &count);
    std::vector<std::pair<GLuint, std::string>> out;
    for (GLint i = 0; i < count; ++i)
        out.emplace_back(GLuint(i), resource_name(program, interface, GLuint(i)));
    return out;
}

[[noreturn]] void unfed(const std::string& label, const char* what, const std::string& name) {
    throw std::logic_error(label + ": " + what + " '" + name +
                           "' is read by the shaders but the pass binds nothing to it");
}

}  // namespace

ProgramInterface& ProgramInterface::operator+=(const ProgramInterface& other) {
    samplers.insert(samplers.end(), other.samplers.begin(), other.samplers.end());
    uniform_blocks.insert(uniform_blocks.end(), other.uniform_blocks.begin(),
                          other.uniform_blocks.end());
    storage_blocks.insert(storage_blocks.end(), other.storage_blocks.begin(),
                          other.storage_blocks.end());
    return *this;
}

void bind_program_interface(GLuint program, const std::string& label,
                            const ProgramInterface& iface) {
    // Everything is checked before anything is set, so a refused program is left untouched.
    const std::vector<gl::SamplerUniform> samplers = gl::program_samplers(program);
    const auto ubos = active_blocks(program, GL_UNIFORM_BLOCK);
    const auto ssbos = active_blocks(program, GL_SHADER_STORAGE_BLOCK);
    for (const auto& s : samplers)
        if (!entry_for(iface.samplers, s.name)) unfed(label, "sampler", s.name);
    for (const auto& [index, name] : ubos)
        if (!entry_for(iface.uniform_blocks, name)) unfed(label, "uniform block", name);
    for (const auto& [index, name] : ssbos)
        if (!entry_for(iface.storage_blocks, name)) unfed(label, "storage block", name);

    for (const auto& s : samplers)
        glProgramUniform1i(program, s.location, GLint(entry_for(iface.samplers, s.name)->unit));
    for (const auto& [index, name] : ubos)
        glUniformBlockBinding(program, index, entry_for(iface.uniform_blocks, name)->unit);
    for (const auto& [index, name] : ssbos)
        glShaderStorageBlockBinding(program, index, entry_for(iface.storage_blocks, name)->unit);
}

BoundProgram::BoundProgram(gl::Program program, const std::string& label,
                           const ProgramInterface& iface)
    : program_(std::move(program)) {
    const GLuint id = program_.id();
    bind_program_interface(id, label, iface);
    GLint count = 0;
    glGetProgramInterfaceiv(id, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    const GLenum props[] = {GL_LOCATION, GL_TYPE};
    for (GLint i = 0; i < count; ++i) {
        GLint values[2] = {-1, 0};
        glGetProgramResourceiv(id, GL_UNIFORM, GLuint(i), 2, props, 2, nullptr, values);
        // Block members have no location; samplers are bound above.
        if (values[0] < 0 || gl::is_sampler_type(unsigned(values[1]))) continue;
        std::string name = resource_name(id, GL_UNIFORM, GLuint(i));
        // An array is listed as "u_x[0]": its location is the array's.
        if (name.size() > 3 && name.compare(name.size() - 3, 3, "[0]") == 0)
            name.resize(name.size() - 3);
        uniforms_.emplace_back(std::move(name), values[0]);
    }
    view_proj_ = uniform("u_view_proj");
    model_ = uniform("u_model");
    normal_matrix_ = uniform("u_normal_matrix");
}

GLint BoundProgram::uniform(std::string_view name) const {
    for (const auto& [n, location] : uniforms_)
        if (n == name) return location;
    return -1;
}

BoundProgram build_bound_program(const std::string& where, const gl::ProgramDesc& desc,
                                 const ProgramInterface& iface,
                                 std::vector<std::filesystem::path>& watched) {
    return BoundProgram(build_named_program(where, desc, watched), desc.label, iface);
}

}  // namespace facet::passes
