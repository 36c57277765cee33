// Downsample: box reconstruction of a supersampled image, the mean of each factor × factor
// block (the reference render: 4 × 4 = 16 samples per pixel). The output is sized by the file
// (usually "screen"); the source should be factor times larger in each direction.
#include "passes/fullscreen_draw.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

gl::ProgramDesc box_program() {
    return {
        "Downsample/box",
        {{GL_VERTEX_SHADER, "common/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "downsample/box.frag"}},
        {}};
}

class DownsamplePass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override { draw_.build(ctx, box_program()); }

    void execute(graph::PassContext& ctx) override {
        const graph::TextureView* src = ctx.input("src");
        if (!src || !ctx.output("dst")) return;
        glProgramUniform1i(draw_.id(), draw_.uniform("u_factor"), ctx.params().get_int("factor"));
        draw_.draw({{"u_src", src->texture}});
    }

    std::vector<std::filesystem::path> watched_files() const override { return draw_.watched(); }

private:
    FullscreenProgram draw_;
};

}  // namespace

graph::PassType declare_Downsample() {
    using namespace graph;
    PassType t;
    t.name = "Downsample";
    t.help = "Box filter: each output pixel is the mean of a factor × factor block of the source "
             "(supersampling reconstruction)";
    t.slots.push_back(sampled_input("src", SlotKind::Color, SampleReq::Single, true, "",
                                    "the supersampled image (factor × the output size)"));
    SlotDecl dst = color_output("dst", OutputInit::Overwrite, "the mean of each block (RGBA16F)");
    dst.samples = SampleReq::Single;
    dst.desc_overridable = true;  // the file sizes it (e.g. {"scale": 4} for supersampling)
    dst.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA16F;
        return d;
    };
    t.slots.push_back(std::move(dst));
    t.params.push_back(
        param_int("factor", 4, 1, 16, "block edge in source pixels (4: 16 samples per pixel)"));
    t.create = [] { return std::make_unique<DownsamplePass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_Downsample() {
    return {box_program()};
}

}  // namespace facet::passes
