// SSAO: screen-space ambient occlusion, GTAO class (shaders/ssao/gtao.frag), from DepthNormal's
// depth and normal into a single-channel AO image (1 = open, 0 = fully occluded) that AOBlur
// smooths and PBRForward's `ao` input multiplies into the ambient / IBL term only.
//
// The radius is a fraction of the scene's bounding radius, so one setting suits a helmet in
// metres and a Sketchfab download in centimetres alike; ReferenceAO takes the same param, so the
// two estimate the same quantity (cosine-weighted visibility within that distance).
#include <algorithm>

#include "passes/fullscreen_draw.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

gl::ProgramDesc gtao_program() {
    return {"SSAO/gtao",
            {{GL_VERTEX_SHADER, "common/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "ssao/gtao.frag"}},
            {}};
}

class SsaoPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        draw_.build(ctx, gtao_program());
        // The depth is gathered (2×2 texels) at the borders too: clamped, not wrapped.
        if (!sampler_) sampler_ = make_clamp_sampler("SSAO/depth_clamp", GL_NEAREST);
    }

    void execute(graph::PassContext& ctx) override {
        const graph::TextureView* depth = ctx.input("depth");
        const graph::TextureView* normal = ctx.input("normal");
        const graph::TextureView* out = ctx.output("ao");
        if (!depth || !normal || !out) return;
        const graph::FrameData& frame = ctx.frame();
        const auto& p = ctx.params();
        const GLuint prog = draw_.id();
        const float scale =
            frame.scene && frame.scene->bounds.valid() ? frame.scene->bounds.radius() : 1.0f;
        const glm::mat4 inv_proj = glm::inverse(frame.projection);
        const bool ortho = frame.projection[3][3] == 1.0f;
        // Pixels per world unit at view distance 1 (perspective) or anywhere (orthographic).
        const float px_per_unit = frame.projection[1][1] * 0.5f * float(out->desc.height);
        glProgramUniformMatrix4fv(prog, draw_.uniform("u_inv_proj"), 1, GL_FALSE, &inv_proj[0][0]);
        glProgramUniformMatrix4fv(prog, draw_.uniform("u_view"), 1, GL_FALSE, &frame.view[0][0]);
        glProgramUniform1f(prog, draw_.uniform("u_radius"), p.get_float("radius") * scale);
        glProgramUniform1f(prog, draw_.uniform("u_px_per_unit"), px_per_unit);
        glProgramUniform1i(prog, draw_.uniform("u_directions"), p.get_int("directions"));
        glProgramUniform1i(prog, draw_.uniform("u_steps"), p.get_int("steps"));
        glProgramUniform1f(prog, draw_.uniform("u_intensity"), p.get_float("intensity"));
        glProgramUniform1f(prog, draw_.uniform("u_falloff"), p.get_float("falloff"));
        glProgramUniform1i(prog, draw_.uniform("u_ortho"), ortho ? 1 : 0);
        glProgramUniform4f(prog, draw_.uniform("u_depth_to_distance"), -inv_proj[2][2],
                           -inv_proj[3][2], inv_proj[2][3], inv_proj[3][3]);
        draw_.draw({{"u_depth", depth->texture, sampler_.id()}, {"u_normal", normal->texture}});
    }

    std::vector<std::filesystem::path> watched_files() const override { return draw_.watched(); }

private:
    FullscreenProgram draw_;
    gl::Sampler sampler_;
};

}  // namespace

graph::PassType declare_SSAO() {
    using namespace graph;
    PassType t;
    t.name = "SSAO";
    t.help = "Screen-space ambient occlusion, GTAO (horizon slices, cosine-weighted): "
             "DepthNormal's depth and normal → AO (1 open, 0 occluded; R8)";
    t.slots.push_back(sampled_input("depth", SlotKind::Depth, SampleReq::Single, true, "",
                                    "DepthNormal's depth"));
    t.slots.push_back(sampled_input("normal", SlotKind::Color, SampleReq::Single, true, "",
                                    "DepthNormal's world normal (w = 1 on surfaces)"));
    SlotDecl ao = color_output("ao", OutputInit::Overwrite, "ambient visibility (R8)");
    ao.samples = SampleReq::Single;
    ao.desc_overridable = true;  // the file may size it (e.g. {"scale": 4}: supersampling)
    ao.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::R8;
        return d;
    };
    t.slots.push_back(std::move(ao));
    t.params.push_back(
        param_float("radius", 0.1f, 0.001, 2.0,
                    "occlusion distance, as a fraction of the scene's bounding radius"));
    t.params.push_back(
        param_int("directions", 4, 1, 16,
                  "slices per pixel (screen directions; a 4×4 blur adds 16 rotations)"));
    t.params.push_back(param_int("steps", 6, 1, 32, "depth samples on each side of a slice"));
    t.params.push_back(param_float("intensity", 1.0f, 0.0, 8.0,
                                   "exponent on the visibility (1 = physical; > 1 darker)"));
    t.params.push_back(param_float("falloff", 0.2f, 0.0, 1.0,
                                   "occluders fade out over this fraction of the radius at its end "
                                   "(0 = a hard cut, as the ray-traced reference)"));
    t.create = [] { return std::make_unique<SsaoPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_SSAO() {
    return {gtao_program()};
}

}  // namespace facet::passes
