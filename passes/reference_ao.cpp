// ReferenceAO: exact ambient occlusion by ray tracing on the CPU (Intel Embree, core/raytrace/
// occlusion.h), the reference SSAO is measured against; it can also stand in for SSAO → AOBlur
// as PBRForward's `ao` input. Per frame: the reference G-buffer (passes/reference_draw.h: world
// position and geometric normal from PBRForward's own vertex shader and surface code), read back,
// `samples` cosine-distributed rays of length `radius` per pixel, the open share uploaded as R8.
// Seconds per frame at screen sizes; meant for 128-pixel comparisons and stills.
#include <algorithm>
#include <memory>

#include "core/raytrace/occlusion.h"
#include "core/raytrace/ray_scene.h"
#include "core/scene/gpu_scene.h"
#include "passes/pass_common.h"
#include "passes/reference_draw.h"

namespace facet::passes {
namespace {

class ReferenceAoPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        program_ = build_gbuffer_program(ctx, "ReferenceAO", watched_);
        rays_.reset();
        if (ctx.scene) {
            rt::RaySceneOptions o;
            o.threads = std::max(1, ctx.pass.params.get_int("threads"));
            rays_ = std::make_unique<rt::RayScene>(*ctx.scene, o);
            offset_ = rt::shadow_ray_offset(ctx.scene->bounds);
        }
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        const graph::TextureView* out = ctx.output("ao");
        if (!out || !frame.scene || !frame.gpu || !rays_) return;

        // The G-buffer (scratch attached to this pass's framebuffer), read back bottom-up as
        // the AO texture is addressed.
        if (!render_gbuffer(ctx, program_, positions_, normals_)) return;
        reset_gl_state();
        const int width = out->desc.width, height = out->desc.height;
        if (positions_.size() != std::size_t(width) * std::size_t(height))
            return;  // sized like `ao`

        ao_.resize(positions_.size());
        const auto& p = ctx.params();
        const float scale = frame.scene->bounds.valid() ? frame.scene->bounds.radius() : 1.0f;
        rays_traced_ = rt::ambient_occlusion(
            *rays_, positions_, normals_, p.get_float("radius") * scale, offset_,
            p.get_int("samples"), ao_, scratch_, p.get_int("threads"));
        // Uploaded as float: GL converts to the R8 target, rounding to the nearest code.
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTextureSubImage2D(out->texture, 0, 0, 0, width, height, GL_RED, GL_FLOAT, ao_.data());
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    BoundProgram program_;
    std::vector<glm::vec4> positions_, normals_;
    std::vector<float> ao_;
    rt::OcclusionScratch scratch_;
    std::unique_ptr<rt::RayScene> rays_;
    float offset_ = 0.0f;
    std::size_t rays_traced_ = 0;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_ReferenceAO() {
    using namespace graph;
    PassType t;
    t.name = "ReferenceAO";
    t.help =
        "Exact ambient occlusion: cosine-distributed Embree rays of length radius per pixel on "
        "the CPU (seconds per frame); SSAO's reference, or PBRForward's `ao` input for stills";
    SlotDecl ao = color_output("ao", OutputInit::Overwrite, "ambient visibility (R8), as SSAO's");
    ao.samples = SampleReq::Single;
    ao.access = SlotAccess::Written;  // uploaded from the rays; the framebuffer holds the G-buffer
    ao.desc_overridable = true;
    ao.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::R8;
        return d;
    };
    t.slots.push_back(std::move(ao));
    declare_gbuffer_scratch(t, "ao");
    t.params.push_back(
        param_float("radius", 0.1f, 0.001, 2.0,
                    "ray length, as a fraction of the scene's bounding radius (SSAO's radius)"));
    t.params.push_back(
        param_int("samples", 256, 1, 4096,
                  "rays per pixel (stratified: the error is below 1/sqrt(samples))"));
    t.params.push_back(param_int("threads", 2, 1, 64, "CPU threads tracing rays"));
    t.create = [] { return std::make_unique<ReferenceAoPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_ReferenceAO() {
    return {gbuffer_program("ReferenceAO")};
}

}  // namespace facet::passes
