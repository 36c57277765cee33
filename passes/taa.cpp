// TAA: temporal anti-aliasing. The host jitters the projection by a Halton (2, 3) sub-pixel
// offset every frame (PassType::jitter); this pass reprojects last frame's result (a history
// resource, "taa.prev") through the depth and the previous unjittered view-projection, clamps it
// to the YCoCg min/max box of the current 3×3 neighbourhood (so a disoccluded or changed pixel
// cannot drag old colour along) and blends it with the current frame in linear HDR.
//
// The current frame's weight is 1/(n+1) over the n frames accumulated since the history became
// valid while the camera stood still (a running mean: N still frames average N jittered samples,
// i.e. supersampling), and never below 1 - feedback (an exponential average once the mean has
// taken ~1/(1-feedback) frames, or as soon as the camera moves).
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_access.hpp>

#include "passes/fullscreen_draw.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

gl::ProgramDesc taa_program() {
    return {"TAA/resolve",
            {{GL_VERTEX_SHADER, "common/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "taa/taa.frag"}},
            {}};
}

// u_mode: what the history is this frame.
constexpr int kModeInvalid = 0, kModeStill = 1, kModeMoved = 2;

class TaaPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        draw_.build(ctx, taa_program());
        if (!nearest_) nearest_ = make_clamp_sampler("TAA/nearest_clamp", GL_NEAREST);
        if (!linear_) linear_ = make_clamp_sampler("TAA/linear_clamp", GL_LINEAR);
    }

    void execute(graph::PassContext& ctx) override {
        const graph::TextureView* color = ctx.input("color");
        const graph::TextureView* depth = ctx.input("depth");
        const graph::TextureView* history = ctx.input("history");
        if (!color || !depth || !ctx.output("color")) return;
        const auto& p = ctx.params();
        const graph::FrameData& f = ctx.frame();
        const glm::mat4 view_proj = f.unjittered_projection * f.view;
        int mode = kModeInvalid;
        if (history && ctx.history_valid("history") && have_prev_)
            mode = view_proj == prev_view_proj_ ? kModeStill : kModeMoved;
        // Frames in the running mean: the history's count plus this frame.
        accumulated_ = mode == kModeStill ? accumulated_ + 1 : mode == kModeMoved ? kMany : 1;
        const float feedback = p.get_float("feedback");
        const float alpha = std::max(1.0f / float(accumulated_), 1.0f - feedback);
        // Current pixel (NDC x, y, depth) → world → the previous frame's NDC.
        const glm::mat4 reproject = prev_view_proj_ * glm::inverse(view_proj);
        const GLuint prog = draw_.id();
        glProgramUniformMatrix4fv(prog, draw_.uniform("u_reproject"), 1, GL_FALSE,
                                  &reproject[0][0]);
        glProgramUniform1f(prog, draw_.uniform("u_alpha"), mode == kModeInvalid ? 1.0f : alpha);
        glProgramUniform1i(prog, draw_.uniform("u_clamp"), p.get_bool("clamp") ? 1 : 0);
        glProgramUniform1i(prog, draw_.uniform("u_mode"), mode);
        draw_.draw({{"u_color", color->texture, nearest_.id()},
                    {"u_depth", depth->texture, nearest_.id()},
                    {"u_history", history ? history->texture : 0, linear_.id()}});
        prev_view_proj_ = view_proj;
        have_prev_ = true;
    }

    std::vector<std::filesystem::path> watched_files() const override { return draw_.watched(); }

private:
    static constexpr int kMany = 1 << 20;  // the blend is at its 1 - feedback floor
    FullscreenProgram draw_;
    gl::Sampler nearest_, linear_;
    glm::mat4 prev_view_proj_{1.0f};
    bool have_prev_ = false;
    int accumulated_ = 0;
};

}  // namespace

graph::PassType declare_TAA() {
    using namespace graph;
    PassType t;
    t.name = "TAA";
    t.help = "Temporal anti-aliasing: jittered frames (Halton 2,3, applied by the host), the "
             "history reprojected from depth, clamped to the YCoCg box of the 3×3 "
             "neighbourhood, blended in linear HDR (a running mean while the camera is still)";
    t.jitter = true;
    t.slots.push_back(sampled_input("color", SlotKind::Color, SampleReq::Single, true, "",
                                    "this frame's (jittered) linear HDR colour"));
    t.slots.push_back(sampled_input("depth", SlotKind::Depth, SampleReq::Single, true, "",
                                    "this frame's depth, for reprojection"));
    t.slots.push_back(sampled_input(
        "history", SlotKind::Color, SampleReq::Single, false, "this frame's colour",
        "last frame's result: the output's history, \"<output>.prev\" (invalid on the first "
        "frame and after a resize or recompile: the output is this frame's colour)"));
    SlotDecl out = color_output("color", OutputInit::Overwrite,
                                "the anti-aliased linear HDR colour; declare it \"history\": true");
    out.samples = SampleReq::Single;
    out.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA16F;
        return d;
    };
    t.slots.push_back(std::move(out));
    t.params.push_back(param_float("feedback", 0.95f, 0.0, 0.99,
                                   "the most weight the history keeps (the current frame gets at "
                                   "least 1 - feedback); 0 = no temporal filtering"));
    t.params.push_back(param_bool("clamp", true,
                                  "clamp the history to the current 3×3 neighbourhood's YCoCg "
                                  "min/max (off: ghosting when the view changes)"));
    t.create = [] { return std::make_unique<TaaPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_TAA() {
    return {taa_program()};
}

}  // namespace facet::passes
