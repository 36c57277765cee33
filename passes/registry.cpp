// The list of built-in pass types. Adding a pass type: its source file (which defines
// `graph::PassType declare_<Name>()` and `std::vector<gl::ProgramDesc> programs_<Name>()`),
// its shaders, and one entry below.
#include "passes/registry.h"

#include "passes/light_block.h"
#include "passes/shadow_sets.h"
#include "passes/sheen_sets.h"
#include "passes/transmission_sets.h"

namespace facet::passes {

// One line per pass type (a new type adds one line here).
// clang-format off
#define FACET_PASS_LIST(X) \
    X(ShadowDepth) \
    X(PointShadowDepth) \
    X(PBRForward) \
    X(MSAAResolve) \
    X(Tonemap) \
    X(DebugView) \
    X(ReferenceShadow) \
    X(ShadowMask) \
    X(Downsample) \
    X(EnvironmentCubemap) \
    X(DiffuseIrradiance) \
    X(SpecularPrefilter) \
    X(SheenPrefilter) \
    X(BRDFLut) \
    X(Skybox) \
    X(PostGrade) \
    X(FXAA) \
    X(DepthNormal) \
    X(SSAO) \
    X(AOBlur) \
    X(ReferenceAO) \
    X(Bloom) \
    X(GenerateMips) \
    X(TAA) \
    X(GroundShadow)
// clang-format on

#define FACET_DECLARE(Name)                                                                        \
    graph::PassType declare_##Name();                                                              \
    std::vector<gl::ProgramDesc> programs_##Name();
FACET_PASS_LIST(FACET_DECLARE)
#undef FACET_DECLARE

const graph::PassRegistry& builtin_registry() {
    static const graph::PassRegistry registry = [] {
        graph::PassRegistry r;
        // Sets first: a scratch buffer sized by a set needs it registered (PassRegistry::add).
        for (auto& set : shadow_repeat_sets())
            r.add_set(std::move(set));
        r.add_set(transmission_repeat_set());
        r.add_set(sheen_repeat_set());
        r.add_set(light_records_set());
#define FACET_ADD(Name) r.add(declare_##Name());
        FACET_PASS_LIST(FACET_ADD)
#undef FACET_ADD
        return r;
    }();
    return registry;
}

std::vector<PassProgram> builtin_programs() {
    std::vector<PassProgram> all;
#define FACET_PROGRAMS(Name)                                                                       \
    for (auto& desc : programs_##Name())                                                           \
        all.push_back({#Name, std::move(desc)});
    FACET_PASS_LIST(FACET_PROGRAMS)
#undef FACET_PROGRAMS
    all.push_back({"(bench)", shading_floor_program()});
    return all;
}

gl::ProgramDesc shading_floor_program() {
    return {
        "bench/floor",
        {{GL_VERTEX_SHADER, "common/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "bench/floor.frag"}},
        {}};
}

}  // namespace facet::passes
