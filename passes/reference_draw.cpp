#include "passes/reference_draw.h"

#include "core/scene/gpu_scene.h"

namespace facet::passes {

graph::ResourceDesc visibility_desc() {
    graph::ResourceDesc d;
    d.format = graph::Format::RGBA8;
    d.layers = kVisibilityLayers;
    return d;
}

void draw_opaque_scene(const graph::FrameData& frame, GLuint program) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glUseProgram(program);
    glBindVertexArray(frame.gpu->vertex_array());
    for (const DrawItem& item : frame.gpu->draws()) {
        if (item.alpha_mode == AlphaMode::Blend) continue;
        SceneDrawer::draw(*frame.gpu, item, program);
    }
    glBindVertexArray(0);
    glUseProgram(0);
}

}  // namespace facet::passes
