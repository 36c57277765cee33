#include "passes/pass_common.h"

#include "core/gl/pass_state.h"
#include "core/gl/program_reflect.h"

#include <algorithm>
#include <stdexcept>

namespace facet::passes {

gl::Program build_named_program(const std::string& where, const gl::ProgramDesc& desc,
                                std::vector<std::filesystem::path>& watched) {
    std::vector<std::filesystem::path> files;
    try {
        gl::Program p = gl::build_program(desc, &files);
        for (auto& f : files)
            if (std::find(watched.begin(), watched.end(), f) == watched.end()) watched.push_back(f);
        return p;
    } catch (const gl::ShaderError& e) {
        // Keep watching what was read so that fixing the file reloads it.
        for (auto& f : files)
            if (std::find(watched.begin(), watched.end(), f) == watched.end()) watched.push_back(f);
        throw gl::ShaderError(where + ": " + e.what());
    }
}

std::string pass_label(const graph::CompiledPass& pass) {
    return "pass '" + pass.name + "' (" + pass.type_name + ")";
}

gl::Program build_pass_program(const graph::PrepareContext& ctx, const gl::ProgramDesc& desc,
                               std::vector<std::filesystem::path>& watched) {
    return build_named_program(pass_label(ctx.pass), desc, watched);
}

int enum_index(const graph::ParamDecl& decl, const std::string& value) {
    const auto it = std::find(decl.choices.begin(), decl.choices.end(), value);
    return it == decl.choices.end() ? 0 : int(it - decl.choices.begin());
}

int enum_index(const graph::PassType& type, const graph::ParamSet& params,
               const std::string& name) {
    const graph::ParamDecl* decl = type.find_param(name);
    if (!decl || !params.has(name)) return 0;
    return enum_index(*decl, params.get_enum(name));
}

graph::ParamDecl param_float(std::string name, float def, double min, double max,
                             std::string help) {
    graph::ParamDecl d;
    d.name = std::move(name);
    d.type = graph::ParamType::Float;
    d.default_value = def;
    d.min = min;
    d.max = max;
    d.help = std::move(help);
    return d;
}

graph::ParamDecl param_int(std::string name, int def, double min, double max, std::string help) {
    graph::ParamDecl d;
    d.name = std::move(name);
    d.type = graph::ParamType::Int;
    d.default_value = def;
    d.min = min;
    d.max = max;
    d.help = std::move(help);
    return d;
}

graph::ParamDecl param_bool(std::string name, bool def, std::string help) {
    graph::ParamDecl d;
    d.name = std::move(name);
    d.type = graph::ParamType::Bool;
    d.default_value = def;
    d.help = std::move(help);
    return d;
}

graph::ParamDecl param_enum(std::string name, std::string def, std::vector<std::string> choices,
                            std::string help) {
    graph::ParamDecl d;
    d.name = std::move(name);
    d.type = graph::ParamType::Enum;
    d.default_value = std::move(def);
    d.choices = std::move(choices);
    d.help = std::move(help);
    return d;
}

graph::ParamDecl param_color(std::string name, glm::vec3 def, std::string help) {
    graph::ParamDecl d;
    d.name = std::move(name);
    d.type = graph::ParamType::Color;
    d.default_value = def;
    d.min = 0.0;
    d.max = 1000.0;  // linear HDR values
    d.help = std::move(help);
    return d;
}

graph::SlotDecl color_output(std::string name, graph::OutputInit init, std::string help) {
    graph::SlotDecl s;
    s.name = std::move(name);
    s.dir = graph::SlotDir::Output;
    s.kind = graph::SlotKind::Color;
    s.access = graph::SlotAccess::Attachment;
    s.init = init;
    s.help = std::move(help);
    return s;
}

graph::SlotDecl depth_output(std::string name, graph::OutputInit init, std::string help) {
    graph::SlotDecl s = color_output(std::move(name), init, std::move(help));
    s.kind = graph::SlotKind::Depth;
    return s;
}

graph::SlotDecl sampled_input(std::string name, graph::SlotKind kind, graph::SampleReq samples,
                              bool required, std::string fallback, std::string help) {
    graph::SlotDecl s;
    s.name = std::move(name);
    s.dir = graph::SlotDir::Input;
    s.kind = kind;
    s.access = graph::SlotAccess::Sampled;
    s.samples = samples;
    s.required = required;
    s.fallback = std::move(fallback);
    s.help = std::move(help);
    return s;
}

void set_sampler_unit(GLuint program, std::string_view name, GLuint unit) {
    for (const gl::SamplerUniform& s : gl::program_samplers(program))
        if (s.name == name) {
            glProgramUniform1i(program, s.location, GLint(unit));
            return;
        }
    throw std::logic_error("program " + std::to_string(program) + " has no active sampler '" +
                           std::string(name) + "'");
}

void reset_gl_state() {
    gl::restore_pass_state();
}

gl::VertexArray make_empty_vao(std::string_view label) {
    return gl::VertexArray(label);
}

glm::vec3 camera_position(const glm::mat4& view) {
    return glm::vec3(glm::inverse(view)[3]);
}

}  // namespace facet::passes
