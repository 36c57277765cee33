// Shadow maps at the extremes: 64² and 8192² render without error; the error against exact
// visibility falls from the coarse map to the fine one.
#include <doctest/doctest.h>

#include "tests/stability/stability_util.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::app::bench;

TEST_CASE("shadow resolution 64² and 8192²: no crash, finite frames, error falls with resolution") {
    test::GlErrorGuard guard;
    BenchScene bs = builtin_scene();
    Renderer r(bs.scene, bs.camera);
    const graph::Extent size{160, 90};
    const auto ref = reference_visibility(r, size);
    double last = 1e9;
    for (int res : {64, 8192}) {
        CAPTURE(res);
        SweepPoint p{res, "pcf3", 1};
        r.use(point_desc(p), size);
        r.render();
        CHECK(stability::all_finite(r.read("hdr")));
        const auto m = mask_mismatch(r, p, size, ref);
        MESSAGE(res << "²: mismatch " << m.percent << "%");
        CHECK(m.percent < last);
        last = m.percent;
    }
    CHECK(last < 1.5);
}
