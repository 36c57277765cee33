// The default view of a model without a camera (core/scene/framing.h): the instance boxes,
// projected with the real aspect and fov, touch the 7.5 % margin on at least one axis and never
// leave it, for long, flat and cubic models at 16:9 and 1:1.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/scene/framing.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

// One box mesh (its local bounds are all framing reads) under a transform per instance.
Scene box_scene(glm::vec3 size, const std::vector<glm::mat4>& transforms = {glm::mat4(1.0f)}) {
    Scene s;
    MeshData m;
    m.local_bounds.extend(-size * 0.5f);
    m.local_bounds.extend(size * 0.5f);
    s.meshes.push_back(m);
    for (const auto& t : transforms)
        s.instances.push_back({0, t, ""});
    s.update_bounds();
    return s;
}

struct Extent {
    float max_x = 0, max_y = 0;  // largest |NDC| reached
    float min_depth = 1e30f;     // nearest point in front of the eye (view space)
    bool inside_depth = true;    // every point between the near and far planes
};

Extent projected(const Camera& cam, const std::vector<glm::vec3>& points, float aspect) {
    const glm::mat4 vp = cam.projection(aspect) * cam.view();
    Extent e;
    for (const auto& p : points) {
        const glm::vec4 c = vp * glm::vec4(p, 1.0f);
        e.max_x = std::max(e.max_x, std::abs(c.x / c.w));
        e.max_y = std::max(e.max_y, std::abs(c.y / c.w));
        const float depth = -(cam.view() * glm::vec4(p, 1.0f)).z;
        e.min_depth = std::min(e.min_depth, depth);
        e.inside_depth = e.inside_depth && depth >= cam.znear && depth <= cam.zfar;
    }
    return e;
}

// The fit's promise: inside `fill` (0.85) of the half-size on both axes, exactly on one.
void check_fit(const Scene& s, float aspect) {
    const double fill = FramingOptions{}.fill;
    REQUIRE_ABS(fill, 0.85, 1e-7);
    const Camera cam = framing_camera(s, aspect);
    const Extent e = projected(cam, framing_points(s), aspect);
    CAPTURE(aspect);
    CAPTURE(e.max_x);
    CAPTURE(e.max_y);
    CHECK(e.max_x <= fill + 1e-5);
    CHECK(e.max_y <= fill + 1e-5);
    CHECK_ABS(std::max(e.max_x, e.max_y), fill, 1e-5);
    CHECK(e.min_depth > 0.0f);
    CHECK(e.inside_depth);
}

}  // namespace

TEST_CASE("framing: long, flat and cubic boxes fill the image to the margin at 16:9 and 1:1") {
    const Scene rod = box_scene({10.0f, 0.2f, 0.2f});    // a long thin box along X
    const Scene plate = box_scene({4.0f, 0.05f, 3.0f});  // a flat plate lying on the ground
    const Scene tower = box_scene({0.3f, 6.0f, 0.3f});   // a tall thin one
    const Scene cube = box_scene({1.0f, 1.0f, 1.0f});
    for (float aspect : {16.0f / 9.0f, 1.0f}) {
        check_fit(rod, aspect);
        check_fit(plate, aspect);
        check_fit(tower, aspect);
        check_fit(cube, aspect);
    }
    // The old default (the bounding sphere from the front) left the rod a sliver: at 16:9 it
    // spanned under half the width (0.476 of the half-width each side) and under 5 % of the
    // height; the fit spans 85 % of the width.
    const Camera old = orbit_camera(rod.bounds, 0.0f, 10.0f, 1.1f / std::sin(glm::radians(22.5f)));
    const Extent before = projected(old, framing_points(rod), 16.0f / 9.0f);
    CHECK(before.max_x < 0.5f);
    CHECK(before.max_y < 0.05f);
    CHECK_ABS(projected(framing_camera(rod, 16.0f / 9.0f), framing_points(rod), 16.0f / 9.0f).max_x,
              0.85, 1e-5);
}

