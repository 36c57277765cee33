// PointShadowDepth: one instance per shadow-casting point light (`"repeat":
// "point_shadow_lights"`). Renders the six faces of the light's cube in the `cube[]` array
// (layers 6k..6k+5 of one cube-map array), each a 90° perspective view from the light, storing
// the distance to the light over the fitted range (linear, so the receiver compares distances
// and the kernel of a lookup near a cube edge reads the neighbouring face: no seams). Writes
// what a receiver needs into its `view` buffer (`shadow_cube_view[]`, passes/shadow_view.h).
#include <algorithm>

#include "passes/pass_common.h"
#include "passes/shadow_draw.h"
#include "passes/shadow_local_fit.h"
#include "passes/shadow_view.h"

namespace facet::passes {
namespace {

class PointShadowDepthPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        program_ = build_shadow_depth_program(pass_label(ctx.pass), true, watched_);
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        const graph::TextureView* out = ctx.output("depth");
        const graph::BufferView* view_buffer = ctx.output_buffer("view");
        ShadowViewRecord* record = view_buffer ? view_buffer->as<ShadowViewRecord>() : nullptr;
        if (record) *record = ShadowViewRecord{};  // invalid unless this frame renders a cube
        const int light = ctx.element();
        if (!out || !frame.scene || light < 0 || light >= int(frame.scene->lights.size())) return;
        const Light& l = frame.scene->lights[std::size_t(light)];
        const auto& params = ctx.params();
        const LocalShadowFit fit = fit_point_shadow(frame.scene->bounds, l, out->desc.width);

        ShadowViewRecord rec;
        rec.valid = 1;
        rec.light = light;
        rec.frame = frame.frame_index;
        rec.perspective = 1;
        rec.near = 0.0f;  // distance to the light
        rec.depth_range = fit.far;
        rec.texel_world = fit.texel_per_distance;
        rec.bias_constant = params.get_float("bias_constant");
        rec.bias_slope = params.get_float("bias_slope");
        rec.bias_normal = params.get_float("bias_normal");
        if (record) *record = rec;
        if (!frame.gpu || !out->texture || out->layer < 0) return;

        const GLuint p = program_.id();
        const GLint light_view_proj = program_.uniform("u_light_view_proj");
        begin_shadow_depth(0.0f);
        glProgramUniform4f(p, program_.uniform("u_depth_mode"), 2.0f, 0.0f, 1.0f / fit.far,
                           rec.bias_slope);
        glProgramUniform3fv(p, program_.uniform("u_light_pos"), 1, &l.position[0]);
        const ShadowCull cull = ShadowCull(enum_index(*ctx.pass().type, params, "cull"));
        const GLuint fbo = ctx.framebuffer();
        const float one = 1.0f;
        for (int face = 0; face < 6; ++face) {
            // The executor attached the cube's first face; each face is its own layer.
            glNamedFramebufferTextureLayer(fbo, GL_DEPTH_ATTACHMENT, out->texture, 0,
                                           out->layer + face);
            glClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &one);
            const glm::mat4 vp = cube_face_view_proj(l.position, face, fit.near, fit.far);
            glProgramUniformMatrix4fv(p, light_view_proj, 1, GL_FALSE, &vp[0][0]);
            draw_shadow_casters(frame, program_, cull);
        }
        glNamedFramebufferTextureLayer(fbo, GL_DEPTH_ATTACHMENT, out->texture, 0, out->layer);
        reset_gl_state();
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    BoundProgram program_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_PointShadowDepth() {
    using namespace graph;
    PassType t;
    t.name = "PointShadowDepth";
    t.help = "Cube depth map of one point light (six 90° faces, distance to the light; use with "
             "\"repeat\": \"point_shadow_lights\"; the cubes are the elements of one cube array)";
    SlotDecl depth = depth_output("depth", OutputInit::Clear,
                                  "the light's cube (depth32f, resolution² × 6 faces)");
    depth.samples = SampleReq::Single;
    depth.default_desc = [](const ParamSet& p) {
        ResourceDesc d;
        d.format = Format::Depth32F;
        if (p.has("resolution_mode") && p.get_enum("resolution_mode") == "auto") {
            // A face spans 90°: half the output's larger side, to a power of two, 128..2048.
            d.size.kind = SizeSpec::Kind::ScreenPow2;
            d.size.scale = 0.5;
            d.size.width = 128;
            d.size.height = 2048;
        } else {
            const int r = p.has("resolution") ? p.get_int("resolution") : 512;
            d.size.kind = SizeSpec::Kind::Fixed;
            d.size.width = r;
            d.size.height = r;
        }
        d.layers = 6;
        d.cube = true;
        return d;
    };
    t.slots.push_back(std::move(depth));
    t.slots.push_back(shadow_view_output());
    t.params.push_back(
        param_int("resolution", 512, 16, 8192,
                  "width and height of each cube face (texels; resolution_mode fixed)"));
    t.params.push_back(
        param_enum("resolution_mode", "fixed", {"fixed", "auto"},
                   "fixed = `resolution`; auto = follows the output: the next power of two of half "
                   "max(width, height), clamped to 128..2048 (320x180 -> 256, 1280x720 -> 1024)"));
    t.params.push_back(param_float(
        "bias_constant", 1.0f, 0.0, 100.0,
        "constant bias along the light ray, in texels at the receiver (applied by the receiver)"));
    t.params.push_back(
        param_float("bias_slope", 1.5f, 0.0, 100.0,
                    "slope-scaled bias added to the stored distance (× its screen-space slope)"));
    t.params.push_back(
        param_float("bias_normal", 1.0f, 0.0, 100.0,
                    "normal-offset bias in texels at the receiver (× sinθ × filter reach)"));
    t.params.push_back(
        param_enum("cull", "back", {"back", "front", "none"},
                   "faces culled while rendering (double-sided materials are never culled)"));
    t.create = [] { return std::make_unique<PointShadowDepthPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_PointShadowDepth() {
    return {shadow_depth_program(true)};
}

}  // namespace facet::passes
