#include "passes/reference_draw.h"

#include "core/scene/gpu_scene.h"
#include "passes/pass_common.h"
#include "passes/scene_bindings.h"

namespace facet::passes {

graph::ResourceDesc visibility_desc() {
    graph::ResourceDesc d;
    d.format = graph::Format::RGBA8;
    d.layers = kVisibilityLayers;
    return d;
}

void draw_opaque_scene(const graph::FrameData& frame, const BoundProgram& program) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glUseProgram(program.id());
    glBindVertexArray(frame.gpu->vertex_array());
    for (const DrawItem& item : frame.gpu->draws()) {
        if (item.alpha_mode == AlphaMode::Blend) continue;
        SceneDrawer::draw(*frame.gpu, item, program);
    }
    glBindVertexArray(0);
    glUseProgram(0);
}

void declare_gbuffer_scratch(graph::PassType& type, const std::string& relative_to) {
    auto add = [&](const char* name, graph::Format format, const char* help) {
        graph::ScratchDecl s;
        s.name = name;
        s.format = format;
        s.relative_to = relative_to;
        s.attach = true;
        s.help = help;
        type.scratch.push_back(std::move(s));
    };
    add("position", graph::Format::RGBA32F,
        "G-buffer: world position of the nearest opaque surface (w = 1)");
    add("normal", graph::Format::RGBA16F, "G-buffer: its geometric normal");
    add("depth", graph::Format::Depth32F, "G-buffer: its depth buffer");
}

gl::ProgramDesc gbuffer_program(const std::string& pass_type) {
    return {pass_type + "/gbuffer",
            {{GL_VERTEX_SHADER, "common/scene.vert"},
             {GL_FRAGMENT_SHADER, "reference_shadow/gbuffer.frag"}},
            {}};
}

BoundProgram build_gbuffer_program(const graph::PrepareContext& ctx, const std::string& pass_type,
                                   std::vector<std::filesystem::path>& watched) {
    return build_bound_program(pass_label(ctx.pass), gbuffer_program(pass_type),
                               material_interface(), watched);
}

bool render_gbuffer(graph::PassContext& ctx, const BoundProgram& program,
                    std::vector<glm::vec4>& positions, std::vector<glm::vec4>& normals) {
    const graph::FrameData& frame = ctx.frame();
    const graph::TextureView* position = ctx.scratch("position");
    const graph::TextureView* normal = ctx.scratch("normal");
    if (!frame.scene || !frame.gpu || !position || !normal) return false;
    const glm::mat4 view_proj = frame.projection * frame.view;
    glProgramUniformMatrix4fv(program.id(), program.view_proj(), 1, GL_FALSE, &view_proj[0][0]);
    draw_opaque_scene(frame, program);
    const std::size_t n = std::size_t(position->desc.width) * std::size_t(position->desc.height);
    positions.resize(n);
    normals.resize(n);
    const auto bytes = GLsizei(n * sizeof(glm::vec4));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(position->texture, 0, GL_RGBA, GL_FLOAT, bytes, positions.data());
    glGetTextureImage(normal->texture, 0, GL_RGBA, GL_FLOAT, bytes, normals.data());
    return true;
}

}  // namespace facet::passes
