#include "passes/fullscreen_draw.h"

#include "passes/pass_common.h"

#include <stdexcept>

namespace facet::passes {

void FullscreenProgram::build(const graph::PrepareContext& ctx, const gl::ProgramDesc& desc) {
    watched_.clear();
    program_ = build_pass_program(ctx, desc, watched_);
    if (!vao_) vao_ = make_empty_vao(desc.label + "/vao");
    reflect(desc.label);
}

void FullscreenProgram::rebuild(const std::string& where, const gl::ProgramDesc& desc) {
    watched_.clear();
    program_ = build_named_program(where, desc, watched_);
    if (!vao_) vao_ = make_empty_vao(desc.label + "/vao");
    reflect(desc.label);
}

void FullscreenProgram::reflect(const std::string& label) {
    label_ = label;
    samplers_ = gl::program_samplers(program_.id());
    uniforms_ = gl::ProgramUniforms(program_.id(), label);
}

void FullscreenProgram::draw(std::initializer_list<FullscreenInput> inputs,
                             FullscreenBlend blend) const {
    // Which of the program's samplers each input feeds, checked before anything is bound.
    std::vector<int> location(inputs.size(), -1);
    std::vector<bool> fed(samplers_.size(), false);
    std::size_t k = 0;
    for (const FullscreenInput& in : inputs) {
        for (std::size_t i = 0; i < samplers_.size(); ++i)
            if (samplers_[i].name == in.name) {
                location[k] = samplers_[i].location;
                fed[i] = true;
            }
        if (location[k] < 0) {
            std::string active;
            for (const auto& s : samplers_)
                active += (active.empty() ? "" : ", ") + s.name;
            throw std::logic_error(label_ + ": the shaders have no active sampler '" +
                                   std::string(in.name) +
                                   "' (they have: " + (active.empty() ? "none" : active) + ")");
        }
        ++k;
    }
    for (std::size_t i = 0; i < samplers_.size(); ++i)
        if (!fed[i])
            throw std::logic_error(label_ + ": sampler '" + samplers_[i].name +
                                   "' is read by the shaders but the pass binds nothing to it");

    reset_gl_state();
    if (blend == FullscreenBlend::Add) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
    }
    glUseProgram(program_.id());
    GLuint unit = graph::PassContext::kFirstInputUnit;
    k = 0;
    for (const FullscreenInput& in : inputs) {
        glProgramUniform1i(program_.id(), location[k++], GLint(unit));
        glBindTextureUnit(unit, in.texture);
        glBindSampler(unit, in.sampler);
        ++unit;
    }
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    for (GLuint u = graph::PassContext::kFirstInputUnit; u < unit; ++u) {
        glBindSampler(u, 0);
        glBindTextureUnit(u, 0);
    }
    glUseProgram(0);
    if (blend != FullscreenBlend::None) glDisable(GL_BLEND);
}

gl::Sampler make_clamp_sampler(std::string_view label, GLenum filter) {
    gl::Sampler s(label);
    glSamplerParameteri(s.id(), GL_TEXTURE_MIN_FILTER, GLint(filter));
    glSamplerParameteri(s.id(), GL_TEXTURE_MAG_FILTER, GLint(filter));
    glSamplerParameteri(s.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(s.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(s.id(), GL_TEXTURE_COMPARE_MODE, GL_NONE);
    return s;
}

}  // namespace facet::passes
