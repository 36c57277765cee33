// ReferenceAO: exact ambient occlusion by ray tracing on the CPU (Intel Embree, core/raytrace/
// occlusion.h), the reference SSAO is measured against; it can also stand in for SSAO → AOBlur
// as PBRForward's `ao` input. Per frame: ReferenceShadow's G-buffer (world position and
// geometric normal from PBRForward's own vertex shader and surface code), read back, `samples`
// cosine-distributed rays of length `radius` per pixel, the open share uploaded as R8.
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

gl::ProgramDesc gbuffer_program() {
    return {"ReferenceAO/gbuffer",
            {{GL_VERTEX_SHADER, "common/scene.vert"},
             {GL_FRAGMENT_SHADER, "reference_shadow/gbuffer.frag"}},
            {}};
}

class ReferenceAoPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        program_ = build_pass_program(ctx, gbuffer_program(), watched_);
        const graph::SlotBinding* out = ctx.pass.output("ao");
        width_ = height_ = 0;
        if (out && !out->resources.empty()) {
            const auto& d = ctx.graph.resources[std::size_t(out->resources[0])].desc;
            width_ = std::max(d.width, 1);
            height_ = std::max(d.height, 1);
        }
        allocate(ctx.pass.name);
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
        if (out->desc.width != width_ || out->desc.height != height_) return;  // re-prepared on resize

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

        const GLsizei bytes = GLsizei(positions_.size() * sizeof(glm::vec4));
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glGetTextureImage(position_.id(), 0, GL_RGBA, GL_FLOAT, bytes, positions_.data());
        glGetTextureImage(normal_.id(), 0, GL_RGBA, GL_FLOAT, bytes, normals_.data());

        const auto& p = ctx.params();
        const float scale = frame.scene->bounds.valid() ? frame.scene->bounds.radius() : 1.0f;
        rays_traced_ = rt::ambient_occlusion(*rays_, positions_, normals_, p.get_float("radius") * scale,
                                             offset_, p.get_int("samples"), ao_, scratch_, p.get_int("threads"));
        // Uploaded as float: GL converts to the R8 target, rounding to the nearest code.
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTextureSubImage2D(out->texture, 0, 0, 0, width_, height_, GL_RED, GL_FLOAT, ao_.data());
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    void allocate(const std::string& name) {
        position_ = gl::Texture(GL_TEXTURE_2D, name + "/position");
        glTextureStorage2D(position_.id(), 1, GL_RGBA32F, width_, height_);
        normal_ = gl::Texture(GL_TEXTURE_2D, name + "/normal");
        glTextureStorage2D(normal_.id(), 1, GL_RGBA16F, width_, height_);
        depth_ = gl::Texture(GL_TEXTURE_2D, name + "/depth");
        glTextureStorage2D(depth_.id(), 1, GL_DEPTH_COMPONENT32F, width_, height_);
        fbo_ = gl::Framebuffer(name + "/gbuffer");
        glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, position_.id(), 0);
        glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT1, normal_.id(), 0);
        glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0);
        const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        glNamedFramebufferDrawBuffers(fbo_.id(), 2, bufs);
        const std::size_t n = std::size_t(width_) * std::size_t(height_);
        positions_.assign(n, glm::vec4(0.0f));
        normals_.assign(n, glm::vec4(0.0f));
        ao_.assign(n, 1.0f);
    }

    gl::Program program_;
    gl::Texture position_, normal_, depth_;
    gl::Framebuffer fbo_;
    int width_ = 0, height_ = 0;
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
    t.help = "Exact ambient occlusion: cosine-distributed Embree rays of length radius per pixel on "
             "the CPU (seconds per frame); SSAO's reference, or PBRForward's `ao` input for stills";
    SlotDecl ao = color_output("ao", OutputInit::Overwrite, "ambient visibility (R8), as SSAO's");
    ao.samples = SampleReq::Single;
    ao.desc_overridable = true;
    ao.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::R8;
        return d;
    };
    t.slots.push_back(std::move(ao));
    t.params.push_back(param_float("radius", 0.1f, 0.001, 2.0,
                                   "ray length, as a fraction of the scene's bounding radius (SSAO's radius)"));
    t.params.push_back(param_int("samples", 256, 1, 4096,
                                 "rays per pixel (stratified: the error is below 1/sqrt(samples))"));
    t.params.push_back(param_int("threads", 2, 1, 64, "CPU threads tracing rays"));
    t.create = [] { return std::make_unique<ReferenceAoPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_ReferenceAO() { return {gbuffer_program()}; }

}  // namespace facet::passes
