// Cascaded shadow maps on the model on a large ground (bench/lib/bench_shadow_fit.h), rendered and
// shaded end to end (ShadowDepth per cascade, PBRForward / ShadowMask picking the cascade by view
// depth), measured as the shadow-mask mismatch against exact visibility (Embree). With
// shadow_distance 0 (the camera's far plane, 30 units) one map covers far more than the model;
// three cascades give the model's slice its own finer map.
#include <doctest/doctest.h>

#include "bench/lib/bench_light_kinds.h"
#include "bench/lib/bench_measure.h"
#include "bench/lib/bench_shadow_fit.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::app::bench;

TEST_CASE("shadow cascades, model on a large ground: 3 cascades match the exact shadows better "
          "than 1, every cascade shades") {
    test::GlErrorGuard guard;
    const graph::Extent size{320, 180};
    const int res = 1024;
    FitCase one{50.0f, "view", 0.0f, 1, 0.75f};
    FitCase three = one;
    three.cascades = 3;
    // λ = 1 with 2 cascades: the split falls at 0.1·(30/0.1)^½ = 1.7 units, nearer than the
    // model (6.6 units away): every shadow in the image comes from cascade 1.
    FitCase far_only = one;
    far_only.cascades = 2;
    far_only.cascade_lambda = 1.0f;
    const FitResult small = measure_fit({1.0f, "scene", 0.0f}, size, res);
    const FitResult r1 = measure_fit(one, size, res);
    const FitResult r3 = measure_fit(three, size, res);
    const FitResult rf = measure_fit(far_only, size, res);
    MESSAGE("mismatch at " << res << "^2: small scene " << small.mismatch_pct
                           << "%; large ground, 1 cascade " << r1.mismatch_pct << "% (texel "
                           << r1.texel_world << "), 3 cascades " << r3.mismatch_pct << "% (texel "
                           << r3.texel_world << "), 2 cascades split before the model "
                           << rf.mismatch_pct << "%");
    CHECK(r3.texel_world < r1.texel_world);
    CHECK(r3.mismatch_pct < 0.75 * r1.mismatch_pct);
    // The later cascades shade too (a cascade that read the wrong layer or matrix would leave
    // the model's shadows lit or misplaced: tens of % of the mask).
    CHECK(rf.mismatch_pct < r1.mismatch_pct);
    CHECK(r3.mismatch_pct <= 2.0 * small.mismatch_pct);
}

TEST_CASE("shadow kinds: a spot and a point light's shadow masks match exact visibility towards "
          "their position") {
    // bench/lib/bench_light_kinds.h: the built-in scene lit by one light of each kind, the default
    // maps against ReferenceShadow's rays towards the light's position (spot, point) or along
    // its direction. Recorded at 640x360 (docs/bench/shadow_kinds.csv): directional 0.045 %,
    // spot 0.055 %, point 0.18 % (512² faces) and 0.039 % (2048²).
    test::GlErrorGuard guard;
    const graph::Extent size{320, 180};
    const KindResult dir = measure_light_kind("directional", size);
    const KindResult spot = measure_light_kind("spot", size);
    const KindResult point = measure_light_kind("point", size, 512);
    const KindResult fine = measure_light_kind("point", size, 2048);
    MESSAGE("mismatch: directional " << dir.mismatch_pct << "%, spot " << spot.mismatch_pct
                                     << "%, point 512 " << point.mismatch_pct << "%, point 2048 "
                                     << fine.mismatch_pct << "%");
    // A mask without the light's map (unshadowed) is off by the whole shadow: ~5 % here.
    CHECK(dir.mismatch_pct < 0.3);
    CHECK(spot.mismatch_pct < 0.3);
    CHECK(point.mismatch_pct < 0.6);
    CHECK(fine.mismatch_pct < point.mismatch_pct);
}
