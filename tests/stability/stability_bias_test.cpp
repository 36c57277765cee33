// Shadow acne and peter-panning against light elevation (bench/lib/bench_stability.h's set-up: a
// thin wall on a plane, the light from +x): at the default bias a lit plane has no self-shadowed
// pixel for elevations ≥ 5°, and the lit gap beside the contact edge stays within 2 shadow texels.
// Without any bias the plane is covered in acne: the measurement can see it.
#include <doctest/doctest.h>

#include "bench/lib/bench_stability.h"
#include "tests/support/gl_fixture.h"

using namespace facet::app::bench;

TEST_CASE("bias: the default has no acne at elevations ≥ 5° and leaks ≤ 2 texels") {
    facet::test::GlErrorGuard guard;
    for (float e : {5.0f, 10.0f, 20.0f, 45.0f, 70.0f, 89.0f}) {
        CAPTURE(e);
        const AcneLeak a = measure_acne_leak(e, default_bias(), 160, 1024);
        MESSAGE("elevation " << e << "°: acne " << a.acne_pixels << "/" << a.patch_pixels
                             << ", leak " << a.leak_texels << " texels (texel " << a.texel_world
                             << ")");
        REQUIRE(a.patch_pixels > 160 * 160 * 9 / 10);
        CHECK(a.acne_pixels == 0);
        CHECK(a.leak_texels <= 2.0);
    }
}

TEST_CASE("bias: a large bias leaks light under the wall; the measurement sees it") {
    facet::test::GlErrorGuard guard;
    const AcneLeak a = measure_acne_leak(30.0f, {"large", 4.0f, 4.0f, 4.0f}, 160, 1024);
    MESSAGE("large bias at 30°: leak " << a.leak_texels << " texels");
    CHECK(a.leak_texels > 2.0);
}

TEST_CASE("bias: with no bias at all a lit plane shows acne") {
    facet::test::GlErrorGuard guard;
    const AcneLeak a = measure_acne_leak(30.0f, {"none", 0.0f, 0.0f, 0.0f}, 128, 1024);
    MESSAGE("no bias at 30°: acne " << a.acne_fraction * 100.0 << "%");
    CHECK(a.acne_fraction > 0.05);
}
