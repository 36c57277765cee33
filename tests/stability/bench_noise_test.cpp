// The bench's timing-noise estimate from twins (bench_front.h) on hand-made points.
#include <doctest/doctest.h>

#include "bench/lib/bench_front.h"
#include "tests/support/tolerance.h"

using namespace facet::app::bench;

TEST_CASE("bench: twin noise is the relative difference of rows that render the same frame") {
    // 512 pcf3 at 2x and 4x (both 4 samples): 100 vs 110 ms; 2048 hard: 202 vs 200 ms. The 1x
    // row shares settings but not samples, so it is no twin.
    const std::vector<ScenePoint> pts = {
        {{512, "pcf3", 2}, 4, 100.0, 0.01, 0.1},  {{512, "pcf3", 4}, 4, 110.0, 0.01, 0.1},
        {{512, "pcf3", 1}, 1, 50.0, 0.02, 0.1},   {{2048, "hard", 2}, 4, 202.0, 0.01, 0.1},
        {{2048, "hard", 4}, 4, 200.0, 0.01, 0.1},
    };
    const TwinNoise n = twin_noise(pts);
    CHECK(n.pairs == 2);
    CHECK_REL(n.max_pct, 10.0, 1e-12);  // |110 - 100| / 100, in double
    CHECK_REL(n.median_pct, 0.5 * (10.0 + 1.0), 1e-12);
    CHECK(n.max_pair == "512 pcf3 2x / 4x");
    CHECK(twin_noise_text(n, "x").find("the 2 pairs of rows that render the same frame (x) "
                                       "differ by a median 5.5 % and at most 10.0 %") == 0);
    CHECK(twin_noise({pts[2]}).pairs == 0);
    CHECK(twin_noise_text(twin_noise({}), "x").empty());
}
