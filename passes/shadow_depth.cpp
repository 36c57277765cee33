// ShadowDepth: one instance per shadow-casting spot light and per cascade of a shadow-casting
// directional light (`"repeat": "shadow_lights"`, passes/shadow_sets.h). Renders the scene's
// depth from the light into its layer of the `shadow_map[]` array: an orthographic frustum for a
// directional light, fitted to what the camera sees ("fit": "view", passes/shadow_fit.h: the
// receivers in the view up to `shadow_distance`, every caster towards the light, texel-snapped;
// with cascades, the cascade's slice of that depth by the practical split `cascade_lambda`) or
// to the whole scene's bounds ("scene"); the cone's perspective frustum for a spot light (linear
// depth along its axis). Writes what a receiver needs into its `view` buffer (ShadowViewRecord,
// passes/shadow_view.h; the file binds `shadow_view[]`).
#include <algorithm>

#include "passes/pass_common.h"
#include "passes/shadow_draw.h"
#include "passes/shadow_fit.h"
#include "passes/shadow_local_fit.h"
#include "passes/shadow_sets.h"
#include "passes/shadow_view.h"

namespace facet::passes {
namespace {

float texel_of(const ShadowFit& fit, const graph::TextureView& map) {
    return std::max(fit.extent.x / float(std::max(map.desc.width, 1)),
                    fit.extent.y / float(std::max(map.desc.height, 1)));
}

ViewVolume frame_view(const graph::FrameData& frame) {
    const float aspect =
        frame.screen.height > 0 ? float(frame.screen.width) / float(frame.screen.height) : 1.0f;
    return view_volume(frame.camera, aspect);
}

ShadowFit fit_for(const graph::FrameData& frame, const graph::ParamSet& params,
                  const glm::vec3& dir, int res) {
    if (params.get_enum("fit") == "scene")
        return fit_directional_shadow(frame.scene->bounds, dir, res);
    const ViewVolume view = frame_view(frame);
    // One map: the first (and only) cascade of [znear, shadow_distance].
    const float distance = params.get_float("shadow_distance");
    return fit_directional_shadow_to_view(frame.scene->bounds, dir, view, view.znear, distance,
                                          res);
}

class ShadowDepthPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        ortho_ = build_shadow_depth_program(pass_label(ctx.pass), false, watched_);
        linear_ = build_shadow_depth_program(pass_label(ctx.pass), true, watched_);
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        const graph::TextureView* out = ctx.output("depth");
        const graph::BufferView* view_buffer = ctx.output_buffer("view");
        ShadowViewRecord* record = view_buffer ? view_buffer->as<ShadowViewRecord>() : nullptr;
        if (record) *record = ShadowViewRecord{};  // invalid unless this frame renders a map
        // The scene light this instance stands for, not the instance number: with lights
        // [A casting no shadow, B casting] instance 0 renders B.
        const int element = ctx.element();
        const int light = element < 0 ? -1 : element_light(element);
        if (!out || !frame.scene || light < 0 || light >= int(frame.scene->lights.size())) return;

        const auto& params = ctx.params();
        const Light& l = frame.scene->lights[std::size_t(light)];
        const int res = std::max(out->desc.width, out->desc.height);
        const bool spot = l.type == LightType::Spot;

        // Cascades: only of a directional light fitted to the view (the scene fit has one box).
        const int cascades = spot || params.get_enum("fit") == "scene" ? 1 : cascade_count(l);
        const int cascade = element_cascade(element);
        if (cascade >= cascades) return;  // a stale element (the plan follows the scene's lights)

        ShadowViewRecord rec;
        rec.light = light;
        rec.cascade = cascade;
        rec.cascades = cascades;
        rec.frame = frame.frame_index;
        rec.light_dir = glm::vec4(glm::normalize(glm::dot(l.direction, l.direction) > 0.0f
                                                     ? l.direction
                                                     : glm::vec3(0, -1, 0)),
                                  0.0f);
        rec.bias_constant = params.get_float("bias_constant");
        rec.bias_slope = params.get_float("bias_slope");
        rec.bias_normal = params.get_float("bias_normal");
        if (spot) {
            const LocalShadowFit fit = fit_spot_shadow(frame.scene->bounds, l, res);
            rec.light_view_proj = fit.view_proj;
            rec.perspective = 1;
            rec.near = fit.near;
            rec.depth_range = fit.far - fit.near;
            rec.texel_world = fit.texel_per_distance;
        } else if (cascades == 1) {
            const ShadowFit fit = fit_for(frame, params, l.direction, res);
            rec.light_view_proj = fit.view_proj;
            rec.texel_world = texel_of(fit, *out);
            rec.depth_range = fit.depth_range;
        } else {
            // Every cascade computes the same splits (a pure function of the view and params)
            // and renders its own slice; the depth range is the scene's for every slice.
            const ViewVolume view = frame_view(frame);
            const CascadeFit fits = fit_cascades(frame.scene->bounds, l.direction, view,
                                                 params.get_float("shadow_distance"), cascades,
                                                 params.get_float("cascade_lambda"), res);
            const ShadowFit& fit = fits.boxes[std::size_t(cascade)];
            rec.light_view_proj = fit.view_proj;
            rec.texel_world = texel_of(fit, *out);
            rec.split_far = fits.splits[std::size_t(cascade) + 1];
            rec.depth_range = fit.depth_range;
        }
        rec.valid = 1;
        if (record) *record = rec;
        if (!frame.gpu) return;

