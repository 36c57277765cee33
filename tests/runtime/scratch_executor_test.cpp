// Scratch textures on real GL: the executor gives a pass the texture the plan allocated (an
// attached one is in the pass's framebuffer, cleared), refuses an undeclared name, and every
// texture the pool creates is one of the plan's, at the bytes the plan reports.
#include <doctest/doctest.h>

#include <stdexcept>

#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "graph/runtime/gl_format.h"
#include "tests/runtime/runtime_support.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::graph;
using namespace facet::test::rt;

namespace {

struct Seen {
    GLuint tmp = 0, depth = 0, attached_depth = 0;
    int tmp_width = 0;
    float depth_value = 0.0f;
    bool threw = false;
    // target_level(): a framebuffer of its own holding the level, the viewport at its size.
    GLuint level_fbo = 0, pass_fbo = 0, level_attached = 0;
    GLint viewport_w = 0;
    bool refused_level = false, refused_foreign = false;
};
Seen& seen() {
    static Seen s;
    return s;
}

class ScratchUser final : public Pass {
public:
    void execute(PassContext& ctx) override {
        const TextureView* tmp = ctx.scratch("tmp");
        const TextureView* depth = ctx.scratch("depth");
        seen().tmp = tmp ? tmp->texture : 0;
        seen().tmp_width = tmp ? tmp->desc.width : 0;
        seen().depth = depth ? depth->texture : 0;
        GLint name = 0;
        glGetNamedFramebufferAttachmentParameteriv(ctx.framebuffer(), GL_DEPTH_ATTACHMENT,
                                                   GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
        seen().attached_depth = GLuint(name);
        if (depth)  // cleared to 1 before execute()
            glGetTextureSubImage(depth->texture, 0, 0, 0, 0, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT,
                                 sizeof(float), &seen().depth_value);
        try {
            ctx.scratch("tmpp");
        } catch (const std::logic_error&) {
            seen().threw = true;
        }
        if (tmp) {
            seen().pass_fbo = ctx.framebuffer();
            seen().level_fbo = ctx.target_level(*tmp, 0);
            GLint vp[4] = {};
            glGetIntegerv(GL_VIEWPORT, vp);
            seen().viewport_w = vp[2];
            GLint attached = 0;
            glGetNamedFramebufferAttachmentParameteriv(seen().level_fbo, GL_COLOR_ATTACHMENT0,
                                                       GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
                                                       &attached);
            seen().level_attached = GLuint(attached);
            try {
                ctx.target_level(*tmp, tmp->levels);  // one past the last level
            } catch (const std::logic_error&) {
                seen().refused_level = true;
            }
            TextureView foreign = *tmp;
            foreign.texture = tmp->texture + 1000;
            try {
                ctx.target_level(foreign, 0);
            } catch (const std::logic_error&) {
                seen().refused_foreign = true;
            }
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx.framebuffer());
        }
    }
};

const PassType& scratch_user_type() {
    static const PassType t = [] {
        PassType t;
        t.name = "ScratchUser";
        t.help = "test pass";
        SlotDecl out;
        out.name = "out";
        out.dir = SlotDir::Output;
        out.access = SlotAccess::Attachment;
        t.slots.push_back(out);
        ScratchDecl tmp;
        tmp.name = "tmp";
        tmp.format = Format::RGBA16F;
        tmp.relative_to = "out";
        tmp.scale = 0.5;
        t.scratch.push_back(tmp);
        ScratchDecl depth;
        depth.name = "depth";
        depth.format = Format::Depth32F;
        depth.relative_to = "out";
        depth.attach = true;
        t.scratch.push_back(depth);
        t.create = [] { return std::make_unique<ScratchUser>(); };
        return t;
    }();
    return t;
}

// Static: a compiled plan points at its pass types in the registry, so the registry must outlive
// every plan (a registry local to compile_with() left the plans dangling: ASan's use-after-free).
const PassRegistry& scratch_registry() {
    static const PassRegistry r = [] {
        PassRegistry reg;
        reg.add(scratch_user_type());
        reg.add(gradient_type());
        reg.add(halve_type());
        return reg;
    }();
    return r;
}

CompiledGraph compile_with(const std::string& json) {
    const PassRegistry& reg = scratch_registry();
    std::vector<Diagnostic> d;
    auto desc = parse_pipeline(json, "scratch.json", d);
    REQUIRE(desc.has_value());
    CompileOptions o;
    o.screen = {16, 8};
    auto r = compile(*desc, reg, o);
    INFO(format_all(r.diagnostics));
    REQUIRE(r.graph.has_value());
    return std::move(*r.graph);
}

// Bytes of every level of a GL texture, from what GL says it holds.
std::uint64_t gl_bytes(GLuint tex, const ResolvedDesc& d) {
    GLint levels = 0;
    glGetTextureParameteriv(tex, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    std::uint64_t total = 0;
    for (int l = 0; l < std::max(1, levels); ++l) {
        GLint w = 0, h = 0, depth = 0;
        glGetTextureLevelParameteriv(tex, l, GL_TEXTURE_WIDTH, &w);
        glGetTextureLevelParameteriv(tex, l, GL_TEXTURE_HEIGHT, &h);
        glGetTextureLevelParameteriv(tex, l, GL_TEXTURE_DEPTH, &depth);
        total += std::uint64_t(w) * std::uint64_t(h) * std::uint64_t(std::max(1, depth)) *
                 std::uint64_t(d.samples) * std::uint64_t(bytes_per_pixel(d.format));
    }
    return total;
}

}  // namespace

TEST_CASE("scratch textures: given to the pass, attached and cleared, undeclared names refused; "
          "target_level") {
    test::GlErrorGuard guard;
    const CompiledGraph g = compile_with(R"({
  "resources": {"out": {"format": "rgba8"}},
  "passes": [{"name": "user", "type": "ScratchUser", "outputs": {"out": "out"}}],
  "output": "out"
})");
    Executor ex;
    ex.set_plan(g, nullptr);
    seen() = {};
    FrameData frame;
    ex.execute(frame);
    CHECK(seen().tmp != 0);
    CHECK(seen().tmp_width == 8);
    CHECK(seen().depth != 0);
    CHECK(seen().attached_depth == seen().depth);
    CHECK(seen().depth_value == 1.0f);
    CHECK(seen().threw);
    CHECK(seen().level_fbo != 0);
    CHECK(seen().level_fbo != seen().pass_fbo);
    CHECK(seen().level_attached == seen().tmp);
    CHECK(seen().viewport_w == 8);
    CHECK(seen().refused_level);
    CHECK(seen().refused_foreign);
}

