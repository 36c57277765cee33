// The viewer's camera controller: pure math, no window.
#include <doctest/doctest.h>

#include "app/camera_control.h"
#include "app/scene_loader.h"
#include "tests/support/tolerance.h"

using namespace facet;
using namespace facet::app;

namespace {
Bounds unit_box() {
    Bounds b;
    b.extend(glm::vec3(-1.0f));
    b.extend(glm::vec3(1.0f));
    return b;
}
bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-4f) {
    return glm::length(a - b) < eps;
}
}  // namespace

TEST_CASE("an untouched controller returns exactly the camera it was reset to") {
    const Camera start = orbit_camera(unit_box(), 25.0f, 20.0f, 2.6f);
    CameraController c;
    c.reset(start, unit_box());
    CHECK(c.camera().position == start.position);
    CHECK(c.camera().target == start.target);
    CHECK(c.camera().znear == start.znear);
    CHECK(c.camera().zfar == start.zfar);
    // Angles recovered from the float position by atan2: float precision is ~1e-5°; 1e-4°
    // absolute (was epsilon(1e-4): 26e-4° and 21e-4°). The distance: float rounding.
    CHECK_ABS(c.yaw_deg(), 25.0, 1e-4);
    CHECK_ABS(c.pitch_deg(), 20.0, 1e-4);
    CHECK_REL(c.distance(), 2.6f * unit_box().radius(), 1e-6);
}

TEST_CASE("orbit: rotate keeps the distance to the target, zoom scales it, pan moves the target") {
    CameraController c;
    c.reset(orbit_camera(unit_box(), 0.0f, 0.0f, 3.0f), unit_box());
    const float d = c.distance();
    c.rotate(100.0f, 0.0f);  // 100 px → 30 degrees of yaw
    CHECK_ABS(c.yaw_deg(), -30.0, 1e-4);
    CHECK_REL(glm::length(c.camera().position - c.camera().target), d, 1e-6);
    CHECK(near(c.camera().target, glm::vec3(0.0f)));
    c.rotate(0.0f, 1000.0f);  // pitch clamps short of the pole
    CHECK_ABS(c.pitch_deg(), 89.0, 1e-4);
    c.zoom(1.0f);
    CHECK_REL(c.distance(), d * 0.9f, 1e-6);
    const glm::vec3 before = c.target();
    c.pan(10.0f, 0.0f, 100.0f);
    CHECK_FALSE(near(c.target(), before));
    // A horizontal pan at pitch 89° leaves y alone up to float rounding of the target (~2):
    // 1e-5 absolute (was epsilon(1e-3), ~1e-3 absolute).
    CHECK_ABS(c.target().y, before.y, 1e-5);
    // Frame: back to the centre at the framing distance, from the current direction.
    c.frame(unit_box());
    CHECK(near(c.target(), glm::vec3(0.0f)));
    CHECK_REL(c.distance(), kDefaultOrbitDistance * unit_box().radius(), 1e-6);
    // The camera's near/far still hold the scene.
    const float dist_to_center = glm::length(c.camera().position);
    CHECK(c.camera().znear < dist_to_center - unit_box().radius());
    CHECK(c.camera().zfar > dist_to_center + unit_box().radius());
}

TEST_CASE("fly: W moves along the view direction, mouse look turns, position-centred") {
    CameraController c;
    c.reset(orbit_camera(unit_box(), 0.0f, 0.0f, 3.0f), unit_box());
    c.set_mode(CameraController::Mode::Fly);
    const glm::vec3 p0 = c.camera().position;
    const glm::vec3 fwd = c.camera().forward();
    c.fly({0, 0, 1}, 1.0f, 0.0f, 0.0f);
    const glm::vec3 moved = c.camera().position - p0;
    CHECK(glm::length(moved) > 0.0f);
    // cos of the angle between the move and the view direction: 1 − 1e-6 is 0.08°.
    CHECK_ABS(glm::dot(glm::normalize(moved), fwd), 1.0, 1e-6);
    const glm::vec3 p1 = c.camera().position;
    c.fly({}, 0.0f, 50.0f, 0.0f);  // look right: the position stays
    CHECK(near(c.camera().position, p1));
    CHECK(c.camera().forward().x > 0.1f);  // looking from +Z towards -Z, right is +X
    // Back to orbit: orbit about the point ahead.
    c.set_mode(CameraController::Mode::Orbit);
    CHECK(near(c.camera().position, p1));
}

TEST_CASE("light angles round-trip through light_from_angles") {
    for (float az : {-135.0f, -40.0f, 0.0f, 65.0f, 170.0f})
        for (float el : {-30.0f, 10.0f, 50.0f, 85.0f}) {
            const auto a = angles_of(light_from_angles(az, el, 1.0f));
            // Round trip through a float direction: ~1e-5°, even at 85° elevation where the
            // azimuth comes from components of 0.09. 1e-3° absolute (was epsilon(1e-3):
            // up to 0.17° at 170°).
            CHECK_ABS(a.azimuth_deg, az, 1e-3);
            CHECK_ABS(a.elevation_deg, el, 1e-3);
        }
}
