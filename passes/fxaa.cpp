// FXAA: post-process anti-aliasing of the display-encoded image (Lottes' FXAA 3.11, the PC
// "quality" path): one fullscreen pass after Tonemap (and PostGrade's colour filters, before
// its grain and sharpen in a pipeline that wants those crisp). The preset sets how far the edge
// search reaches (Fxaa3_11.h presets 20, 12 and 39); a compile-time constant, so a shader
// variant per preset.
#include <string>
#include <vector>

#include "passes/fullscreen_draw.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

const std::vector<std::string> kPresets = {"20", "12", "39"};

gl::ProgramDesc fxaa_program(const std::string& preset) {
    return {"FXAA/fxaa_" + preset,
            {{GL_VERTEX_SHADER, "common/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "fxaa/fxaa.frag"}},
            {"FXAA_PRESET " + preset}};
}

class FxaaPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        draw_.build(ctx, fxaa_program(ctx.pass.params.get_string("preset")));
        // FXAA reads between texels (bilinear) and past the border (clamped).
        if (!sampler_) sampler_ = make_clamp_sampler("FXAA/linear_clamp", GL_LINEAR);
    }

    void execute(graph::PassContext& ctx) override {
        const graph::TextureView* src = ctx.input("src");
        if (!src || !ctx.output("dst")) return;
        const auto& p = ctx.params();
        const GLuint prog = draw_.id();
        glProgramUniform1f(prog, draw_.uniform("u_edge_threshold"), p.get_float("edge_threshold"));
        glProgramUniform1f(prog, draw_.uniform("u_edge_threshold_min"),
                           p.get_float("edge_threshold_min"));
        glProgramUniform1f(prog, draw_.uniform("u_subpix"), p.get_float("subpix"));
        draw_.draw({{"u_src", src->texture, sampler_.id()}});
    }

    std::vector<std::filesystem::path> watched_files() const override { return draw_.watched(); }

private:
    FullscreenProgram draw_;
    gl::Sampler sampler_;
};

}  // namespace

graph::PassType declare_FXAA() {
    using namespace graph;
    PassType t;
    t.name = "FXAA";
    t.help = "Post-process anti-aliasing of display-encoded colour (FXAA 3.11 quality path): "
             "blends across luma edges found in a 3×3 neighbourhood; flat regions untouched";
    t.slots.push_back(sampled_input("src", SlotKind::Color, SampleReq::Single, true, "",
                                    "display-encoded colour (Tonemap's ldr)"));
    SlotDecl dst =
        color_output("dst", OutputInit::Overwrite, "the anti-aliased colour (RGBA8 UNORM)");
    dst.samples = SampleReq::Single;
    dst.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA8;
        return d;
    };
    t.slots.push_back(std::move(dst));
    t.params.push_back(
        param_enum("preset", "12", kPresets,
                   "Fxaa3_11.h quality preset: 20 = 3 search probes (fastest), 12 = 5 "
                   "(the default), 39 = 12 (longest edges)"));
    t.params.push_back(
        param_float("edge_threshold", 0.166f, 0.0, 1.0,
                    "minimum local contrast, relative to the brightest neighbour, "
                    "for a pixel to be processed (0.333 too little, 0.063 overkill)"));
    t.params.push_back(param_float("edge_threshold_min", 0.0833f, 0.0, 1.0,
                                   "absolute contrast below which dark pixels are skipped"));
    t.params.push_back(param_float("subpix", 0.75f, 0.0, 1.0,
                                   "sub-pixel aliasing removal: 0 = off (sharper), 1 = softer"));
    t.create = [] { return std::make_unique<FxaaPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_FXAA() {
    std::vector<gl::ProgramDesc> v;
    for (const auto& p : kPresets)
        v.push_back(fxaa_program(p));
    return v;
}

}  // namespace facet::passes
