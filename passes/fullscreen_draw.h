#pragma once
// The shared half of every fullscreen pass (FXAA, SSAO, AOBlur, PostGrade, Downsample, Bloom,
// TAA): one program, an attribute-less VAO, its uniforms by name, and a draw that binds the
// pass's textures to the samplers its shaders name, draws the fullscreen triangle
// (common/fullscreen.vert) and unbinds everything it bound. The pass keeps only its uniform
// values and its declarations.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "core/gl/objects.h"
#include "core/gl/program_reflect.h"
#include "core/gl/program_uniforms.h"
#include "core/gl/shader.h"
#include "graph/pass.h"

namespace facet::passes {

// One texture a fullscreen draw reads, bound to the shaders' sampler uniform `name` (by name:
// the draw sets that uniform to unit kFirstInputUnit + the input's index in the list, so the
// shaders carry no binding numbers). sampler 0 reads the texture's own sampling state
// (texelFetch-only inputs need nothing else).
// How the draw writes: replace, or add to what the target holds (GL blending ONE, ONE).
enum class FullscreenBlend { None, Add };

struct FullscreenInput {
    const char* name = "";  // the sampler uniform: "u_src"
    GLuint texture = 0;
    GLuint sampler = 0;
};

class FullscreenProgram {
public:
    // Builds the program at prepare time (errors name the pass); the VAO once.
    void build(const graph::PrepareContext& ctx, const gl::ProgramDesc& desc);
    // Rebuilds it at execute time (a variant switched by params edited in place).
    void rebuild(const std::string& where, const gl::ProgramDesc& desc);

    GLuint id() const { return program_.id(); }
    // The location of the shaders' uniform `name`, read once per link (no glGet* per frame):
    // glProgramUniform*(id(), uniform("u_texel"), …). Throws std::logic_error for a name the
    // program has no active uniform of (gl::ProgramUniforms::location).
    GLint uniform(std::string_view name) const { return uniforms_.location(name); }
    const std::vector<std::filesystem::path>& watched() const { return watched_; }

    // The pass entry state (reset_gl_state), then bind → draw → unbind. Set the uniforms first
    // (glProgramUniform*: they do not depend on the bound program). Throws std::logic_error,
    // before it binds anything, for an input the shaders have no active sampler of that name
    // for, and for an active sampler no input names: both are bugs in the pass.
    void draw(std::initializer_list<FullscreenInput> inputs,
              FullscreenBlend blend = FullscreenBlend::None) const;

private:
    void reflect(const std::string& label);

    gl::Program program_;
    gl::VertexArray vao_;
    std::string label_;
    std::vector<gl::SamplerUniform> samplers_;  // the program's active samplers
    gl::ProgramUniforms uniforms_;              // and all its uniforms, by name
    std::vector<std::filesystem::path> watched_;
};

// A clamp-to-edge sampler with the given min/mag filter and no depth comparison (post passes
// read past the border clamped, and depth as plain values).
gl::Sampler make_clamp_sampler(std::string_view label, GLenum filter);

}  // namespace facet::passes