TEST_CASE("every texture the pool creates is in the plan, at the bytes the plan reports") {
    test::GlErrorGuard guard;
    const CompiledGraph g = compile_with(R"({
  "resources": {"out": {"format": "rgba8"}, "pyr": {"format": "rgba32f", "mips": "full"},
                "res": {"format": "rgba32f", "size": [8, 4]}},
  "passes": [
    {"name": "g", "type": "Gradient", "outputs": {"out": "pyr.mip[0]"}},
    {"name": "h1", "type": "Halve", "inputs": {"src": "pyr.mip[0]"}, "outputs": {"dst": "pyr.mip[1]"}},
    {"name": "h2", "type": "Halve", "inputs": {"src": "pyr.mip[1]"}, "outputs": {"dst": "res"}},
    {"name": "user", "type": "ScratchUser", "outputs": {"out": "out"}}
  ],
  "output": "out"
})");
    Executor ex;
    ex.set_plan(g, nullptr);
    CHECK(ex.realize_stats().textures_created == int(g.physical.size()));
    std::uint64_t from_gl = 0, planned = 0;
    for (std::size_t i = 0; i < g.physical.size(); ++i) {
        const PhysicalTexture& t = g.physical[i];
        REQUIRE_FALSE(t.resources.empty());
        const TextureView v = ex.view(t.resources.front());
        from_gl += gl_bytes(v.texture, t.desc);
        planned += t.desc.bytes();
    }
    CHECK(from_gl == planned);
    CHECK(planned == g.bytes_aliased + g.bytes_persistent);
    // The scratch textures are among them.
    CHECK(g.find_resource("user/tmp") >= 0);
    CHECK(g.find_resource("user/depth") >= 0);
}
