#pragma once
// Small pieces every built-in pass shares: program building that names the pass in errors,
// reading enum params as indices, param declaration helpers, and the GL state a pass leaves.
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "core/gl/shader.h"
#include "graph/pass.h"
#include "graph/pass_registry.h"

namespace facet::passes {

// build_program, with a ShaderError rethrown as "<pass> (<Type>): <file:line: message>".
gl::Program build_pass_program(const graph::PrepareContext& ctx, const gl::ProgramDesc& desc,
                               std::vector<std::filesystem::path>& watched);
// The same with the prefix given ("pass 'forward' (PBRForward)", pass_label), for programs a
// pass builds at execute time.
gl::Program build_named_program(const std::string& where, const gl::ProgramDesc& desc,
                                std::vector<std::filesystem::path>& watched);
std::string pass_label(const graph::CompiledPass& pass);

// Index of an enum param's value within its declared choices (0 if unknown).
int enum_index(const graph::PassType& type, const graph::ParamSet& params, const std::string& name);
int enum_index(const graph::ParamDecl& decl, const std::string& value);

// Declaration helpers (types, ranges and defaults live in one place: the pass's declare_*()).
graph::ParamDecl param_float(std::string name, float def, double min, double max, std::string help);
graph::ParamDecl param_int(std::string name, int def, double min, double max, std::string help);
graph::ParamDecl param_bool(std::string name, bool def, std::string help);
graph::ParamDecl param_enum(std::string name, std::string def, std::vector<std::string> choices,
                            std::string help);
graph::ParamDecl param_color(std::string name, glm::vec3 def, std::string help);

// Convenience for slot declarations.
graph::SlotDecl color_output(std::string name, graph::OutputInit init, std::string help);
graph::SlotDecl depth_output(std::string name, graph::OutputInit init, std::string help);
graph::SlotDecl sampled_input(std::string name, graph::SlotKind kind, graph::SampleReq samples,
                              bool required, std::string fallback, std::string help);

// Points the program's sampler uniform `name` at texture unit `unit` (binding by the name the
// shader declares). Throws std::logic_error naming the sampler when the program has no active
// sampler of that name: a misspelling is a bug, not an unbound texture.
void set_sampler_unit(GLuint program, std::string_view name, GLuint unit);

// The state every pass may assume on entry and restores on exit: the one contract of
// core/gl/pass_state.h (gl::restore_pass_state), which the executor checks after each pass.
void reset_gl_state();

// The sample count of a texture view (1 for single-sample targets).
inline int samples_of(const graph::TextureView& v) {
    return v.desc.samples < 1 ? 1 : v.desc.samples;
}

// An empty VAO for attribute-less draws (fullscreen triangle: glDrawArrays(GL_TRIANGLES, 0, 3)).
gl::VertexArray make_empty_vao(std::string_view label);

// Camera position in world space from a view matrix.
glm::vec3 camera_position(const glm::mat4& view);

}  // namespace facet::passes
