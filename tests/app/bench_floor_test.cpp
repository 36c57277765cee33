// facet bench's shading floor: the fullscreen floor pass draws without GL errors at 1× and 4×,
// records the driver's sample count and reports consistent statistics. No timing bound:
// timings are the bench's business, not a test's.
#include <doctest/doctest.h>

#include "bench/lib/bench_floor.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

TEST_CASE("bench floor: the fullscreen pass runs at 1x and 4x without GL errors") {
    test::GlErrorGuard guard;
    const auto small = app::bench::time_floor({64, 64}, 1, 1, 5);
    const auto large = app::bench::time_floor({256, 256}, 1, 1, 5);
    const auto msaa = app::bench::time_floor({64, 64}, 4, 1, 3);
    CHECK(small.samples == 1);
    CHECK(msaa.samples == 4);
    CHECK(small.median_ms > 0.0);
    CHECK(small.min_ms <= small.median_ms);
    CHECK(small.median_ms <= small.max_ms);
    CHECK(large.ns_per_pixel == doctest::Approx(large.median_ms * 1e6 / (256.0 * 256.0)));
}
