// PostGrade: the display-space post filters in one fused pass — brightness, contrast,
// saturation, lift-gamma-gain, sharpen, chromatic aberration, vignette, film grain. It reads
// Tonemap's display-encoded output and writes the same format: grading after tone mapping is
// what Sketchfab's viewer does (its curves and wheels act on the picture the user sees, and stay
// put when the exposure or the operator changes). Exposure is not repeated here: it scales
// linear radiance and belongs before the operator, which is Tonemap's `exposure` param.
//
// Each filter is a shader variant (POST_* defines), compiled in only when its params are away
// from identity: a filter that is off costs nothing, all off is a plain copy (bit-exact).
#include <string>
#include <vector>

#include "passes/fullscreen_draw.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

enum Feature : unsigned {
    kGrade = 1u << 0,
    kSharpen = 1u << 1,
    kAberration = 1u << 2,
    kVignette = 1u << 3,
    kGrain = 1u << 4,
};

// The filters whose params are not identity.
unsigned features_of(const graph::ParamSet& p) {
    unsigned f = 0;
    if (p.get_float("brightness") != 0.0f || p.get_float("contrast") != 1.0f ||
        p.get_float("saturation") != 1.0f || p.get_vec3("lift") != glm::vec3(0.0f) ||
        p.get_vec3("gamma") != glm::vec3(1.0f) || p.get_vec3("gain") != glm::vec3(1.0f))
        f |= kGrade;
    if (p.get_float("sharpen") != 0.0f) f |= kSharpen;
    if (p.get_float("chromatic_aberration") != 0.0f) f |= kAberration;
    if (p.get_float("vignette") != 0.0f) f |= kVignette;
    if (p.get_float("grain") != 0.0f) f |= kGrain;
    return f;
}

gl::ProgramDesc grade_program(unsigned features) {
    gl::ProgramDesc d{"PostGrade/grade",
                      {{GL_VERTEX_SHADER, "common/fullscreen.vert"},
                       {GL_FRAGMENT_SHADER, "post_grade/grade.frag"}},
                      {}};
    const std::pair<unsigned, const char*> names[] = {{kGrade, "POST_GRADE"},
                                                      {kSharpen, "POST_SHARPEN"},
                                                      {kAberration, "POST_ABERRATION"},
                                                      {kVignette, "POST_VIGNETTE"},
                                                      {kGrain, "POST_GRAIN"}};
    for (const auto& [bit, name] : names)
        if (features & bit) {
            d.defines.emplace_back(name);
            d.label += std::string("+") + name;
        }
    return d;
}

class PostGradePass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        features_ = features_of(ctx.pass.params);
        draw_.build(ctx, grade_program(features_));
        // Bilinear, clamped: chromatic aberration samples between texels and past the edges.
        if (!sampler_) sampler_ = make_clamp_sampler("PostGrade/linear_clamp", GL_LINEAR);
    }

    void execute(graph::PassContext& ctx) override {
        const graph::TextureView* src = ctx.input("src");
        if (!src || !ctx.output("dst")) return;
        const auto& p = ctx.params();
        // Params changed without a prepare (a caller that edits the plan's params in place):
        // the variant follows them, so a filter switched on is never silently missing.
        if (const unsigned f = features_of(p); f != features_) {
            features_ = f;
            draw_.rebuild(pass_label(ctx.pass()), grade_program(f));
        }
        const GLuint prog = draw_.id();
        // Each feature's uniforms exist only in the variants that compile the feature in.
        auto set1f = [&](const char* name, const char* param) {
            glProgramUniform1f(prog, draw_.uniform(name), p.get_float(param));
        };
        if (features_ & kGrade) {
            set1f("u_brightness", "brightness");
            set1f("u_contrast", "contrast");
            set1f("u_saturation", "saturation");
            const glm::vec3 lift = p.get_vec3("lift"), gamma = p.get_vec3("gamma"),
                            gain = p.get_vec3("gain");
            glProgramUniform3f(prog, draw_.uniform("u_lift"), lift.x, lift.y, lift.z);
            glProgramUniform3f(prog, draw_.uniform("u_gamma"), gamma.x, gamma.y, gamma.z);
            glProgramUniform3f(prog, draw_.uniform("u_gain"), gain.x, gain.y, gain.z);
        }
        if (features_ & kSharpen) set1f("u_sharpen", "sharpen");
        if (features_ & kAberration) set1f("u_aberration", "chromatic_aberration");
        if (features_ & kVignette) {
            set1f("u_vignette", "vignette");
            set1f("u_vignette_radius", "vignette_radius");
            set1f("u_vignette_softness", "vignette_softness");
        }
        if (features_ & kGrain) {
            set1f("u_grain", "grain");
            glProgramUniform1ui(prog, draw_.uniform("u_frame"), GLuint(ctx.frame().frame_index));
        }
        draw_.draw({{"u_src", src->texture, sampler_.id()}});
    }

    std::vector<std::filesystem::path> watched_files() const override { return draw_.watched(); }

