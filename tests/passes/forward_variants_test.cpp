// PBRForward's compile-time variants (passes/forward_variant.h). The IBL variant with 1, 2 and
// 8 shadow-casting lights compiles and renders on llvmpipe: a cube-map lookup in the same shader
// as a dynamically indexed shadow sampler array crashed LLVM 15's EarlyCSE, so the variants must
// name every sampler by a constant. And the variant keys ignore what a variant does not read.
#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>

#include "graph/compiler.h"
#include "graph/runtime/executor.h"
#include "passes/forward_variant.h"
#include "passes/registry.h"
#include "tests/passes/ibl_test_support.h"
#include "tests/passes/test_scene.h"

using namespace facet;

namespace {

// forward_ibl.json at test sizes on the plane and box under `lights` lights, one frame.
Image render_ibl(int lights, const std::string& filter) {
    std::vector<graph::Diagnostic> diags;
    auto desc =
        graph::load_pipeline(std::string(FACET_SOURCE_ROOT) + "/pipelines/forward_ibl.json", diags);
    REQUIRE(desc);
    const auto& registry = passes::builtin_registry();
    const std::vector<std::string> sets = {"environment.size=16",
                                           "prefilter.size=32",
                                           "prefilter.samples=16",
                                           "brdf_lut.size=16",
                                           "brdf_lut.samples=16",
                                           "shadow.resolution=128",
                                           "forward.shadow_filter=" + filter};
    for (const std::string& set : sets) {
        const auto d = graph::apply_set(*desc, registry, set);
        CHECK_MESSAGE(d.empty(), set);
    }
    std::vector<DirectionalLight> ls;
    for (int i = 0; i < lights; ++i)
        ls.push_back(light_from_angles(45.0f * float(i), 50.0f, 1.0f, glm::vec3(1.0f)));
    Scene scene = test::plane_and_box_scene(ls);
    graph::CompileOptions options;
    options.screen = {48, 32};
    options.repeat_sets = passes::builtin_registry().set_sizes(&scene);
    const auto result = graph::compile(*desc, registry, options);
    for (const auto& d : result.diagnostics)
        MESSAGE(d.message);
    REQUIRE(result.ok());
    const Camera cam = test::look_camera({2.0f, 6.0f, 4.0f}, {0.0f, 0.0f, 0.0f});
    auto frame = test::make_frame(std::move(scene), cam, options.screen);
    graph::Executor ex;
    ex.set_plan(*result.graph, &frame->scene);
    ex.execute(frame->frame);
    return ex.read_back(result.graph->output);
}

}  // namespace

TEST_CASE("forward variants: the IBL variant with 1, 2 and 8 shadowed lights renders") {
    test::GlErrorGuard guard;
    test::use_temp_cache("forward-variants");
    for (int lights : {1, 2, 8})
        for (const char* filter : {"hard", "pcf", "poisson"}) {
            if (lights != 8 && std::string(filter) != "pcf") continue;  // compiles are slow here
            INFO(lights << " lights, " << filter);
            const Image out = render_ibl(lights, filter);
            REQUIRE(out.f32.size() == std::size_t(48 * 32 * 4));
            int nonfinite = 0;
            for (float v : out.f32)
                nonfinite += !std::isfinite(v);
            CHECK(nonfinite == 0);
        }
}

TEST_CASE("forward variants: the key ignores an unused filter's kernel; groups name their loops") {
    passes::ForwardVariant a;
    a.map_lights = true;
    a.shadows = {passes::ShadowFilter::Pcf, 1, 16};
    passes::ForwardVariant b = a;
    b.shadows.poisson_samples = 32;  // not read by PCF
    CHECK(a.key() == b.key());
    b.shadows.radius = 2;
    CHECK(a.key() != b.key());
    passes::ForwardVariant none;
    none.plain_lights = true;  // no map: the filter is not read
    none.shadows = a.shadows;
    passes::ForwardVariant none_hard = none;
    none_hard.shadows = {passes::ShadowFilter::Hard, 0, 1};
    CHECK(none.key() == none_hard.key());
    passes::ForwardVariant cube = a;
    cube.cube_lights = true;
    CHECK(cube.key() != a.key());
    const gl::ProgramDesc d = passes::forward_program_desc(cube);
    auto has = [&](const char* define) {
        return std::find(d.defines.begin(), d.defines.end(), define) != d.defines.end();
    };
    CHECK(has("FACET_MAP_LIGHTS"));
    CHECK(has("FACET_CUBE_LIGHTS"));
    CHECK_FALSE(has("FACET_PLAIN_LIGHTS"));
    CHECK(has("FACET_SHADOW_FILTER 1"));
}
