// Skybox: the background behind the forward pass's geometry (where depth is still the far
// plane): the environment sharp, blurred (the prefiltered map at `blur` roughness) or a solid
// colour. Draws onto PBRForward's colour and depth targets (Preserve), any sample count.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "passes/bound_program.h"
#include "passes/ibl_common.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

gl::ProgramDesc skybox_program() {
    return {"Skybox/skybox",
            {{GL_VERTEX_SHADER, "ibl/skybox.vert"}, {GL_FRAGMENT_SHADER, "ibl/skybox.frag"}},
            {}};
}

class SkyboxPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        const gl::ProgramDesc desc = skybox_program();
        program_ = build_pass_program(ctx, desc, watched_);
        // The two maps it reads, on the units PBRForward reads them from (ibl_common.h).
        uniforms_ = gl::ProgramUniforms(program_.id(), desc.label);
        uniforms_.bind_units({{"u_ibl_environment", kIblEnvironmentUnit},
                              {"u_ibl_prefiltered", kIblPrefilteredUnit}});
        if (!vao_) vao_ = make_empty_vao("Skybox/vao");
    }

    void execute(graph::PassContext& ctx) override {
        const auto& params = ctx.params();
        const graph::PassType& type = *ctx.pass().type;
        const int background = enum_index(type, params, "background");  // environment, color, none
        if (background == 2) return;
        const GLuint env = cube_of(ctx.input("environment"));
        const graph::TextureView* pre_in = ctx.input("prefiltered");
        const GLuint pre = cube_of(pre_in);
        const float blur = params.get_float("blur");
        int mode = 2;
        if (background == 0) {
            if (blur > 0.0f && pre)
                mode = 1;
            else if (env)
                mode = 0;
            else if (pre)
                mode = 1;  // only the prefiltered map: its sharpest level at blur 0
        }
        graph::FrameData& frame = ctx.frame();
        const glm::mat4 inv_proj = glm::inverse(frame.projection);
        const glm::mat3 inv_view_rot = glm::transpose(glm::mat3(frame.view));
        const float angle = glm::radians(params.get_float("rotation"));
        const GLuint p = program_.id();
        const gl::ProgramUniforms& u = uniforms_;
        glProgramUniformMatrix4fv(p, u.location("u_inv_proj"), 1, GL_FALSE, &inv_proj[0][0]);
        glProgramUniformMatrix3fv(p, u.location("u_inv_view_rot"), 1, GL_FALSE,
                                  &inv_view_rot[0][0]);
        glProgramUniform1i(p, u.location("u_mode"), mode);
        const glm::vec3 color = params.get_vec3("color");
        glProgramUniform3fv(p, u.location("u_color"), 1, &color[0]);
        glProgramUniform1f(p, u.location("u_blur"), blur);
        glProgramUniform1f(p, u.location("u_ibl_intensity"), params.get_float("intensity"));
        glProgramUniform2f(p, u.location("u_ibl_rotation"), std::cos(angle), std::sin(angle));
        glProgramUniform1f(p, u.location("u_ibl_levels"),
                           pre_in ? float(std::max(1, pre_in->desc.mips)) : 1.0f);

        reset_gl_state();
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_FALSE);
        if (params.get_bool("under")) {
            // Behind everything, weighted by what the surfaces' coverage (in alpha) leaves
            // uncovered: opaque and mask surfaces write alpha 1 (weight 0), blended ones their
            // accumulated coverage. No depth test: blended surfaces write depth
            // (PBRForward blend_depth_write), and the sky must still show through them. Needs a
            // forward pass that cleared to (0, 0, 0, 0), so its colour is premultiplied.
            glDisable(GL_DEPTH_TEST);
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
        }
        // A missing input's unit gets the 1x1 scratch cube (never sampled: the mode avoids it):
        // llvmpipe misbehaves on draws whose sampler units hold no complete texture of the
        // sampler's type (see PBRForward's visibility).
        const graph::TextureView* none = ctx.scratch("no_cube");
        const GLuint stand_in = none ? none->texture : 0;
        glBindTextureUnit(kIblEnvironmentUnit, env ? env : stand_in);
        glBindTextureUnit(kIblPrefilteredUnit, pre ? pre : stand_in);
        glBindSampler(kIblEnvironmentUnit, 0);
        glBindSampler(kIblPrefilteredUnit, 0);
        glUseProgram(p);
        glBindVertexArray(vao_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glUseProgram(0);
        glBindTextureUnit(kIblEnvironmentUnit, 0);
        glBindTextureUnit(kIblPrefilteredUnit, 0);
        reset_gl_state();
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    gl::Program program_;
    gl::ProgramUniforms uniforms_;
    gl::VertexArray vao_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_Skybox() {
    using namespace graph;
    PassType t;
    t.name = "Skybox";
    t.help = "background where the forward pass left the far plane: the environment (sharp or "
             "blurred) or a solid colour";
    t.slots.push_back(cube_input("environment", "solid colour", "the EnvironmentCubemap cube"));
    t.slots.push_back(cube_input("prefiltered", "sharp environment (no blur)",
                                 "the SpecularPrefilter levels (for blur > 0)"));
    t.slots.push_back(
        color_output("color", OutputInit::Preserve, "the forward pass's HDR colour (drawn onto)"));
    t.slots.push_back(depth_output("depth", OutputInit::Preserve,
                                   "the forward pass's depth (tested, not written)"));
    t.params.push_back(param_enum("background", "environment", {"environment", "color", "none"},
                                  "environment = the sky (see blur); color = `color`; none = "
                                  "leave the forward pass's clear colour"));
    t.params.push_back(param_float(
        "blur", 0.0f, 0.0, 1.0, "0 = sharp; > 0 = the prefiltered environment at this roughness"));
    t.params.push_back(param_color("color", glm::vec3(0.03f), "solid background (linear HDR)"));
    t.params.push_back(param_float("intensity", 1.0f, 0.0, 1000.0,
                                   "radiance multiplier (match PBRForward's ibl_intensity)"));
    t.params.push_back(param_float("rotation", 0.0f, -360.0, 360.0,
                                   "environment rotation about +Y in degrees (match PBRForward's "
                                   "ibl_rotation)"));
    t.params.push_back(
        param_bool("under", false,
                   "composite under the forward pass's colour by its alpha "
                   "(no depth test), so the sky shows through alpha-blended "
                   "surfaces; needs PBRForward's clear_color = 0 and clear_alpha = 0"));
    ScratchDecl none;
    none.name = "no_cube";
    none.format = Format::RGBA16F;
    none.width = none.height = 1;
    none.cube = true;
    none.help = "a 1x1 cube on the unit of a missing input (never sampled)";
    t.scratch.push_back(std::move(none));
    t.create = [] { return std::make_unique<SkyboxPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_Skybox() {
    return {skybox_program()};
}

}  // namespace facet::passes
