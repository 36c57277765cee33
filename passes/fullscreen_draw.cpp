#include "passes/fullscreen_draw.h"

#include "passes/pass_common.h"

namespace facet::passes {

void FullscreenProgram::build(const graph::PrepareContext& ctx, const gl::ProgramDesc& desc) {
    watched_.clear();
    program_ = build_pass_program(ctx, desc, watched_);
    if (!vao_) vao_ = make_empty_vao(desc.label + "/vao");
}

void FullscreenProgram::rebuild(const std::string& where, const gl::ProgramDesc& desc) {
    watched_.clear();
    program_ = build_named_program(where, desc, watched_);
    if (!vao_) vao_ = make_empty_vao(desc.label + "/vao");
}

void FullscreenProgram::draw(std::initializer_list<FullscreenInput> inputs,
                             FullscreenBlend blend) const {
    reset_gl_state();
    if (blend == FullscreenBlend::Add) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
    }
    glUseProgram(program_.id());
    GLuint unit = graph::PassContext::kFirstInputUnit;
    for (const FullscreenInput& in : inputs) {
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