private:
    unsigned features_ = 0;
    FullscreenProgram draw_;
    gl::Sampler sampler_;
};

graph::ParamDecl param_vec3(std::string name, glm::vec3 def, double min, double max,
                            std::string help) {
    graph::ParamDecl d;
    d.name = std::move(name);
    d.type = graph::ParamType::Vec3;
    d.default_value = def;
    d.min = min;
    d.max = max;
    d.help = std::move(help);
    return d;
}

}  // namespace

graph::PassType declare_PostGrade() {
    using namespace graph;
    PassType t;
    t.name = "PostGrade";
    t.help = "Display-space post filters after Tonemap, fused: brightness, contrast, saturation, "
             "lift-gamma-gain, sharpen, chromatic aberration, vignette, grain (each compiled in "
             "only when away from identity; all at identity = an exact copy)";
    t.slots.push_back(sampled_input("src", SlotKind::Color, SampleReq::Single, true, "",
                                    "display-encoded colour (Tonemap's ldr)"));
    SlotDecl dst = color_output("dst", OutputInit::Overwrite, "the graded colour (RGBA8 UNORM)");
    dst.samples = SampleReq::Single;
    dst.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA8;
        return d;
    };
    t.slots.push_back(std::move(dst));
    t.params.push_back(
        param_float("brightness", 0.0f, -1.0, 1.0, "added to every channel (0 = off)"));
    t.params.push_back(
        param_float("contrast", 1.0f, 0.0, 3.0, "scale about mid-grey 0.5 (1 = off)"));
    t.params.push_back(
        param_float("saturation", 1.0f, 0.0, 3.0,
                    "mix from Rec.709 luma grey (0) through the image (1 = off) and beyond"));
    t.params.push_back(param_vec3("lift", glm::vec3(0.0f), -1.0, 1.0,
                                  "shadows: c + lift (1 - c), per channel (0 = off)"));
    t.params.push_back(param_vec3("gamma", glm::vec3(1.0f), 0.1, 4.0,
                                  "midtones: c^(1/gamma), per channel; > 1 brightens (1 = off)"));
    t.params.push_back(param_vec3("gain", glm::vec3(1.0f), 0.0, 4.0,
                                  "highlights: c × gain, per channel (1 = off)"));
    t.params.push_back(param_float("sharpen", 0.0f, 0.0, 4.0,
                                   "unsharp mask strength, 4-neighbour Laplacian (0 = off)"));
    t.params.push_back(param_float("chromatic_aberration", 0.0f, 0.0, 0.1,
                                   "red scaled out, blue in, by this fraction of the distance "
                                   "from the centre (0 = off)"));
    t.params.push_back(
        param_float("vignette", 0.0f, 0.0, 1.0, "darkening at the corners: 1 = black (0 = off)"));
    t.params.push_back(
        param_float("vignette_radius", 0.5f, 0.0, 1.5,
                    "where the darkening starts, as a fraction of the half-diagonal"));
    t.params.push_back(param_float("vignette_softness", 0.5f, 0.01, 2.0,
                                   "width of the falloff, as a fraction of the half-diagonal"));
    t.params.push_back(param_float("grain", 0.0f, 0.0, 0.5,
                                   "film grain: zero-mean monochrome noise of this standard "
                                   "deviation, new every frame (0 = off)"));
    t.create = [] { return std::make_unique<PostGradePass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_PostGrade() {
    return {grade_program(0), grade_program(kGrade | kSharpen | kAberration | kVignette | kGrain)};
}

}  // namespace facet::passes
