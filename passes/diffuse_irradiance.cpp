// DiffuseIrradiance: the environment's cosine-weighted irradiance (÷ π) as a small persistent
// cube, once per environment (or from the disk cache). PBRForward: diffuse = c_diff × this × AO.
#include "passes/ibl_bake.h"
#include "passes/ibl_common.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

class DiffuseIrradiancePass final : public IblBakePass {
public:
    DiffuseIrradiancePass() : IblBakePass("irradiance", {"environment"}) {}

private:
    void prepare_programs(const graph::PrepareContext& ctx) override {
        const gl::ProgramDesc desc = irradiance_program_desc();
        program_ = build_pass_program(ctx, desc, watched_);
        uniforms_ = bake_program_uniforms(program_, desc);
    }
    void bake(graph::PassContext& ctx, const graph::TextureView& out) override {
        const graph::TextureView* env = ctx.input("environment");
        if (!env || env->desc.layers != 6 || !env->cube) return;
        bake_irradiance(uniforms_, *env, out);
    }
    gl::Program program_;
    gl::ProgramUniforms uniforms_;
};

}  // namespace

graph::PassType declare_DiffuseIrradiance() {
    using namespace graph;
    PassType t;
    t.name = "DiffuseIrradiance";
    t.help = "cosine-convolved environment (irradiance / π) as a small persistent cube map, "
             "computed once and cached on disk";
    t.slots.push_back(environment_cube_input());
    t.slots.push_back(persistent_cube_output("irradiance",
                                             "irradiance / π cube: rgba16f, size × size × 6 layers",
                                             /*per_level=*/false));
    t.params.push_back(
        param_int("size", 32, 4, 256, "cube face edge (irradiance is smooth: 32 is plenty)"));
    t.params.push_back(param_no_cache());
    t.create = [] { return std::make_unique<DiffuseIrradiancePass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_DiffuseIrradiance() {
    return {irradiance_program_desc()};
}

}  // namespace facet::passes
