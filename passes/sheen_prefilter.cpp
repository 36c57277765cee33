// SheenPrefilter: the environment convolved with KHR_materials_sheen's Charlie lobe at `levels`
// sheen roughnesses (0, 1/(levels−1), …, 1), as the mip levels of a persistent cube, once
// per environment (or from the disk cache), the Khronos Sample Renderer's "Charlie" cube.
// PBRForward's sheen draws read it along the reflection at the sheen roughness, × the sheen's
// directional albedo E (the sheen table): the split-sum form of the sheen's environment term.
// The shipped IBL pipelines repeat it over "sheen_scene" (passes/sheen_sets.h): a scene without
// sheen does not bake it.
#include "passes/ibl_bake.h"
#include "passes/ibl_common.h"
#include "passes/pass_common.h"

namespace facet::passes {

graph::PassType declare_SheenPrefilter() {
    using namespace graph;
    PassType t;
    t.name = "SheenPrefilter";
    t.help = "Charlie-prefiltered environment for KHR_materials_sheen, one sheen roughness per "
             "level (a cube, one mip level each), importance-sampled once and cached on disk";
    t.slots.push_back(environment_cube_input());
    t.slots.push_back(persistent_cube_output(
        "prefiltered",
        "sheen radiance: rgba16f cube (6 layers), `levels` mip levels; level "
        "l (size >> l) at sheen roughness l/(levels−1)",
        /*per_level=*/true));
    // The Charlie lobe is broad (its narrowest useful level, roughness 1/(levels−1), already
    // spans tens of degrees): 64² a face is what it resolves.
    t.params.push_back(
        param_int("size", 64, 4, 1024, "cube face edge of mip level 0 (level l: size >> l)"));
    t.params.push_back(
        param_int("levels", 6, 2, 16, "sheen roughness levels (0 … 1, evenly spaced)"));
    t.params.push_back(
        param_int("samples", 256, 1, 65536,
                  "Charlie importance samples per texel (filtered importance sampling)"));
    t.params.push_back(param_no_cache());
    t.create = [] { return std::make_unique<CubePrefilterPass>(&charlie_prefilter_program_desc); };
    return t;
}

std::vector<gl::ProgramDesc> programs_SheenPrefilter() {
    return {charlie_prefilter_program_desc()};
}

}  // namespace facet::passes