TEST_CASE("framing: the view comes from yaw 30, pitch 20; flat models are seen from higher up") {
    const Scene cube = box_scene({1.0f, 1.0f, 1.0f});
    const Camera c = framing_camera(cube, 1.0f);
    const glm::vec3 back = -c.forward();
    CHECK_ABS(glm::degrees(std::asin(back.y)), 20.0, 1e-3);
    CHECK_ABS(glm::degrees(std::atan2(back.x, back.z)), 30.0, 1e-3);
    CHECK(framing_pitch(cube.bounds) == 20.0f);
    // Height / footprint: 0.35 and over keeps 20°, a sheet of paper gets 45°, halfway 32.5°.
    CHECK_ABS(framing_pitch(box_scene({1.0f, 0.35f, 1.0f}).bounds), 20.0, 1e-4);
    CHECK_ABS(framing_pitch(box_scene({4.0f, 0.0f, 3.0f}).bounds), 45.0, 1e-5);
    CHECK_ABS(framing_pitch(box_scene({2.0f, 0.35f, 1.0f}).bounds), 32.5, 1e-4);
    const Camera plate = framing_camera(box_scene({4.0f, 0.05f, 3.0f}), 1.0f);
    CHECK(glm::degrees(std::asin(-plate.forward().y)) > 40.0f);
    // Given angles win (what --orbit YAW,PITCH asks for).
    FramingOptions o;
    o.yaw_deg = -90.0f;
    o.pitch_deg = 5.0f;
    const Camera side = framing_camera(cube, 1.0f, o);
    CHECK_ABS(glm::degrees(std::asin(-side.forward().y)), 5.0, 1e-3);
    CHECK_ABS(glm::degrees(std::atan2(-side.forward().x, -side.forward().z)), -90.0, 1e-3);
}

TEST_CASE("framing: instance boxes, not the scene's box; a lopsided model is re-aimed") {
    // Two cubes far apart on a diagonal: the scene's box is a big empty cube, the instance boxes
    // are two small ones. Their corners touch the margin; the scene box's corners need not fit.
    const Scene pair = box_scene({1, 1, 1}, {glm::translate(glm::mat4(1.0f), glm::vec3(-4, 0, 4)),
                                             glm::translate(glm::mat4(1.0f), glm::vec3(4, 0, -4))});
    CHECK(framing_points(pair).size() == 16);
    check_fit(pair, 16.0f / 9.0f);
    // A rotated long box: its instance box is rotated with it (transform_bounds), the fit holds.
    const Scene tilted = box_scene(
        {8, 0.3f, 0.3f}, {glm::rotate(glm::mat4(1.0f), glm::radians(35.0f), glm::vec3(0, 1, 0))});
    check_fit(tilted, 16.0f / 9.0f);
    // An L: a long bar with a tall post at one end. Aimed at the box centre the post's side
    // would hit the margin while the other side stays empty; re-aimed, both sides reach
    // about the same distance from the centre.
    const Scene ell =
        box_scene({1, 1, 1}, {glm::scale(glm::mat4(1.0f), glm::vec3(6, 0.5f, 0.5f)),
                              glm::translate(glm::mat4(1.0f), glm::vec3(3, 2.5f, 0)) *
                                  glm::scale(glm::mat4(1.0f), glm::vec3(0.5f, 5, 0.5f))});
    check_fit(ell, 1.0f);
    const Camera cam = framing_camera(ell, 1.0f);
    const glm::mat4 vp = cam.projection(1.0f) * cam.view();
    float lo = 1e9f, hi = -1e9f;
    for (const auto& p : framing_points(ell)) {
        const glm::vec4 c = vp * glm::vec4(p, 1.0f);
        lo = std::min(lo, c.y / c.w);
        hi = std::max(hi, c.y / c.w);
    }
    CHECK_ABS(lo + hi, 0.0, 0.02);
}

TEST_CASE("framing: degenerate input gives a finite view") {
    const Camera none = frame_points({}, 16.0f / 9.0f);
    CHECK(std::isfinite(none.position.x));
    CHECK(none.znear > 0.0f);
    CHECK(none.zfar > none.znear);
    const Camera point = frame_points({glm::vec3(2, 3, 4)}, 1.0f);
    // A unit box about the point, re-aimed a little for perspective.
    CHECK(glm::length(point.target - glm::vec3(2, 3, 4)) < 0.5f);
    CHECK(glm::length(point.position - point.target) > 0.5f);
    const Camera bad_aspect = frame_points({glm::vec3(0), glm::vec3(1)}, 0.0f);
    CHECK(std::isfinite(bad_aspect.position.z));
}
