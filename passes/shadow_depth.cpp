// ShadowDepth: one instance per shadow-casting directional light (`"repeat": "shadow_lights"`).
// Renders the scene's depth from the light into a depth32f map whose orthographic frustum is
// fitted to what the camera sees ("fit": "view", passes/shadow_fit.h: the receivers in the view
// up to `shadow_distance`, every caster towards the light, texel-snapped) or to the whole scene's
// bounds ("scene"), and records in FrameData::shadows[light] what a receiver needs.
#include <algorithm>

#include "core/scene/gpu_scene.h"
#include "passes/pass_common.h"
#include "passes/shadow_fit.h"

namespace facet::passes {
namespace {

gl::ProgramDesc depth_program() {
    return {"ShadowDepth/depth",
            {{GL_VERTEX_SHADER, "shadow_depth/depth.vert"}, {GL_FRAGMENT_SHADER, "shadow_depth/depth.frag"}},
            {}};
}

enum Cull { CullBack = 0, CullFront = 1, CullNone = 2 };

ShadowFit fit_for(const graph::FrameData& frame, const graph::ParamSet& params, const glm::vec3& dir, int res) {
    if (params.get_enum("fit") == "scene") return fit_directional_shadow(frame.scene->bounds, dir, res);
    const float aspect = frame.screen.height > 0 ? float(frame.screen.width) / float(frame.screen.height) : 1.0f;
    const ViewVolume view = view_volume(frame.camera, aspect);
    // One map: the first (and only) cascade of [znear, shadow_distance].
    const float distance = params.get_float("shadow_distance");
    return fit_directional_shadow_to_view(frame.scene->bounds, dir, view, view.znear, distance, res);
}

class ShadowDepthPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        program_ = build_pass_program(ctx, depth_program(), watched_);
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        const graph::CompiledPass& pass = ctx.pass();
        const graph::TextureView* out = ctx.output("depth");
        // The scene light this instance stands for, not the instance number: with lights
        // [A casting no shadow, B casting] instance 0 renders B.
        const int light = ctx.light();
        if (!out || !frame.scene || light < 0 || light >= int(frame.scene->lights.size())) return;
        if (int(frame.shadows.size()) < int(frame.scene->lights.size()))
            frame.shadows.resize(frame.scene->lights.size());

        const auto& params = ctx.params();
        const DirectionalLight& l = frame.scene->lights[std::size_t(light)];
        const int res = std::max(out->desc.width, out->desc.height);
        const ShadowFit fit = fit_for(frame, params, l.direction, res);

        graph::ShadowView& sv = frame.shadows[std::size_t(light)];
        sv.valid = true;
        sv.light_view_proj = fit.view_proj;
        sv.light_dir = glm::normalize(l.direction);
        sv.texel_world = std::max(fit.extent.x / float(std::max(out->desc.width, 1)),
                                  fit.extent.y / float(std::max(out->desc.height, 1)));
        sv.depth_range = fit.depth_range;
        sv.bias_constant = params.get_float("bias_constant");
        sv.bias_slope = params.get_float("bias_slope");
        sv.bias_normal = params.get_float("bias_normal");
        sv.map = *out;

        if (!frame.gpu) return;
        reset_gl_state();
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        if (sv.bias_slope > 0.0f) {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(sv.bias_slope, 0.0f);
        }
        const int cull = enum_index(*pass.type, params, "cull");
        glCullFace(cull == CullFront ? GL_FRONT : GL_BACK);

        glUseProgram(program_.id());
        glProgramUniformMatrix4fv(program_.id(), 0, 1, GL_FALSE, &fit.view_proj[0][0]);
        glBindVertexArray(frame.gpu->vertex_array());
        for (const DrawItem& item : frame.gpu->draws()) {
            // Blended surfaces (glass, decals) do not cast: a full shadow would be wrong and a
            // partial one needs a translucency map.
            if (item.alpha_mode == AlphaMode::Blend) continue;
            if (cull == CullNone || item.double_sided) glDisable(GL_CULL_FACE);
            else glEnable(GL_CULL_FACE);
            glProgramUniformMatrix4fv(program_.id(), 1, 1, GL_FALSE, &item.model[0][0]);
            frame.gpu->bind_material(item.material);  // the shader reads the alpha mode
            frame.gpu->draw(item);
        }
        glBindVertexArray(0);
        glUseProgram(0);
        reset_gl_state();
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    gl::Program program_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_ShadowDepth() {
    using namespace graph;
    PassType t;
    t.name = "ShadowDepth";
    t.help = "Depth map of one directional light, orthographic frustum fitted to the view or the scene bounds "
             "(use with \"repeat\": \"shadow_lights\")";
    SlotDecl depth = depth_output("depth", OutputInit::Clear, "the light's depth map (depth32f, resolution²)");
    depth.samples = SampleReq::Single;
    depth.default_desc = [](const ParamSet& p) {
        ResourceDesc d;
        d.format = Format::Depth32F;
        const int r = p.has("resolution") ? p.get_int("resolution") : 2048;
        d.size.kind = SizeSpec::Kind::Fixed;
        d.size.width = r;
        d.size.height = r;
        return d;
    };
    t.slots.push_back(std::move(depth));
    t.params.push_back(param_int("resolution", 2048, 16, 16384, "shadow map width and height (texels)"));
    t.params.push_back(param_enum("fit", "view", {"view", "scene"},
                                  "light frustum: view = the receivers the camera sees up to shadow_distance "
                                  "(and every caster towards the light), texel-snapped; scene = the whole "
                                  "scene's bounds. A scene the view sees whole gets the same map either way"));
    t.params.push_back(param_float("shadow_distance", 0.0f, 0.0, 1e9,
                                   "fit view: receivers up to this view depth are in the map; beyond it they may fall "
                                   "outside (lit). World units; 0, or anything not beyond the near plane, = the "
                                   "camera's far plane"));
    t.params.push_back(param_float("bias_constant", 0.5f, 0.0, 100.0,
                                   "constant depth bias along the light, in shadow texels (applied by the receiver)"));
    t.params.push_back(param_float("bias_slope", 1.5f, 0.0, 100.0,
                                   "slope-scaled depth bias (glPolygonOffset factor) while rendering the map"));
    t.params.push_back(param_float("bias_normal", 1.0f, 0.0, 100.0,
                                   "normal-offset bias in shadow texels (× sinθ × filter reach; applied by the receiver)"));
    t.params.push_back(param_enum("cull", "back", {"back", "front", "none"},
                                  "faces culled while rendering the map (double-sided materials are never culled)"));
    t.create = [] { return std::make_unique<ShadowDepthPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_ShadowDepth() { return {depth_program()}; }

}  // namespace facet::passes
