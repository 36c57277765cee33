// ShadowDepth + PBRForward on a plane and a box: the shadow is where geometry says, as dark as
// the ambient term alone; without the shadow pass it is gone; two lights cast two shadows; no
// acne and no peter-panning on the lit plane for light elevations from 10° to 89°.
#include <cmath>

#include <doctest/doctest.h>

#include "tests/passes/test_scene.h"
#include "tests/support/brdf_reference.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
namespace ref = facet::passes::reference;

namespace {

constexpr float kAmbient = 0.03f;
const glm::vec3 kGroundColor(0.7f);
constexpr float kGroundRoughness = 0.8f;

// Slab test: does the ray (origin, dir) hit the box [lo, hi] at t > 0?
bool hits_box(glm::vec3 o, glm::vec3 d, glm::vec3 lo, glm::vec3 hi) {
    float t0 = 0.0f, t1 = std::numeric_limits<float>::max();
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-12f) {
            if (o[a] < lo[a] || o[a] > hi[a]) return false;
            continue;
        }
        float ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

const glm::vec3 kBoxLo(-0.5f, 0.0f, -0.5f), kBoxHi(0.5f, 1.0f, 0.5f);

// The box's shadow at ground point p: 1 inside (by a margin), 0 outside (by a margin), -1 unsure.
int box_shadow(glm::vec3 p, glm::vec3 light_dir, float margin) {
    const glm::vec3 to_light = -glm::normalize(light_dir);
    if (hits_box(p, to_light, kBoxLo + margin, kBoxHi - margin)) return 1;
    if (!hits_box(p, to_light, kBoxLo - margin, kBoxHi + margin)) return 0;
    return -1;
}

// Radiance of the unshadowed ground at p seen from eye, lights in `lit` (mask per light).
glm::vec3 ground_radiance(const Scene& s, glm::vec3 p, glm::vec3 eye,
                          const std::vector<bool>& lit) {
    const ref::BrdfInput m{kGroundColor, 0.0f, kGroundRoughness};
    glm::vec3 c = ref::ambient(kAmbient, kGroundColor, 1.0f);
    for (std::size_t i = 0; i < s.lights.size(); ++i)
        if (lit[i])
            c += ref::directional_radiance(m, {0, 1, 0}, glm::normalize(eye - p),
                                           s.lights[i].direction, s.lights[i].color,
                                           s.lights[i].intensity);
    return c;
}

// Where a camera pixel's ray meets the ground (y = 0), unless the box is in the way.
std::optional<glm::vec3> ground_point(const test::TestFrame& tf, int x, int y) {
    const auto r = test::pixel_ray(tf, x, y);
    if (r.dir.y >= -1e-6f) return std::nullopt;
    const float t = -r.origin.y / r.dir.y;
    const glm::vec3 p = r.origin + t * r.dir;
    if (std::abs(p.x) > 4.8f || std::abs(p.z) > 4.8f) return std::nullopt;
    if (hits_box(r.origin, r.dir, kBoxLo - 0.02f, kBoxHi + 0.02f)) return std::nullopt;
    return p;
}

glm::vec3 rgb(glm::vec4 v) {
    return glm::vec3(v);
}

const Camera kCam = test::look_camera({2.0f, 9.0f, 2.5f}, {0.0f, 0.0f, -0.3f}, 1.0f, 30.0f, 50.0f);

}  // namespace

