// Bloom: light above a threshold scatters into a wide, soft glow, as a camera lens and the eye
// scatter it. The scattered part is blurred by a mip chain of the pass's own (scratch, half the
// image's size, `levels` deep): a 13-tap downsample from each level to the next (the first one
// thresholds), then a tent upsample from each level added onto the one above, then a composite
// that moves a share `intensity` of the scattered light from each pixel into the blur (energy-
// conserving: the sum of the image is kept; with threshold 0 the pass is a lerp between the
// image and its blur). Shaders: shaders/bloom/.
//
// Reading level i of the chain while rendering level i ± 1 of the same texture would be a
// feedback loop under GL's rules unless the read range excludes the written level, so each draw
// narrows the texture's base and max level to the level it reads (restored at the end).
#include <algorithm>

#include "passes/fullscreen_draw.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

constexpr int kMaxLevels = 8;

gl::ProgramDesc bloom_program(const char* name) {
    return {std::string("Bloom/") + name,
            {{GL_VERTEX_SHADER, "common/fullscreen.vert"},
             {GL_FRAGMENT_SHADER, std::string("bloom/") + name + ".frag"}},
            {}};
}

class BloomPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        down_.build(ctx, bloom_program("downsample"));
        up_.build(ctx, bloom_program("upsample"));
        composite_.build(ctx, bloom_program("composite"));
        if (!sampler_) sampler_ = make_clamp_sampler("Bloom/linear_clamp", GL_LINEAR);
    }

    void execute(graph::PassContext& ctx) override {
        const graph::TextureView* hdr = ctx.input("hdr");
        const graph::TextureView* chain = ctx.scratch("chain");
        if (!hdr || !chain || !ctx.output("dst")) return;
        const auto& p = ctx.params();
        const int levels = std::clamp(p.get_int("levels"), 1, chain->levels);
        const float threshold = p.get_float("threshold");
        const float knee = threshold * p.get_float("knee");
        const float radius = p.get_float("radius");
        const GLuint tex = chain->texture;
        auto texel_of = [&](int w, int h) {
            return glm::vec2(1.0f / float(std::max(w, 1)), 1.0f / float(std::max(h, 1)));
        };
        auto level_texel = [&](int level) {
            return texel_of(chain->desc.width >> level, chain->desc.height >> level);
        };
        auto read_level = [&](int level) {
            glTextureParameteri(tex, GL_TEXTURE_BASE_LEVEL, level);
            glTextureParameteri(tex, GL_TEXTURE_MAX_LEVEL, level);
        };

        // 1. The image, thresholded, into level 0; 2. each level from the one above.
        const GLuint dp = down_.id();
        glProgramUniform1f(dp, down_.uniform("u_threshold"), threshold);
        glProgramUniform1f(dp, down_.uniform("u_knee"), knee);
        for (int level = 0; level < levels; ++level) {
            ctx.target_level(*chain, level);
            if (level == 0) {
                const glm::vec2 t = texel_of(hdr->desc.width, hdr->desc.height);
                glProgramUniform2f(dp, down_.uniform("u_texel"), t.x, t.y);
                glProgramUniform1i(dp, down_.uniform("u_prefilter"), 1);
                down_.draw({{"u_src", hdr->texture, sampler_.id()}});
            } else {
                read_level(level - 1);
                const glm::vec2 t = level_texel(level - 1);
                glProgramUniform2f(dp, down_.uniform("u_texel"), t.x, t.y);
                glProgramUniform1i(dp, down_.uniform("u_prefilter"), 0);
                down_.draw({{"u_src", tex, sampler_.id()}});
            }
        }
        // 3. Each level's tent blur added onto the level above, smallest first.
        const GLuint upg = up_.id();
        glProgramUniform1f(upg, up_.uniform("u_radius"), radius);
        for (int level = levels - 1; level >= 1; --level) {
            ctx.target_level(*chain, level - 1);
            read_level(level);
            const glm::vec2 t = level_texel(level);
            glProgramUniform2f(upg, up_.uniform("u_texel"), t.x, t.y);
            up_.draw({{"u_src", tex, sampler_.id()}}, FullscreenBlend::Add);
        }
        // 4. Composite into the output at full size.
        read_level(0);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx.framebuffer());
        const graph::Extent vp = ctx.viewport();
        glViewport(0, 0, vp.width, vp.height);
        const GLuint cp = composite_.id();
        const glm::vec2 t = level_texel(0);
        glProgramUniform2f(cp, composite_.uniform("u_texel"), t.x, t.y);
        glProgramUniform1f(cp, composite_.uniform("u_radius"), radius);
        glProgramUniform1f(cp, composite_.uniform("u_threshold"), threshold);
        glProgramUniform1f(cp, composite_.uniform("u_knee"), knee);
        glProgramUniform1f(cp, composite_.uniform("u_intensity"), p.get_float("intensity"));
        glProgramUniform1f(cp, composite_.uniform("u_inv_levels"), 1.0f / float(levels));
        composite_.draw({{"u_hdr", hdr->texture}, {"u_chain", tex, sampler_.id()}});
        glTextureParameteri(tex, GL_TEXTURE_BASE_LEVEL, 0);
        glTextureParameteri(tex, GL_TEXTURE_MAX_LEVEL, 1000);
    }

    std::vector<std::filesystem::path> watched_files() const override {
        std::vector<std::filesystem::path> w = down_.watched();
        for (const auto* d : {&up_, &composite_})
            w.insert(w.end(), d->watched().begin(), d->watched().end());
        return w;
    }

