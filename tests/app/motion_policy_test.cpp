// The viewer's moving-camera policy (app/motion_policy.h): when it lowers the resolution, by how
// much, how it adapts to the measured frame times, and that the Host renders the reduced plan
// and comes back to exactly the full frame.
#include <doctest/doctest.h>

#include "app/host.h"
#include "app/motion_policy.h"
#include "tests/app/app_test_support.h"

using namespace facet;
using app::MotionGovernor;
using app::MotionPolicy;
using app::MotionState;

namespace {

Camera at(float x) {
    Camera c;
    c.position = {x, 0.0f, 5.0f};
    return c;
}

}  // namespace

TEST_CASE("motion policy: a still camera always gets the full frame") {
    MotionGovernor g;
    for (int i = 0; i < 10; ++i) {
        const MotionState s = g.update(at(0.0f), 0.1 * i, 1000.0);
        CHECK_FALSE(s.reduced);
        CHECK(s.scale == 1.0f);
    }
}

TEST_CASE("motion policy: moving lowers the resolution to the target, resting restores it") {
    MotionPolicy p;
    p.target_ms = 66.0;
    MotionGovernor g(p);
    CHECK_FALSE(g.update(at(0.0f), 0.0, 0.0).reduced);     // first frame: nothing measured yet
    CHECK_FALSE(g.update(at(0.0f), 1.0, 1000.0).reduced);  // full frames of 1 s, still camera
    // The camera moves: 1000 ms × 0.25² = 62.5 ms is the first step under 66 ms.
    MotionState s = g.update(at(1.0f), 2.0, 1000.0);
    CHECK(s.reduced);
    CHECK(s.scale == 0.25f);
    // Still moving, the reduced frame took 70 ms: inside the dead band (26.4..99 ms), no change.
    s = g.update(at(2.0f), 2.1, 70.0);
    CHECK(s.scale == 0.25f);
    // Too slow (150 ms > 1.5 × 66): one step down; too fast (20 ms < 0.4 × 66): one step up.
    s = g.update(at(3.0f), 2.2, 150.0);
    CHECK(s.scale == 0.1875f);
    s = g.update(at(4.0f), 2.3, 20.0);
    CHECK(s.scale == 0.25f);
    s = g.update(at(5.0f), 2.4, 20.0);
    CHECK(s.scale == 0.375f);
    // The camera stops: reduced until 0.3 s after the last move, then the full frame.
    s = g.update(at(5.0f), 2.6, 40.0);
    CHECK(s.reduced);
    s = g.update(at(5.0f), 2.71, 40.0);
    CHECK_FALSE(s.reduced);
    CHECK(s.scale == 1.0f);
}

TEST_CASE("motion policy: never below min_scale, never for cheap frames, never when off") {
    MotionPolicy p;
    p.target_ms = 10.0;
    p.min_scale = 0.25f;
    MotionGovernor g(p);
    g.update(at(0.0f), 0.0, 5000.0);
    g.update(at(0.0f), 0.1, 5000.0);
    MotionState s = g.update(at(1.0f), 0.2, 5000.0);
    CHECK(s.scale == 0.25f);  // 5000 × 0.25² is still far over 10 ms: the floor holds
    for (int i = 0; i < 5; ++i)
        s = g.update(at(2.0f + float(i)), 0.3 + 0.1 * i, 900.0);
    CHECK(s.scale == 0.25f);

    MotionGovernor cheap;  // a 30 ms full frame is under the 66 ms target already
    cheap.update(at(0.0f), 0.0, 30.0);
    CHECK_FALSE(cheap.update(at(1.0f), 0.1, 30.0).reduced);

    MotionPolicy off;
    off.enabled = false;
    MotionGovernor g_off(off);
    g_off.update(at(0.0f), 0.0, 1000.0);
    CHECK_FALSE(g_off.update(at(1.0f), 0.1, 1000.0).reduced);
}

TEST_CASE("Host: a reduced motion state renders fewer pixels without the listed passes, then the "
          "exact full frame again") {
    test::GlErrorGuard guard;
    app::HostConfig c;
    c.pipeline.path = (test::source_root() / "pipelines" / "forward.json").string();
    c.screen = {48, 32};
    app::Host host(std::move(c));
    host.start_gpu();
    host.render_frame();
    const Image full = host.output_image();
    const std::size_t full_passes = host.plan().passes.size();

    REQUIRE(host.set_motion_state({true, 0.5f}, {"shadow"}));
    CHECK(host.render_screen() == graph::Extent{24, 16});
    CHECK(host.plan().find_pass("forward") >= 0);
    for (const auto& p : host.plan().passes)
        CHECK(p.name.rfind("shadow", 0) != 0);
    CHECK(host.plan().passes.size() < full_passes);
    host.render_frame();
    const Image moving = host.output_image();
    CHECK(moving.width == 24);
    CHECK(moving.height == 16);

    REQUIRE(host.set_motion_state({}));
    CHECK(host.render_screen() == graph::Extent{48, 32});
    CHECK(host.plan().passes.size() == full_passes);
    host.render_frame();
    const Image again = host.output_image();
    REQUIRE(again.u8.size() == full.u8.size());
    CHECK(again.u8 == full.u8);

    // A reduced plan that cannot compile (its output's only writer off) keeps the full state.
    CHECK_FALSE(host.set_motion_state({true, 0.5f}, {"tonemap"}));
    CHECK_FALSE(host.motion_state().reduced);
    CHECK_FALSE(host.errors().empty());
    CHECK(host.render_screen() == graph::Extent{48, 32});
}
