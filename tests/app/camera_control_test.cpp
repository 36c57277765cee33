// The viewer's camera controller: pure math, no window.
#include <doctest/doctest.h>

#include "app/camera_control.h"
#include "app/scene_loader.h"

using namespace facet;
using namespace facet::app;

namespace {
Bounds unit_box() {
    Bounds b;
    b.extend(glm::vec3(-1.0f));
    b.extend(glm::vec3(1.0f));
    return b;
}
bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-4f) { return glm::length(a - b) < eps; }
}  // namespace

TEST_CASE("an untouched controller returns exactly the camera it was reset to") {
    const Camera start = orbit_camera(unit_box(), 25.0f, 20.0f, 2.6f);
    CameraController c;
    c.reset(start, unit_box());
    CHECK(c.camera().position == start.position);
    CHECK(c.camera().target == start.target);
    CHECK(c.camera().znear == start.znear);
    CHECK(c.camera().zfar == start.zfar);
    CHECK(c.yaw_deg() == doctest::Approx(25.0f).epsilon(1e-4));
    CHECK(c.pitch_deg() == doctest::Approx(20.0f).epsilon(1e-4));
    CHECK(c.distance() == doctest::Approx(2.6f * unit_box().radius()).epsilon(1e-4));
}

TEST_CASE("orbit: rotate keeps the distance to the target, zoom scales it, pan moves the target") {
    CameraController c;
    c.reset(orbit_camera(unit_box(), 0.0f, 0.0f, 3.0f), unit_box());
    const float d = c.distance();
    c.rotate(100.0f, 0.0f);  // 100 px → 30 degrees of yaw
    CHECK(c.yaw_deg() == doctest::Approx(-30.0f));
    CHECK(glm::length(c.camera().position - c.camera().target) == doctest::Approx(d));
    CHECK(near(c.camera().target, glm::vec3(0.0f)));
    c.rotate(0.0f, 1000.0f);  // pitch clamps short of the pole
    CHECK(c.pitch_deg() == doctest::Approx(89.0f));
    c.zoom(1.0f);
    CHECK(c.distance() == doctest::Approx(d * 0.9f));
    const glm::vec3 before = c.target();
    c.pan(10.0f, 0.0f, 100.0f);
    CHECK_FALSE(near(c.target(), before));
    CHECK(c.target().y == doctest::Approx(before.y).epsilon(1e-3));
    // Frame: back to the centre at the framing distance, from the current direction.
    c.frame(unit_box());
    CHECK(near(c.target(), glm::vec3(0.0f)));
    CHECK(c.distance() == doctest::Approx(kDefaultOrbitDistance * unit_box().radius()));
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
    CHECK(glm::dot(glm::normalize(moved), fwd) == doctest::Approx(1.0f));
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
            CHECK(a.azimuth_deg == doctest::Approx(az).epsilon(1e-3));
            CHECK(a.elevation_deg == doctest::Approx(el).epsilon(1e-3));
        }
}