private:
    FullscreenProgram down_, up_, composite_;
    gl::Sampler sampler_;
};

}  // namespace

graph::PassType declare_Bloom() {
    using namespace graph;
    PassType t;
    t.name = "Bloom";
    t.help =
        "Glow around bright light: the part above a soft threshold is blurred by a half-size mip "
        "chain (13-tap down, tent up) and a share of it moved into the blur (energy-conserving)";
    t.slots.push_back(
        sampled_input("hdr", SlotKind::Color, SampleReq::Single, true, "",
                      "linear HDR colour (MSAAResolve's or PBRForward's single-sample output)"));
    SlotDecl dst = color_output("dst", OutputInit::Overwrite, "the image with its bloom (RGBA16F)");
    dst.samples = SampleReq::Single;
    dst.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA16F;
        return d;
    };
    t.slots.push_back(std::move(dst));
    ScratchDecl chain;
    chain.name = "chain";
    chain.format = Format::RGBA16F;
    chain.relative_to = "hdr";
    chain.scale = 0.5;
    chain.mips = kMaxLevels;
    chain.help = "the blur's mip chain (half the image's size, up to 8 levels)";
    t.scratch.push_back(std::move(chain));
    t.params.push_back(
        param_float("threshold", 1.0f, 0.0, 1000.0,
                    "brightness (max channel, linear) above which light scatters; 0 = all light "
                    "(the pass is then a blur blend)"));
    t.params.push_back(param_float(
        "knee", 0.5f, 0.0, 1.0, "softness of the threshold, as a fraction of it (0 = a hard cut)"));
    t.params.push_back(param_float("intensity", 0.05f, 0.0, 1.0,
                                   "share of the scattered light moved into the glow (0 = off)"));
    t.params.push_back(
        param_int("levels", 6, 1, kMaxLevels,
                  "depth of the blur chain: each level doubles the glow's reach (capped by the "
                  "image size)"));
    t.params.push_back(param_float("radius", 1.0f, 0.25, 4.0,
                                   "spread of each level's tent filter, in that level's texels"));
    t.create = [] { return std::make_unique<BloomPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_Bloom() {
    return {bloom_program("downsample"), bloom_program("upsample"), bloom_program("composite")};
}

}  // namespace facet::passes