        const BoundProgram& program = spot ? linear_ : ortho_;
        const GLuint id = program.id();
        // Spot maps write linear depth from the shader: their slope bias is added there.
        begin_shadow_depth(spot ? 0.0f : rec.bias_slope);
        glProgramUniformMatrix4fv(id, program.uniform("u_light_view_proj"), 1, GL_FALSE,
                                  &rec.light_view_proj[0][0]);
        if (spot) {
            const glm::vec3 dir(rec.light_dir);
            glProgramUniform4f(id, program.uniform("u_depth_mode"), 1.0f, rec.near,
                               1.0f / rec.depth_range, rec.bias_slope);
            glProgramUniform3fv(id, program.uniform("u_light_pos"), 1, &l.position[0]);
            glProgramUniform3fv(id, program.uniform("u_light_axis"), 1, &dir[0]);
        }
        draw_shadow_casters(frame, program,
                            ShadowCull(enum_index(*ctx.pass().type, params, "cull")));
        reset_gl_state();
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    BoundProgram ortho_, linear_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_ShadowDepth() {
    using namespace graph;
    PassType t;
    t.name = "ShadowDepth";
    t.help = "Depth map of one directional light or one of its cascades (orthographic, fitted to "
             "the view or "
             "the scene bounds) or spot light (its cone's perspective) (use with \"repeat\": "
             "\"shadow_lights\"; "
             "the maps are the layers of one array)";
    SlotDecl depth =
        depth_output("depth", OutputInit::Clear, "the light's depth map (depth32f, resolution²)");
    depth.samples = SampleReq::Single;
    depth.default_desc = [](const ParamSet& p) {
        ResourceDesc d;
        d.format = Format::Depth32F;
        if (p.has("resolution_mode") && p.get_enum("resolution_mode") == "auto") {
            // passes/shadow_fit.h auto_shadow_resolution: 320×180 → 512², 1280×720 → 2048².
            d.size.kind = SizeSpec::Kind::ScreenPow2;
            d.size.width = kAutoShadowMin;
            d.size.height = kAutoShadowMax;
            return d;
        }
        const int r = p.has("resolution") ? p.get_int("resolution") : 2048;
        d.size.kind = SizeSpec::Kind::Fixed;
        d.size.width = r;
        d.size.height = r;
        return d;
    };
    t.slots.push_back(std::move(depth));
    t.slots.push_back(shadow_view_output());
    t.params.push_back(param_int("resolution", 2048, 16, 16384,
                                 "shadow map width and height (texels; resolution_mode fixed)"));
    t.params.push_back(
        param_enum("resolution_mode", "fixed", {"fixed", "auto"},
                   "fixed = `resolution`; auto = follows the output: the next power of two of "
                   "max(width, height), clamped to 256..4096 (320x180 -> 512, 1280x720 -> 2048)"));
    t.params.push_back(param_enum(
        "fit", "view", {"view", "scene"},
        "directional light frustum: view = the receivers the camera sees up to "
        "shadow_distance (and every caster towards the light), texel-snapped; scene = "
        "the whole scene's bounds. A scene the view sees whole gets the same map either way"));
    t.params.push_back(param_float(
        "shadow_distance", 0.0f, 0.0, 1e9,
        "fit view: receivers up to this view depth are in the map; beyond it they may fall "
        "outside (lit). World units; 0, or anything not beyond the near plane, = the "
        "camera's far plane"));
    t.params.push_back(
        param_float("cascade_lambda", 0.75f, 0.0, 1.0,
                    "directional lights with cascades (Light::shadow_cascades, --shadow-cascades): "
                    "the practical split of [near, shadow_distance], 1 = logarithmic, 0 = uniform "
                    "(fit view only; fit scene renders one map)"));
    t.params.push_back(param_float(
        "bias_constant", 0.5f, 0.0, 100.0,
        "constant depth bias along the light, in shadow texels (applied by the receiver)"));
    t.params.push_back(param_float(
        "bias_slope", 1.5f, 0.0, 100.0,
        "slope-scaled depth bias (glPolygonOffset factor; spot maps add it in the shader)"));
    t.params.push_back(param_float(
        "bias_normal", 1.0f, 0.0, 100.0,
        "normal-offset bias in shadow texels (× sinθ × filter reach; applied by the receiver)"));
    t.params.push_back(param_enum(
        "cull", "back", {"back", "front", "none"},
        "faces culled while rendering the map (double-sided materials are never culled)"));
    t.create = [] { return std::make_unique<ShadowDepthPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_ShadowDepth() {
    return {shadow_depth_program(false), shadow_depth_program(true)};
}

}  // namespace facet::passes
