#include "passes/shadow_draw.h"

#include "core/scene/gpu_scene.h"
#include "passes/pass_common.h"
#include "passes/scene_bindings.h"

namespace facet::passes {

gl::ProgramDesc shadow_depth_program(bool linear_depth) {
    gl::ProgramDesc d{linear_depth ? "ShadowDepth/depth[linear]" : "ShadowDepth/depth",
                      {{GL_VERTEX_SHADER, "shadow_depth/depth.vert"},
                       {GL_FRAGMENT_SHADER, "shadow_depth/depth.frag"}},
                      {}};
    if (linear_depth) d.defines.push_back("FACET_LINEAR_DEPTH");
    return d;
}

BoundProgram build_shadow_depth_program(const std::string& where, bool linear_depth,
                                        std::vector<std::filesystem::path>& watched) {
    return build_bound_program(where, shadow_depth_program(linear_depth), material_interface(),
                               watched);
}

void begin_shadow_depth(float polygon_offset) {
    reset_gl_state();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    if (polygon_offset > 0.0f) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(polygon_offset, 0.0f);
    }
}

void draw_shadow_casters(const graph::FrameData& frame, const BoundProgram& program,
                         ShadowCull cull) {
    if (!frame.gpu) return;
    glCullFace(cull == ShadowCull::Front ? GL_FRONT : GL_BACK);
    glUseProgram(program.id());
    glBindVertexArray(frame.gpu->vertex_array());
    for (const DrawItem& item : frame.gpu->draws()) {
        // Blended surfaces (glass, decals) do not cast: a full shadow would be wrong and a
        // partial one needs a translucency map.
        if (item.alpha_mode == AlphaMode::Blend) continue;
        if (cull == ShadowCull::None || item.double_sided)
            glDisable(GL_CULL_FACE);
        else
            glEnable(GL_CULL_FACE);
        glProgramUniformMatrix4fv(program.id(), program.model(), 1, GL_FALSE, &item.model[0][0]);
        frame.gpu->bind_material(item.material);  // the shader reads the alpha mode
        frame.gpu->draw(item);
    }
    glBindVertexArray(0);
    glUseProgram(0);
}

}  // namespace facet::passes
