// ShadowMask: the real-time shadow term of every light as an image (the same lookup code and
// filter params as PBRForward), so the benchmark and the stability suite can compare it with
// ReferenceShadow's exact visibility sample by sample: "shadow-mask mismatch". Same output layout
// as ReferenceShadow (RGBA8 × 2 layers, light i in channel i % 4 of layer i / 4; background 1).
#include <algorithm>

#include "passes/forward_variant.h"
#include "passes/light_block.h"
#include "passes/pass_common.h"
#include "passes/reference_draw.h"
#include "passes/scene_bindings.h"

namespace facet::passes {
namespace {

// The lights and the filter are compiled in (see passes/forward_variant.h: llvmpipe would
// otherwise run every filter for every sampler at every pixel).
gl::ProgramDesc mask_program(const ForwardVariant& v) {
    gl::ProgramDesc d{
        "ShadowMask/mask[" + v.key() + "]",
        {{GL_VERTEX_SHADER, "common/scene.vert"}, {GL_FRAGMENT_SHADER, "shadow_mask/mask.frag"}},
        {}};
    add_shadow_defines(v, d);
    return d;
}

// The mask's programs read the material (alpha MASK coverage) and the lights.
ProgramInterface mask_interface() {
    ProgramInterface i = material_interface();
    i += light_interface();
    return i;
}

class ShadowMaskPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        warn_unpaired_shadow_inputs(ctx.pass);
        watched_.clear();
        programs_.clear();  // a reload: the shaders may have changed
        where_ = pass_label(ctx.pass);
        // The variant the first frame most likely needs (every light has a map while there are
        // maps), so that a shader error shows at prepare.
        ForwardVariant guess = likely_variant(ctx);
        guess.shadows = filtered_shadow_settings(*ctx.pass.type, ctx.pass.params);
        programs_.get(mask_program(guess), where_, watched_, mask_interface());
        lights_.create("ShadowMask/lights");
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        const graph::TextureView* out = ctx.output("mask");
        if (!out || !frame.scene || !frame.gpu) return;
        const graph::PassType& type = *ctx.pass().type;
        const auto& params = ctx.params();
        const ShadowSettings shadows = filtered_shadow_settings(type, params);
        lights_.update(ctx, frame, ShadowInputs::of(ctx), shadows, 0.0f);
        const ForwardVariant variant = forward_variant(lights_, shadows, false, false);
        const BoundProgram& program =
            programs_.get(mask_program(variant), where_, watched_, mask_interface());

        // The executor's framebuffer: the mask's layers as colour attachments 0 and 1
        // (layer_attachments), the depth scratch (cleared to 1) as depth.
        reset_gl_state();
        const GLuint fbo = ctx.framebuffer();
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
        glViewport(0, 0, out->desc.width, out->desc.height);
        const float lit[4] = {1, 1, 1, 1};
        for (int layer = 0; layer < kVisibilityLayers; ++layer)
            glClearNamedFramebufferfv(fbo, GL_COLOR, layer, lit);
        const glm::mat4 view_proj = frame.projection * frame.view;
        glProgramUniformMatrix4fv(program.id(), program.view_proj(), 1, GL_FALSE, &view_proj[0][0]);
        lights_.bind();
        draw_opaque_scene(frame, program);
        lights_.unbind();
        reset_gl_state();
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    ProgramCache programs_;
    std::string where_;
    LightBlock lights_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_ShadowMask() {
    using namespace graph;
    PassType t;
    t.name = "ShadowMask";
    t.help = "The shadow-map visibility PBRForward applies, per light, as an image (for measuring "
             "it against ReferenceShadow); same filter params as PBRForward";
    for (SlotDecl& s : shadow_receiver_inputs())
        t.slots.push_back(std::move(s));
    SlotDecl mask =
        color_output("mask", OutputInit::Overwrite,
                     "RGBA8 × 2 layers: light i in channel i % 4 of layer i / 4 (1 lit, 0 shadowed "
                     "or facing away, fractions where filtered; background 1)");
    mask.samples = SampleReq::Single;
    mask.desc_overridable = true;  // the file sizes it (e.g. {"scale": 4} for supersampling)
    mask.default_desc = [](const ParamSet&) { return visibility_desc(); };
    mask.layer_attachments = true;  // one draw writes both layers
    t.slots.push_back(std::move(mask));
    ScratchDecl depth;
    depth.name = "depth";
    depth.format = Format::Depth32F;
    depth.relative_to = "mask";
    depth.attach = true;
    depth.help = "the depth test of the mask's draw (the size of mask)";
    t.scratch.push_back(std::move(depth));
    for (ParamDecl& p : shadow_filter_params())
        t.params.push_back(std::move(p));
    t.create = [] { return std::make_unique<ShadowMaskPass>(); };
    for (graph::ScratchDecl& d : light_block_scratch())
        t.scratch.push_back(std::move(d));
    return t;
}

// The default filter with 2D maps, and every group with a Poisson filter.
std::vector<gl::ProgramDesc> programs_ShadowMask() {
    ForwardVariant maps, all;
    maps.map_lights = true;
    all.map_lights = all.cube_lights = all.plain_lights = true;
    all.shadows = {ShadowFilter::Poisson, 2, 16};
    return {mask_program(maps), mask_program(all)};
}

}  // namespace facet::passes
