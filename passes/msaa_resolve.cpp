// MSAAResolve: multisampled colour (and optionally depth) → single-sample. A framebuffer blit
// when source and target formats agree (the driver's resolve), else a shader that averages the
// colour samples (and takes the nearest depth sample).
#include "core/gl/program_uniforms.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

gl::ProgramDesc resolve_program(bool depth, bool single) {
    gl::ProgramDesc d{std::string("MSAAResolve/") + (depth ? "depth" : "color") +
                          (single ? "_1x" : ""),
                      {{GL_VERTEX_SHADER, "common/fullscreen.vert"},
                       {GL_FRAGMENT_SHADER, "msaa_resolve/resolve.frag"}},
                      {}};
    if (depth) d.defines.push_back("RESOLVE_DEPTH");
    if (single) d.defines.push_back("SINGLE_SAMPLE");
    return d;
}

class MsaaResolvePass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        for (int depth = 0; depth < 2; ++depth)
            for (int single = 0; single < 2; ++single) {
                const gl::ProgramDesc desc = resolve_program(depth, single);
                gl::Program& p = programs_[depth][single];
                p = build_pass_program(ctx, desc, watched_);
                // resolve() binds the source to the first input unit.
                gl::ProgramUniforms(p.id(), desc.label)
                    .bind_units({{"u_src", graph::PassContext::kFirstInputUnit}});
            }
        if (!vao_) vao_ = make_empty_vao("MSAAResolve/vao");
    }

    void execute(graph::PassContext& ctx) override {
        reset_gl_state();
        resolve(ctx, ctx.input("src"), ctx.output("dst"), false);
        resolve(ctx, ctx.input("depth_src"), ctx.output("depth_dst"), true);
        reset_gl_state();
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    void resolve(graph::PassContext& ctx, const graph::TextureView* src,
                 const graph::TextureView* dst, bool depth) {
        if (!src || !dst) return;
        const bool same_size =
            src->desc.width == dst->desc.width && src->desc.height == dst->desc.height;
        if (src->desc.format == dst->desc.format && same_size) {
            // Into the pass's own framebuffer: dst is its only colour attachment and depth_dst
            // its depth, and a colour (depth) blit writes only the colour (depth) attachments.
            const GLuint read = ctx.read_framebuffer(*src);
            glBlitNamedFramebuffer(read, ctx.framebuffer(), 0, 0, src->desc.width, src->desc.height,
                                   0, 0, dst->desc.width, dst->desc.height,
                                   depth ? GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT, GL_NEAREST);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx.framebuffer());
            return;
        }
        // Shader path: draw into the pass framebuffer, touching only the attachment in question.
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx.framebuffer());
        glViewport(0, 0, dst->desc.width, dst->desc.height);
        const bool single = samples_of(*src) == 1;
        const gl::Program& p = programs_[depth ? 1 : 0][single ? 1 : 0];
        if (depth) {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_ALWAYS);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        } else {
            glDepthMask(GL_FALSE);
        }
        glUseProgram(p.id());
        glBindTextureUnit(graph::PassContext::kFirstInputUnit, src->texture);
        glBindSampler(graph::PassContext::kFirstInputUnit, 0);
        glBindVertexArray(vao_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glUseProgram(0);
        reset_gl_state();
    }

    gl::Program programs_[2][2];
    gl::VertexArray vao_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_MSAAResolve() {
    using namespace graph;
    PassType t;
    t.name = "MSAAResolve";
    t.help = "Multisampled colour (and optionally depth) to single-sample";
    t.slots.push_back(sampled_input("src", SlotKind::Color, SampleReq::Any, true, "",
                                    "multisampled colour (a 1-sample source is copied)"));
    t.slots.push_back(sampled_input("depth_src", SlotKind::Depth, SampleReq::Any, false,
                                    "no depth resolved", "multisampled depth (optional)"));
    SlotDecl dst =
        color_output("dst", OutputInit::Overwrite, "single-sample colour (mean of the samples)");
    dst.samples = SampleReq::Single;
    dst.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA16F;
        return d;
    };
    t.slots.push_back(std::move(dst));
    SlotDecl depth_dst =
        depth_output("depth_dst", OutputInit::Overwrite, "single-sample depth (optional)");
    depth_dst.samples = SampleReq::Single;
    depth_dst.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::Depth32F;
        return d;
    };
    t.slots.push_back(std::move(depth_dst));
    t.create = [] { return std::make_unique<MsaaResolvePass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_MSAAResolve() {
    return {resolve_program(false, false), resolve_program(false, true),
            resolve_program(true, false), resolve_program(true, true)};
}

}  // namespace facet::passes
