// ReferenceShadow: exact visibility of every light, one shadow ray per sample on
// the CPU (Intel Embree, core/raytrace), for the reference render (pipelines/reference.json).
//
// Per frame: the scene is drawn into a G-buffer of the visibility image's size (world position
// and geometric normal, from PBRForward's own vertex shader and surface code, so the points are
// exactly those PBRForward shades), read back, a ray traced from p + ε·N towards each shadow-
// casting light (along its direction, or to a point or spot light's position), and the result
// uploaded as a two-layer RGBA8 image (light i in channel i % 4 of layer i / 4) that
// PBRForward's `visibility` input uses instead of its shadow maps.
//
// Why a G-buffer of positions rather than reconstructing them from the scene depth: float
// positions carry no reconstruction error (which grows with distance and with a scene far from
// the origin), and the normal for the offset comes along. It costs 28 bytes a sample with its
// depth; at 16 samples a pixel of 1280×720 that is 413 MB, acceptable for a reference taking
// seconds, and it is the plan's scratch (reference_draw.h): allocated, aliased and reported.
#include <algorithm>
#include <memory>

#include "core/log.h"
#include "core/raytrace/ray_scene.h"
#include "core/raytrace/visibility.h"
#include "core/scene/gpu_scene.h"
#include "passes/pass_common.h"
#include "passes/reference_draw.h"

namespace facet::passes {
namespace {

class ReferenceShadowPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        program_ = build_gbuffer_program(ctx, "ReferenceShadow", watched_);
        // The BVH follows the scene: rebuilt at every prepare (a new plan or a new scene), never
        // per frame. Embree builds the helmet's 46k triangles in tens of milliseconds.
        rays_.reset();
        if (ctx.scene) {
            rt::RaySceneOptions o;
            o.threads = std::max(1, ctx.pass.params.get_int("threads"));
            o.alpha_mask = ctx.pass.params.get_enum("alpha_mask") == "ignore"
                               ? rt::AlphaMaskPolicy::Ignore
                               : rt::AlphaMaskPolicy::Filter;
            rays_ = std::make_unique<rt::RayScene>(*ctx.scene, o);
            offset_ = rt::shadow_ray_offset(ctx.scene->bounds) *
                      ctx.pass.params.get_float("offset_scale");
        }
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        const graph::TextureView* out = ctx.output("visibility");
        if (!out || !frame.scene || !frame.gpu || !rays_) return;

        // 1. The G-buffer (scratch attached to this pass's framebuffer), read back bottom-up as
        // the visibility texture is addressed: no flip needed.
        if (!render_gbuffer(ctx, program_, positions_, normals_)) return;
        reset_gl_state();
        const int width = out->desc.width, height = out->desc.height;
        const std::size_t n = positions_.size();
        if (n != std::size_t(width) * std::size_t(height)) return;  // sized like `visibility`
        light_vis_.resize(n);
        packed_.resize(n * 4 * kVisibilityLayers);

        // 2. Trace each shadow-casting light; the others stay lit.
        std::fill(packed_.begin(), packed_.end(), rt::kLit);
        const int lights =
            int(std::min<std::size_t>(frame.scene->lights.size(), 4 * kVisibilityLayers));
        std::size_t traced = 0;
        for (int i = 0; i < lights; ++i) {
            const DirectionalLight& l = frame.scene->lights[std::size_t(i)];
            if (!l.casts_shadow) continue;
            const int threads = ctx.params().get_int("threads");
            traced += l.type == LightType::Directional
                          ? rt::directional_visibility(*rays_, positions_, normals_, l.direction,
                                                       offset_, light_vis_, scratch_, threads)
                          : rt::position_visibility(*rays_, positions_, normals_, l.position,
                                                    offset_, light_vis_, scratch_, threads);
            const std::size_t layer = std::size_t(i / 4), channel = std::size_t(i % 4);
            std::uint8_t* dst = packed_.data() + layer * n * 4 + channel;
            for (std::size_t k = 0; k < n; ++k)
                dst[k * 4] = light_vis_[k];
        }
        rays_traced_ = traced;

        // 3. Upload.
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage3D(out->texture, 0, 0, 0, 0, width, height, kVisibilityLayers, GL_RGBA,
                            GL_UNSIGNED_BYTE, packed_.data());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    BoundProgram program_;
    std::vector<glm::vec4> positions_, normals_;
    std::vector<std::uint8_t> light_vis_, packed_;
    rt::VisibilityScratch scratch_;
    std::unique_ptr<rt::RayScene> rays_;
    float offset_ = 0.0f;
    std::size_t rays_traced_ = 0;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_ReferenceShadow() {
    using namespace graph;
    PassType t;
    t.name = "ReferenceShadow";
    t.help =
        "Exact visibility of each directional light: one Embree shadow ray per sample on the "
        "CPU (seconds per frame) into PBRForward's `visibility` input (pipelines/reference.json)";
    SlotDecl vis =
        color_output("visibility", OutputInit::Overwrite,
                     "RGBA8 × 2 layers: light i in channel i % 4 of layer i / 4 (1 lit, 0 shadowed "
                     "or facing away); size it like PBRForward's target");
    vis.samples = SampleReq::Single;
    vis.access = SlotAccess::Written;  // uploaded from the rays; the framebuffer holds the G-buffer
    vis.desc_overridable = true;       // the file sizes it (e.g. {"scale": 4} for supersampling)
    vis.default_desc = [](const ParamSet&) { return visibility_desc(); };
    t.slots.push_back(std::move(vis));
    declare_gbuffer_scratch(t, "visibility");
    t.params.push_back(
        param_float("offset_scale", 1.0f, 0.0, 1000.0,
                    "× the shadow-ray origin offset along the normal (1e-4 of the scene size, "
                    "at least ~16 float ulps of its coordinates)"));
    t.params.push_back(param_int("threads", 2, 1, 64, "CPU threads tracing rays"));
    t.params.push_back(
        param_enum("alpha_mask", "filter", {"filter", "ignore"},
                   "alpha-MASK materials: filter = cut-outs let light through (as ShadowDepth); "
                   "ignore = opaque"));
    t.create = [] { return std::make_unique<ReferenceShadowPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_ReferenceShadow() {
    return {gbuffer_program("ReferenceShadow")};
}

}  // namespace facet::passes