TEST_CASE(
    "shadows: the box's shadow is the ambient term alone, and disabling ShadowDepth removes it") {
    test::GlErrorGuard guard;
    const DirectionalLight light = light_from_angles(0.0f, 45.0f, 3.0f);  // shadow falls towards -z
    auto tf = test::make_frame(test::plane_and_box_scene({light}), kCam, {96, 96});
    const glm::vec3 in_shadow(0.0f, 0.0f, -1.0f), in_light(2.0f, 0.0f, -1.0f);
    REQUIRE(box_shadow(in_shadow, light.direction, 0.1f) == 1);
    REQUIRE(box_shadow(in_light, light.direction, 0.1f) == 0);
    const auto ps = test::project(*tf, in_shadow), pl = test::project(*tf, in_light);
    REQUIRE(ps);
    REQUIRE(pl);

    test::ForwardRun with(*tf, {});
    const glm::vec3 shadowed = rgb(with.pixel(ps->x, ps->y)), lit = rgb(with.pixel(pl->x, pl->y));
    const glm::vec3 expect_lit = ground_radiance(tf->scene, in_light, kCam.position, {true});
    const glm::vec3 expect_dark = ref::ambient(kAmbient, kGroundColor, 1.0f);
    const glm::vec3 expect_unshadowed =
        ground_radiance(tf->scene, in_shadow, kCam.position, {true});
    // The expected ratio: ambient / (ambient + direct light).
    const float ratio = shadowed.g / lit.g;
    const float expect_ratio = expect_dark.g / expect_lit.g;
    MESSAGE("shadow/lit ratio " << ratio << " (expected " << expect_ratio << "), lit " << lit.g
                                << " (expected " << expect_lit.g << "), shadowed " << shadowed.g
                                << " (expected " << expect_dark.g << ")");
    // The target is RGBA32F and the ground flat under a directional light, so the renderer and
    // the CPU BRDF differ only by float rounding and by the pixel centre seeing the ground a
    // fraction of a texel away from the probe point (the view direction changes by < 0.01°).
    // Was Approx(...).epsilon(0.02/0.01/0.02): for values below 1 that is absolute, i.e.
    // ±48 % of the ratio (~0.043) and ±97 % of the shadowed value (0.021), so a shadow that
    // let through 4 % of the direct light (+0.019) passed.
    CHECK_REL(ratio, expect_ratio, 1e-3);
    CHECK_REL(lit.g, expect_lit.g, 1e-3);
    // Fully inside the shadow (by a 0.1 margin): exactly the ambient term, any leak of the
    // direct light (~0.47 here) shows: 1e-3 relative is 2e-5, a 0.005 % leak.
    CHECK_REL(shadowed.g, expect_dark.g, 1e-3);

    test::ForwardOptions off;
    off.shadows = false;
    test::ForwardRun without(*tf, off);
    const glm::vec3 unshadowed = rgb(without.pixel(ps->x, ps->y));
    // Was epsilon(0.01) (±0.015 absolute around ~0.5, 3 %); the same reasoning as above.
    CHECK_REL(unshadowed.g, expect_unshadowed.g, 1e-3);
    CHECK(unshadowed.g > 5.0f * shadowed.g);
    // Elsewhere nothing changes: the lit pixel is the same computation with or without the
    // shadow pass (visibility 1.0 either way), so it is bit-identical. Was epsilon(1e-4).
    CHECK(rgb(without.pixel(pl->x, pl->y)).g == lit.g);
}

TEST_CASE("shadows: two lights give two distinct shadows, each lit by the other light") {
    test::GlErrorGuard guard;
    const DirectionalLight a = light_from_angles(0.0f, 45.0f, 3.0f);   // shadow towards -z
    const DirectionalLight b = light_from_angles(90.0f, 45.0f, 2.0f);  // shadow towards -x
    auto tf = test::make_frame(test::plane_and_box_scene({a, b}), kCam, {96, 96});
    const glm::vec3 pa(0.0f, 0.0f, -1.0f), pb(-1.0f, 0.0f, 0.0f);
    REQUIRE(box_shadow(pa, a.direction, 0.1f) == 1);
    REQUIRE(box_shadow(pa, b.direction, 0.1f) == 0);
    REQUIRE(box_shadow(pb, b.direction, 0.1f) == 1);
    REQUIRE(box_shadow(pb, a.direction, 0.1f) == 0);
    const auto sa = test::project(*tf, pa), sb = test::project(*tf, pb);
    REQUIRE(sa);
    REQUIRE(sb);
    test::ForwardRun run(*tf, {});
    REQUIRE(run.shadow_maps().size() == 2);
    const glm::vec3 got_a = rgb(run.pixel(sa->x, sa->y)), got_b = rgb(run.pixel(sb->x, sb->y));
    const glm::vec3 expect_a = ground_radiance(tf->scene, pa, kCam.position, {false, true});
    const glm::vec3 expect_b = ground_radiance(tf->scene, pb, kCam.position, {true, false});
    MESSAGE("a " << got_a.g << " (expected " << expect_a.g << "), b " << got_b.g << " (expected "
                 << expect_b.g << ")");
    // Each point is lit by the other light alone plus ambient. Was epsilon(0.02), about ±0.021
    // absolute (±7 % of ~0.3): now 1e-3 relative, as above, so a 5 % leak of the blocked light
    // (+0.02) fails.
    CHECK_REL(got_a.g, expect_a.g, 1e-3);
    CHECK_REL(got_b.g, expect_b.g, 1e-3);
    CHECK(std::abs(got_a.g - got_b.g) > 0.05f);  // different lights blocked, different values
}

