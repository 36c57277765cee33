// GenerateMips: fills levels 1.. of a mip chain from the level below them (glGenerateMipmap's
// box filter), declared in the graph like any other write: it reads "x.mip[0]" and writes
// "x.mip[1..n]", so the readers of the whole chain order after it. The transmission pipelines
// use it for the scene colour that refracting draws sample at a roughness-dependent level.
#include "core/log.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

class GenerateMipsPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext&) override { warned_ = false; }

    void execute(graph::PassContext& ctx) override {
        const graph::TextureView* src = ctx.input("src");
        const graph::TextureView* dst = ctx.output("dst");
        if (!src || !dst) return;
        // The level below dst's first is the source glGenerateMipmap reads: the file binds it as
        // src (each level is a resource of its own, and src's view is a texture of its own, so
        // only dst's level can be checked here).
        if (dst->level < 1 || dst->target != GL_TEXTURE_2D) {
            if (!warned_)
                log::warn(
                    "pass '{}' (GenerateMips): src must be the level just below dst's first level "
                    "of the same 2D resource (e.g. src x.mip[0], dst x.mip[1..n]); nothing "
                    "generated",
                    ctx.pass().name);
            warned_ = true;
            return;
        }
        GLint base = 0, max = 1000;
        glGetTextureParameteriv(dst->texture, GL_TEXTURE_BASE_LEVEL, &base);
        glGetTextureParameteriv(dst->texture, GL_TEXTURE_MAX_LEVEL, &max);
        // Only the levels this pass writes: [level − 1 → level, level + levels − 1].
        glTextureParameteri(dst->texture, GL_TEXTURE_BASE_LEVEL, dst->level - 1);
        glTextureParameteri(dst->texture, GL_TEXTURE_MAX_LEVEL, dst->level + dst->levels - 1);
        glGenerateTextureMipmap(dst->texture);
        glTextureParameteri(dst->texture, GL_TEXTURE_BASE_LEVEL, base);
        glTextureParameteri(dst->texture, GL_TEXTURE_MAX_LEVEL, max);
    }

private:
    bool warned_ = false;
};

}  // namespace

graph::PassType declare_GenerateMips() {
    using namespace graph;
    PassType t;
    t.name = "GenerateMips";
    t.help = "Mip levels from the level below (glGenerateMipmap's box filter): src x.mip[0], dst "
             "x.mip[1..n] of the same resource";
    t.slots.push_back(sampled_input("src", SlotKind::Color, SampleReq::Single, true, "",
                                    "the level below dst's first level (x.mip[0])"));
    SlotDecl dst = color_output("dst", OutputInit::Overwrite,
                                "the levels filled (x.mip[1..n]: every level after src)");
    dst.samples = SampleReq::Single;
    dst.desc_overridable = true;  // the file's resource (its format, size and mips)
    dst.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA16F;
        return d;
    };
    t.slots.push_back(std::move(dst));
    t.create = [] { return std::make_unique<GenerateMipsPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_GenerateMips() {
    return {};
}

}  // namespace facet::passes
