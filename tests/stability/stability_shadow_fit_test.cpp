// The model on a large ground (app/bench_shadow_fit.h): the built-in spheres on a ground 50×
// the built-in one. A shadow map fitted to the whole scene gives the spheres a few texels; one
// fitted to the view (ShadowDepth fit=view) brings the shadow-mask mismatch against exact
// visibility back to within 2× of the built-in scene's (issue 15's done-when).
#include <doctest/doctest.h>

#include "app/bench_shadow_fit.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::app::bench;

TEST_CASE("shadow fit, model on a large ground: the view fit is within 2x of the small scene, the scene fit is not") {
    test::GlErrorGuard guard;
    const graph::Extent size{320, 180};
    const FitResult small = measure_fit({1.0f, "scene", 0.0f}, size, 2048);
    const FitResult large_scene = measure_fit({50.0f, "scene", 0.0f}, size, 2048);
    const FitResult large_view = measure_fit({50.0f, "view", 10.0f}, size, 2048);
    MESSAGE("mismatch: small " << small.mismatch_pct << "%, large ground fit scene " << large_scene.mismatch_pct
                               << "%, fit view (distance 10) " << large_view.mismatch_pct << "%");
    // The maps' texels: the large ground's whole-scene map is 50× coarser; the view fit's is
    // within 1.5× of the small scene's (shadow_fit_test.cpp checks the fit itself).
    CHECK(large_scene.texel_world > 40.0 * small.texel_world);
    CHECK(large_view.texel_world < 1.5 * small.texel_world);
    // Recorded at 640x360 (docs/bench/shadow_fit.csv): 0.12 %, 3.72 %, 0.16 %.
    CHECK(small.mismatch_pct > 0.0);
    CHECK(small.mismatch_pct < 0.3);
    CHECK(large_scene.mismatch_pct > 10.0 * small.mismatch_pct);
    CHECK(large_view.mismatch_pct <= 2.0 * small.mismatch_pct);
}