struct AcneCount {
    int lit = 0, dark = 0, acne = 0, missing = 0;
};

// Renders the plane + box under one light and classifies every ground pixel whose shadow
// state is certain: lit pixels that came out dark are acne, shadowed ones that came out lit
// are peter-panning (a shadow detached from its caster).
AcneCount count_acne(float azimuth, float elevation, const test::ForwardOptions& options) {
    const DirectionalLight light = light_from_angles(azimuth, elevation, 3.0f);
    auto tf = test::make_frame(test::plane_and_box_scene({light}), kCam, {80, 80});
    test::ForwardRun run(*tf, options);
    AcneCount n;
    for (int y = 0; y < tf->size.height; ++y)
        for (int x = 0; x < tf->size.width; ++x) {
            const auto p = ground_point(*tf, x, y);
            if (!p) continue;
            const int s = box_shadow(*p, light.direction, 0.06f);
            if (s < 0) continue;
            const float got = run.pixel(x, y).g;
            const glm::vec3 expect = s == 1 ? ref::ambient(kAmbient, kGroundColor, 1.0f)
                                            : ground_radiance(tf->scene, *p, kCam.position, {true});
            const bool ok = std::abs(got - expect.g) <= (1.0f / 255.0f) * std::max(1.0f, expect.g);
            if (s == 0) {
                ++n.lit;
                if (!ok) ++n.acne;
            } else {
                ++n.dark;
                if (!ok) ++n.missing;
            }
        }
    return n;
}

TEST_CASE("shadows: no acne and no peter-panning on the lit plane, light elevation 10°..89°") {
    test::GlErrorGuard guard;
    for (float elevation : {10.0f, 20.0f, 35.0f, 50.0f, 65.0f, 80.0f, 89.0f, 90.0f}) {
        int dark_total = 0;
        for (float azimuth : {30.0f, 120.0f, 200.0f}) {
            CAPTURE(elevation);
            CAPTURE(azimuth);
            const AcneCount n = count_acne(azimuth, elevation, {});
            CHECK(n.lit > 500);
            CHECK(n.acne == 0);     // lit ground that came out darker: self-shadowing
            CHECK(n.missing == 0);  // ground that should be in the box's shadow but is lit
            dark_total += n.dark;
        }
        // The camera sees the box's shadow for some of the azimuths.
        if (elevation < 80.0f) CHECK(dark_total > 20);
    }
}

TEST_CASE("shadows: the acne check sees acne without biases and peter-panning with far too much") {
    test::GlErrorGuard guard;
    test::ForwardOptions no_bias;
    no_bias.shadow_params = {{"bias_constant", 0.0f}, {"bias_slope", 0.0f}, {"bias_normal", 0.0f}};
    const AcneCount a = count_acne(200.0f, 20.0f, no_bias);
    MESSAGE("no bias: " << a.acne << " of " << a.lit << " lit pixels in acne");
    CHECK(a.acne > a.lit / 20);
    test::ForwardOptions huge;
    huge.shadow_params = {{"bias_constant", 100.0f}, {"bias_normal", 100.0f}};
    const AcneCount b = count_acne(200.0f, 20.0f, huge);
    MESSAGE("huge bias: " << b.missing << " of " << b.dark << " shadowed pixels lit");
    CHECK(b.missing > 0);
}
