// The scenes of the bench's scaling series render through the default pipeline: no shadow-casting
// light at all (no ShadowDepth pass, an empty shadow array), eight of them, and the sphere grid of
// the triangle series. Small sizes: CI runs it.
#include <doctest/doctest.h>

#include "tests/stability/stability_util.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::app::bench;

namespace {
double mean_red(const Image& img) {
    double s = 0.0;
    for (std::size_t p = 0; p < img.pixel_count(); ++p)
        s += img.f32[p * std::size_t(img.channels)];
    return s / double(img.pixel_count());
}
}  // namespace

TEST_CASE("bench scaling scenes: 0 and 8 shadow-casting lights, the triangle grid") {
    test::GlErrorGuard guard;
    BenchScene bs = builtin_scene();
    Renderer r(bs.scene, bs.camera);
    const auto desc = point_desc(default_point());
    const graph::Extent size{96, 54};
    double lit0 = 0.0, lit8 = 0.0;
    for (int n : {0, 8}) {
        CAPTURE(n);
        r.set_scene(lights_scene(n));
        CHECK(r.scene().shadow_light_count() == n);
        r.use(desc, size);
        r.render();
        const Image hdr = r.read("hdr");
        CHECK(stability::all_finite(hdr));
        (n == 0 ? lit0 : lit8) = mean_red(hdr);
    }
    // Without lights only the ambient term is left; eight lights of 1/2 lux each add direct light.
    CHECK(lit8 > lit0);

    const Scene grid = triangles_scene(10000);
    CHECK(grid.triangle_count() >= 8000);
    CHECK(grid.triangle_count() <= 12500);
    r.camera() = grid.cameras.front();
    r.set_scene(grid);
    r.use(desc, size);
    r.render();
    CHECK(stability::all_finite(r.read("hdr")));
}
