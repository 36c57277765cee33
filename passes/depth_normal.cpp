// DepthNormal: a single-sample prepass of the scene's depth and world geometric normal (the
// opaque and alpha-masked draws), the input of screen-space AO. A pass of its own rather than
// an extra output of PBRForward: PBRForward renders multisampled in the shipped pipelines,
// while AO wants one sample per pixel, and a prepass keeps PBRForward untouched.
#include "passes/pass_common.h"
#include "passes/reference_draw.h"
#include "passes/scene_bindings.h"

namespace facet::passes {
namespace {

gl::ProgramDesc depth_normal_program() {
    return {
        "DepthNormal/depth_normal",
        {{GL_VERTEX_SHADER, "common/scene.vert"}, {GL_FRAGMENT_SHADER, "ssao/depth_normal.frag"}},
        {}};
}

class DepthNormalPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        program_ = build_bound_program(pass_label(ctx.pass), depth_normal_program(),
                                       material_interface(), watched_);
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        if (!frame.scene || !frame.gpu) return;
        reset_gl_state();
        const glm::mat4 view_proj = frame.projection * frame.view;
        glProgramUniformMatrix4fv(program_.id(), program_.view_proj(), 1, GL_FALSE,
                                  &view_proj[0][0]);
        draw_opaque_scene(frame, program_);
        reset_gl_state();
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    BoundProgram program_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_DepthNormal() {
    using namespace graph;
    PassType t;
    t.name = "DepthNormal";
    t.help = "Depth and world geometric normal prepass of the opaque and masked draws "
             "(single-sample), for screen-space AO";
    SlotDecl normal =
        color_output("normal", OutputInit::Clear,
                     "world geometric normal in xyz, 1 in w where a surface was drawn "
                     "(0 background) (RGBA16F)");
    normal.samples = SampleReq::Single;
    normal.desc_overridable = true;  // the file may size it (e.g. {"scale": 4}: supersampling)
    normal.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA16F;
        return d;
    };
    t.slots.push_back(std::move(normal));
    SlotDecl depth = depth_output("depth", OutputInit::Clear, "depth (Depth32F)");
    depth.samples = SampleReq::Single;
    depth.desc_overridable = true;  // the file may size it (e.g. {"scale": 4}: supersampling)
    depth.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::Depth32F;
        return d;
    };
    t.slots.push_back(std::move(depth));
    t.create = [] { return std::make_unique<DepthNormalPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_DepthNormal() {
    return {depth_normal_program()};
}

}  // namespace facet::passes
