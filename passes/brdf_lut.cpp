// BRDFLut: the split-sum scale/bias table (A, B) with ∫ f·(n·l) dω = F0·A + B for the BRDF of
// shaders/common/brdf.glsl, as a persistent RG16F texture (x = n·v, y = roughness), once.
#include "core/gl/program_uniforms.h"
#include "passes/ibl_common.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

gl::ProgramDesc lut_program() {
    return {"BRDFLut/brdf_lut", {{GL_COMPUTE_SHADER, "ibl/brdf_lut.comp"}}, {}};
}

class BrdfLutPass final : public IblBakePass {
public:
    BrdfLutPass() : IblBakePass("lut", {}) {}

private:
    void prepare_programs(const graph::PrepareContext& ctx) override {
        const gl::ProgramDesc desc = lut_program();
        program_ = build_pass_program(ctx, desc, watched_);
        uniforms_ = gl::ProgramUniforms(program_.id(), desc.label);
        uniforms_.bind_units({{"u_out", kOutImageUnit}});
    }
    void bake(graph::PassContext& ctx, const graph::TextureView& out) override {
        const GLuint p = program_.id();
        glUseProgram(p);
        glProgramUniform1i(p, uniforms_.location("u_size"), out.desc.width);
        glProgramUniform1i(p, uniforms_.location("u_samples"), ctx.params().get_int("samples"));
        glBindImageTexture(kOutImageUnit, out.texture, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG16F);
        glDispatchCompute(GLuint((out.desc.width + 7) / 8), GLuint((out.desc.height + 7) / 8), 1);
        glMemoryBarrier(GL_ALL_BARRIER_BITS);
        glBindImageTexture(kOutImageUnit, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG16F);
        glUseProgram(0);
    }
    static constexpr GLuint kOutImageUnit = 0;
    gl::Program program_;
    gl::ProgramUniforms uniforms_;
};

}  // namespace

graph::PassType declare_BRDFLut() {
    using namespace graph;
    PassType t;
    t.name = "BRDFLut";
    t.help = "split-sum BRDF table (F0 scale, bias) over n·v × roughness, a persistent RG16F "
             "texture computed once and cached on disk";
    SlotDecl out = color_output("lut", OutputInit::Overwrite,
                                "rg16f size × size: x = n·v, y = perceptual roughness");
    out.persistent = true;
    out.samples = SampleReq::Single;
    out.default_desc = [](const ParamSet& p) {
        ResourceDesc d;
        d.format = Format::RG16F;
        d.size = SizeSpec{SizeSpec::Kind::Fixed, p.get_int("size"), p.get_int("size"), 1.0};
        return d;
    };
    t.slots.push_back(std::move(out));
    t.params.push_back(param_int("size", 128, 8, 1024, "table edge"));
    t.params.push_back(param_int("samples", 512, 16, 65536, "importance samples per texel"));
    t.params.push_back(param_no_cache());
    t.create = [] { return std::make_unique<BrdfLutPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_BRDFLut() {
    return {lut_program()};
}

}  // namespace facet::passes
