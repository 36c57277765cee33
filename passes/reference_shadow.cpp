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
// the origin), and the normal for the offset comes along. It costs 24 bytes a sample; at 16
// samples a pixel of 1280×720 that is 354 MB, acceptable for a reference taking seconds.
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

gl::ProgramDesc gbuffer_program() {
    return {"ReferenceShadow/gbuffer",
            {{GL_VERTEX_SHADER, "common/scene.vert"},
             {GL_FRAGMENT_SHADER, "reference_shadow/gbuffer.frag"}},
            {}};
}

class ReferenceShadowPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        program_ = build_pass_program(ctx, gbuffer_program(), watched_);
        const graph::SlotBinding* out = ctx.pass.output("visibility");
        width_ = height_ = 0;
        if (out && !out->resources.empty()) {
            const auto& d = ctx.graph.resources[std::size_t(out->resources[0])].desc;
            width_ = std::max(d.width, 1);
            height_ = std::max(d.height, 1);
        }
        position_ = gl::Texture(GL_TEXTURE_2D, ctx.pass.name + "/position");
        glTextureStorage2D(position_.id(), 1, GL_RGBA32F, width_, height_);
        normal_ = gl::Texture(GL_TEXTURE_2D, ctx.pass.name + "/normal");
        glTextureStorage2D(normal_.id(), 1, GL_RGBA16F, width_, height_);
        depth_ = gl::Texture(GL_TEXTURE_2D, ctx.pass.name + "/depth");
        glTextureStorage2D(depth_.id(), 1, GL_DEPTH_COMPONENT32F, width_, height_);
        fbo_ = gl::Framebuffer(ctx.pass.name + "/gbuffer");
        glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, position_.id(), 0);
        glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT1, normal_.id(), 0);
        glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0);
        const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        glNamedFramebufferDrawBuffers(fbo_.id(), 2, bufs);

        const std::size_t n = std::size_t(width_) * std::size_t(height_);
        positions_.assign(n, glm::vec4(0.0f));
        normals_.assign(n, glm::vec4(0.0f));
        light_vis_.assign(n, rt::kLit);
        packed_.assign(n * 4 * kVisibilityLayers, rt::kLit);

        // The BVH follows the scene: rebuilt at every prepare (a new plan or a new scene), never
        // per frame. Embree builds the helmet's 46k triangles in tens of milliseconds.
        rays_.reset();
        if (ctx.scene) {
            rt::RaySceneOptions o;
            o.threads = std::max(1, ctx.pass.params.get_int("threads"));
            o.alpha_mask = ctx.pass.params.get_enum("alpha_mask") == "ignore" ? rt::AlphaMaskPolicy::Ignore
                                                                              : rt::AlphaMaskPolicy::Filter;
            rays_ = std::make_unique<rt::RayScene>(*ctx.scene, o);
            offset_ = rt::shadow_ray_offset(ctx.scene->bounds) * ctx.pass.params.get_float("offset_scale");
        }
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        const graph::TextureView* out = ctx.output("visibility");
        if (!out || !frame.scene || !frame.gpu || !rays_) return;
        if (out->desc.width != width_ || out->desc.height != height_) return;  // re-prepared on resize

        // 1. G-buffer.
        reset_gl_state();
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.id());
        glViewport(0, 0, width_, height_);
        const float zero[4] = {0, 0, 0, 0}, one = 1.0f;
        glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, 0, zero);
        glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, 1, zero);
        glClearNamedFramebufferfv(fbo_.id(), GL_DEPTH, 0, &one);
        const glm::mat4 view_proj = frame.projection * frame.view;
        glProgramUniformMatrix4fv(program_.id(), kLocViewProj, 1, GL_FALSE, &view_proj[0][0]);
        draw_opaque_scene(frame, program_.id());
        reset_gl_state();
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx.framebuffer());

        // 2. Read back (rows bottom-up, as the visibility texture is addressed: no flip needed).
        const GLsizei bytes = GLsizei(positions_.size() * sizeof(glm::vec4));
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glGetTextureImage(position_.id(), 0, GL_RGBA, GL_FLOAT, bytes, positions_.data());
        glGetTextureImage(normal_.id(), 0, GL_RGBA, GL_FLOAT, bytes, normals_.data());

        // 3. Trace each shadow-casting light; the others stay lit.
        std::fill(packed_.begin(), packed_.end(), rt::kLit);
        const std::size_t n = positions_.size();
        const int lights = int(std::min<std::size_t>(frame.scene->lights.size(), 4 * kVisibilityLayers));
        std::size_t traced = 0;
        for (int i = 0; i < lights; ++i) {
            const DirectionalLight& l = frame.scene->lights[std::size_t(i)];
            if (!l.casts_shadow) continue;
            const int threads = ctx.params().get_int("threads");
            traced += l.type == LightType::Directional
                          ? rt::directional_visibility(*rays_, positions_, normals_, l.direction, offset_,
                                                       light_vis_, scratch_, threads)
                          : rt::position_visibility(*rays_, positions_, normals_, l.position, offset_,
                                                    light_vis_, scratch_, threads);
            const std::size_t layer = std::size_t(i / 4), channel = std::size_t(i % 4);
            std::uint8_t* dst = packed_.data() + layer * n * 4 + channel;
            for (std::size_t k = 0; k < n; ++k) dst[k * 4] = light_vis_[k];
        }
        rays_traced_ = traced;

        // 4. Upload.
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage3D(out->texture, 0, 0, 0, 0, width_, height_, kVisibilityLayers, GL_RGBA,
                            GL_UNSIGNED_BYTE, packed_.data());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    gl::Program program_;
    gl::Texture position_, normal_, depth_;
    gl::Framebuffer fbo_;
    int width_ = 0, height_ = 0;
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
    t.help = "Exact visibility of each directional light: one Embree shadow ray per sample on the "
             "CPU (seconds per frame) into PBRForward's `visibility` input (pipelines/reference.json)";
    SlotDecl vis = color_output("visibility", OutputInit::Overwrite,
                                "RGBA8 × 2 layers: light i in channel i % 4 of layer i / 4 (1 lit, 0 shadowed "
                                "or facing away); size it like PBRForward's target");
    vis.samples = SampleReq::Single;
    vis.desc_overridable = true;  // the file sizes it (e.g. {"scale": 4} for supersampling)
    vis.default_desc = [](const ParamSet&) { return visibility_desc(); };
    t.slots.push_back(std::move(vis));
    t.params.push_back(param_float("offset_scale", 1.0f, 0.0, 1000.0,
                                   "× the shadow-ray origin offset along the normal (1e-4 of the scene size, "
                                   "at least ~16 float ulps of its coordinates)"));
    t.params.push_back(param_int("threads", 2, 1, 64, "CPU threads tracing rays"));
    t.params.push_back(param_enum("alpha_mask", "filter", {"filter", "ignore"},
                                  "alpha-MASK materials: filter = cut-outs let light through (as ShadowDepth); "
                                  "ignore = opaque"));
    t.create = [] { return std::make_unique<ReferenceShadowPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_ReferenceShadow() { return {gbuffer_program()}; }

}  // namespace facet::passes
