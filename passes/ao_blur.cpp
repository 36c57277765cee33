// AOBlur: depth-aware (bilateral) blur of an AO image (shaders/ssao/blur.frag). Removes SSAO's
// per-pixel noise pattern without bleeding occlusion across depth edges.
#include "passes/fullscreen_draw.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

gl::ProgramDesc blur_program() {
    return {"AOBlur/blur",
            {{GL_VERTEX_SHADER, "common/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "ssao/blur.frag"}},
            {}};
}

class AoBlurPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override { draw_.build(ctx, blur_program()); }

    void execute(graph::PassContext& ctx) override {
        const graph::TextureView* ao = ctx.input("ao");
        const graph::TextureView* depth = ctx.input("depth");
        if (!ao || !depth || !ctx.output("dst")) return;
        const auto& p = ctx.params();
        const GLuint prog = draw_.id();
        const glm::mat4 inv_proj = glm::inverse(ctx.frame().projection);
        // View distance = -(z / w) of inv_proj × (0, 0, n, 1): two affine functions of n.
        glProgramUniform4f(prog, draw_.uniform("u_depth_to_distance"), -inv_proj[2][2],
                           -inv_proj[3][2], inv_proj[2][3], inv_proj[3][3]);
        glProgramUniform1i(prog, draw_.uniform("u_radius"), p.get_int("radius"));
        glProgramUniform1f(prog, draw_.uniform("u_sharpness"), p.get_float("sharpness"));
        draw_.draw({{"u_ao", ao->texture}, {"u_depth", depth->texture}});
    }

    std::vector<std::filesystem::path> watched_files() const override { return draw_.watched(); }

private:
    FullscreenProgram draw_;
};

}  // namespace

graph::PassType declare_AOBlur() {
    using namespace graph;
    PassType t;
    t.name = "AOBlur";
    t.help = "Depth-aware (bilateral) blur of an AO image: smooths SSAO's noise, keeps depth edges";
    t.slots.push_back(
        sampled_input("ao", SlotKind::Color, SampleReq::Single, true, "", "SSAO's output"));
    t.slots.push_back(sampled_input("depth", SlotKind::Depth, SampleReq::Single, true, "",
                                    "the depth SSAO read (DepthNormal's)"));
    SlotDecl dst = color_output("dst", OutputInit::Overwrite, "the blurred AO (R8)");
    dst.samples = SampleReq::Single;
    dst.desc_overridable = true;  // the file may size it (e.g. {"scale": 4}: supersampling)
    dst.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::R8;
        return d;
    };
    t.slots.push_back(std::move(dst));
    t.params.push_back(
        param_int("radius", 2, 0, 8, "kernel radius r: (2r+1)² taps (2 covers the 4×4 noise)"));
    t.params.push_back(param_float("sharpness", 50.0f, 0.0, 10000.0,
                                   "depth weight exp(-sharpness × |Δz| / z): 50 → a 2 % depth step "
                                   "weighs e^-1; 0 = a plain box blur"));
    t.create = [] { return std::make_unique<AoBlurPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_AOBlur() {
    return {blur_program()};
}

}  // namespace facet::passes
