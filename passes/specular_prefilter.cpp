// SpecularPrefilter: the environment convolved with the GGX lobe at `levels` roughnesses
// (0, 1/(levels−1), …, 1) as the mip levels of a persistent cube, once per environment
// (or from the disk cache). PBRForward reads it at the surface's roughness, mixing two levels.
#include "passes/ibl_bake.h"
#include "passes/ibl_common.h"
#include "passes/pass_common.h"

namespace facet::passes {

// Chosen from the convergence series (`facet bench` → docs/bench/ibl_prefilter.csv, charted in
// ibl_prefilter.png; tests/passes/ibl_prefilter_test.cpp checks it): the smallest N whose
// worst-level relative RMS error against 4096 samples is below 1 % on both an HDR and the
// procedural sky, whose small sun is the harder case (at 128² × 6 levels: 512 → 0.29 % / 0.64 %,
// 256 → 0.74 % / 1.39 %).
inline constexpr int kDefaultPrefilterSamples = 512;

graph::PassType declare_SpecularPrefilter() {
    using namespace graph;
    PassType t;
    t.name = "SpecularPrefilter";
    t.help = "GGX-prefiltered environment, one roughness per mip level of a cube, "
             "importance-sampled once and cached on disk";
    t.slots.push_back(environment_cube_input());
    t.slots.push_back(
        persistent_cube_output("prefiltered",
                               "prefiltered radiance: rgba16f cube (6 layers), `levels` mip "
                               "levels; level l (size >> l) at roughness l/(levels−1)",
                               /*per_level=*/true));
    t.params.push_back(
        param_int("size", 128, 4, 1024, "cube face edge of mip level 0 (level l: size >> l)"));
    t.params.push_back(param_int("levels", 6, 2, 16, "roughness levels (0 … 1, evenly spaced)"));
    t.params.push_back(
        param_int("samples", kDefaultPrefilterSamples, 1, 65536,
                  "GGX importance samples per texel (filtered importance sampling)"));
    t.params.push_back(param_no_cache());
    t.create = [] { return std::make_unique<CubePrefilterPass>(&prefilter_program_desc); };
    return t;
}

std::vector<gl::ProgramDesc> programs_SpecularPrefilter() {
    return {prefilter_program_desc()};
}

}  // namespace facet::passes
