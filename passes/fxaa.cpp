// FXAA: post-process anti-aliasing of the display-encoded image (Lottes' FXAA 3.11, the PC
// "quality" path): one fullscreen pass after Tonemap (and PostGrade's colour filters, before
// its grain and sharpen in a pipeline that wants those crisp). The preset sets how far the edge
// search reaches (Fxaa3_11.h presets 20, 12 and 39); a compile-time constant, so a shader
// variant per preset.
#include <string>
#include <vector>

#include "passes/pass_common.h"

namespace facet::passes {
namespace {

const std::vector<std::string> kPresets = {"20", "12", "39"};

gl::ProgramDesc fxaa_program(const std::string& preset) {
    return {"FXAA/fxaa_" + preset,
            {{GL_VERTEX_SHADER, "common/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "fxaa/fxaa.frag"}},
            {"FXAA_PRESET " + preset}};
}

constexpr GLint kLocThreshold = 10, kLocThresholdMin = 11, kLocSubpix = 12;

class FxaaPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        program_ = build_pass_program(ctx, fxaa_program(ctx.pass.params.get_string("preset")), watched_);
        if (!vao_) vao_ = make_empty_vao("FXAA/vao");
        if (!sampler_) {
            // FXAA reads between texels (bilinear) and past the border (clamped).
            sampler_ = gl::Sampler("FXAA/linear_clamp");
            glSamplerParameteri(sampler_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glSamplerParameteri(sampler_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glSamplerParameteri(sampler_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glSamplerParameteri(sampler_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
    }

    void execute(graph::PassContext& ctx) override {
        const graph::TextureView* src = ctx.input("src");
        if (!src || !ctx.output("dst")) return;
        const auto& p = ctx.params();
        reset_gl_state();
        glProgramUniform1f(program_.id(), kLocThreshold, p.get_float("edge_threshold"));
        glProgramUniform1f(program_.id(), kLocThresholdMin, p.get_float("edge_threshold_min"));
        glProgramUniform1f(program_.id(), kLocSubpix, p.get_float("subpix"));
        glUseProgram(program_.id());
        const GLuint unit = graph::PassContext::kFirstInputUnit;
        glBindTextureUnit(unit, src->texture);
        glBindSampler(unit, sampler_.id());
        glBindVertexArray(vao_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glBindSampler(unit, 0);
        glBindTextureUnit(unit, 0);
        glUseProgram(0);
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    gl::Program program_;
    gl::VertexArray vao_;
    gl::Sampler sampler_;
    std::vector<std::filesystem::path> watched_;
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
    SlotDecl dst = color_output("dst", OutputInit::Overwrite, "the anti-aliased colour (RGBA8 UNORM)");
    dst.samples = SampleReq::Single;
    dst.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA8;
        return d;
    };
    t.slots.push_back(std::move(dst));
    t.params.push_back(param_enum("preset", "12", kPresets,
                                  "Fxaa3_11.h quality preset: 20 = 3 search probes (fastest), 12 = 5 "
                                  "(the default), 39 = 12 (longest edges)"));
    t.params.push_back(param_float("edge_threshold", 0.166f, 0.0, 1.0,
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
    for (const auto& p : kPresets) v.push_back(fxaa_program(p));
    return v;
}

}  // namespace facet::passes
