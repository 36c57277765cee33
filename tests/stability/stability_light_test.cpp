// Degenerate light directions: exactly along world up (the shadow frustum's up vector must not
// be parallel to it) and from straight below. Finite output, and shadows where exact visibility
// puts them.
#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "tests/stability/stability_util.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::app::bench;

TEST_CASE("light straight down (parallel to world up): finite, shadows under the spheres") {
    test::GlErrorGuard guard;
    BenchScene bs = builtin_scene();
    bs.scene.lights = {bs.scene.lights[0]};
    bs.scene.lights[0].direction = {0.0f, -1.0f, 0.0f};
    Renderer r(bs.scene, bs.camera);
    const graph::Extent size{160, 90};
    CHECK(stability::all_finite(stability::render_default(r, size)));
    const auto m = stability::realtime_vs_exact(r, size);
    MESSAGE("straight down: mismatch " << m.percent << "%");
    CHECK(m.percent < 1.5);
    // The ground right under a sphere centre is shadowed in the exact mask (a sanity check of
    // the set-up, so the mismatch above compares real shadows).
    const auto ref = reference_visibility(r, size);
    int shadowed = 0;
    for (std::size_t i = 0; i < ref[0].pixel_count(); ++i)
        shadowed += metrics::lit(ref[0], i) ? 0 : 1;
    CHECK(shadowed > 200);
}

TEST_CASE("light from straight below: finite, the scene above the ground stays dark") {
    test::GlErrorGuard guard;
    BenchScene bs = builtin_scene();
    bs.scene.lights = {bs.scene.lights[0]};
    const graph::Extent size{160, 90};
    auto mean_green = [](const Image& img) {
        double sum = 0.0;
        for (std::size_t i = 0; i < img.pixel_count(); ++i)
            sum += img.f32[i * 4 + 1];
        return sum / double(img.pixel_count());
    };
    Renderer r(bs.scene, bs.camera);
    const double from_above = mean_green(stability::render_default(r, size));
    Scene below = bs.scene;
    below.lights[0].direction = {0.0f, 1.0f, 0.0f};  // travelling up
    r.set_scene(below);
    const Image hdr = stability::render_default(r, size);
    CHECK(stability::all_finite(hdr));
    // The upward-facing ground gets no direct light and the spheres' lit lower halves are
    // mostly hidden from a camera above: the image is far darker than with the light above.
    const double dark = mean_green(hdr);
    MESSAGE("mean green: light above " << from_above << ", from below " << dark);
    CHECK(dark < 0.2 * from_above);
    // Exact visibility: the (one-sided) plane blocks light from below; ShadowDepth culls its
    // back faces, so the shadow map lets light through it onto the spheres' lower halves. The
    // difference stays at the few pixels of those halves the camera sees.
    const auto m = stability::realtime_vs_exact(r, size);
    MESSAGE("from below: mismatch " << m.percent << "%");
    CHECK(m.percent < 5.0);
}
