// PBRForward: the scene with the glTF metallic-roughness BRDF under every directional light,
// shadowed by the maps of the ShadowDepth instances, into whatever sample count its target has.
#include "passes/light_block.h"
#include "passes/pass_common.h"
#include "passes/scene_draw.h"

namespace facet::passes {
namespace {

gl::ProgramDesc forward_program() {
    return {"PBRForward/forward",
            {{GL_VERTEX_SHADER, "common/scene.vert"}, {GL_FRAGMENT_SHADER, "pbr_forward/forward.frag"}},
            {}};
}

constexpr GLint kLocCameraPos = 10;

class PbrForwardPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        program_ = build_pass_program(ctx, forward_program(), watched_);
        lights_.create("PBRForward/lights");
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        if (!frame.scene || !frame.gpu) return;
        const graph::PassType& type = *ctx.pass().type;
        const auto& params = ctx.params();
        ShadowSettings shadows;
        shadows.filter = ShadowFilter(enum_index(type, params, "shadow_filter"));
        shadows.radius = params.get_int("pcf_radius");
        shadows.poisson_samples = params.get_int("poisson_samples");
        lights_.update(frame, ctx.input_array("shadow_maps"), shadows, params.get_float("ambient"));

        const GLuint p = program_.id();
        const glm::mat4 view_proj = frame.projection * frame.view;
        const glm::vec3 eye = camera_position(frame.view);
        glProgramUniformMatrix4fv(p, kLocViewProj, 1, GL_FALSE, &view_proj[0][0]);
        glProgramUniform3fv(p, kLocCameraPos, 1, &eye[0]);

        reset_gl_state();
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glUseProgram(p);
        lights_.bind();
        glBindVertexArray(frame.gpu->vertex_array());
        drawer_.sort(*frame.scene, *frame.gpu, eye);
        const auto& draws = frame.gpu->draws();
        bool blending = false;
        for (int index : drawer_.order()) {
            const DrawItem& item = draws[std::size_t(index)];
            if (item.alpha_mode == AlphaMode::Blend && !blending) {
                // Straight alpha over what is behind; coverage accumulates in the alpha channel.
                glEnable(GL_BLEND);
                glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
                glDepthMask(GL_FALSE);
                blending = true;
            }
            SceneDrawer::draw(*frame.gpu, item, p);
        }
        glBindVertexArray(0);
        lights_.unbind();
        glUseProgram(0);
        reset_gl_state();
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    gl::Program program_;
    LightBlock lights_;
    SceneDrawer drawer_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_PBRForward() {
    using namespace graph;
    PassType t;
    t.name = "PBRForward";
    t.help = "glTF 2.0 metallic-roughness shading of the scene under every directional light, "
             "with shadow maps, alpha mask/blend and double-sided materials";
    SlotDecl maps = sampled_input("shadow_maps", SlotKind::Depth, SampleReq::Single, false, "no shadow",
                                  "the ShadowDepth maps (one per shadow-casting light)");
    maps.array = true;
    t.slots.push_back(std::move(maps));
    SlotDecl color = color_output("color", OutputInit::Clear, "linear HDR radiance (any sample count)");
    color.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA16F;
        return d;
    };
    t.slots.push_back(std::move(color));
    SlotDecl depth = depth_output("depth", OutputInit::Clear, "depth (same sample count as color)");
    depth.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::Depth32F;
        return d;
    };
    t.slots.push_back(std::move(depth));
    t.params.push_back(param_float("ambient", 0.03f, 0.0, 10.0,
                                   "constant ambient: ambient × albedo × AO (0 turns it off)"));
    t.params.push_back(param_enum("shadow_filter", "pcf", {"hard", "pcf", "poisson"},
                                  "hard = one texel; pcf = (2r+1)² bilinear taps; poisson = rotated Poisson disk"));
    t.params.push_back(param_int("pcf_radius", 1, 0, 8, "PCF kernel radius r in texels (also the Poisson disk radius, at least 1)"));
    t.params.push_back(param_int("poisson_samples", 16, 1, 64, "Poisson disk taps"));
    t.params.push_back(param_color("clear_color", glm::vec3(0.03f), "background (linear HDR)"));
    t.create = [] { return std::make_unique<PbrForwardPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_PBRForward() { return {forward_program()}; }

}  // namespace facet::passes
