// The ShadowDepth light frustum: tight around the scene's bounds, with its depth range from
// the bounds, and well-defined for a light exactly along the world up axis.
#include <cmath>

#include <doctest/doctest.h>

#include "passes/shadow_fit.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

}  // namespace

TEST_CASE("shadow fit: every bounds corner inside the light box, and the box is tight") {
    Bounds b;
    b.min = {-5.0f, -0.1f, -3.5f};
    b.max = {5.0f, 2.0f, 3.5f};
    const int res = 1024;
    const glm::vec3 dirs[] = {{0, -1, 0},           {0, 1, 0},          {1e-7f, -1, 0},
                              {0.3f, -1, 0.2f},     {1, 0, 0},          {0, 0, -1},
                              {-0.5f, -0.2f, 0.8f}, {0.01f, -1, 0.01f}, {0.2f, -0.98f, 0}};
    for (const auto& d : dirs) {
        CAPTURE(d.x);
        CAPTURE(d.y);
        CAPTURE(d.z);
        const passes::ShadowFit fit = passes::fit_directional_shadow(b, d, res);
        REQUIRE(finite(fit.view_proj));
        glm::vec3 lo(1e9f), hi(-1e9f);
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 c((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                              (i & 4) ? b.max.z : b.min.z);
            const glm::vec4 p = fit.view_proj * glm::vec4(c, 1.0f);
            const glm::vec3 ndc = glm::vec3(p) / p.w;
            lo = glm::min(lo, ndc);
            hi = glm::max(hi, ndc);
        }
        for (int a = 0; a < 3; ++a) {
            CHECK(lo[a] >= -1.0f);
            CHECK(hi[a] <= 1.0f);
        }
        // Tight: one texel of margin in x/y, 1% of the range in depth.
        const float texel_ndc = 2.0f / float(res);
        CHECK(lo.x <= -1.0f + 1.5f * texel_ndc);
        CHECK(hi.x >= 1.0f - 1.5f * texel_ndc);
        CHECK(lo.y <= -1.0f + 1.5f * texel_ndc);
        CHECK(hi.y >= 1.0f - 1.5f * texel_ndc);
        CHECK(lo.z <= -0.95f);
        CHECK(hi.z >= 0.95f);
        // The light travels towards +depth (a point further along d is deeper).
        const glm::vec3 c = b.center();
        const glm::vec4 p0 = fit.view_proj * glm::vec4(c, 1.0f);
        const glm::vec4 p1 = fit.view_proj * glm::vec4(c + glm::normalize(d) * 0.1f, 1.0f);
        CHECK(p1.z > p0.z);
        CHECK_REL(fit.texel_world, std::max(fit.extent.x, fit.extent.y) / float(res), 1e-6);
        CHECK(fit.depth_range > 0.0f);
    }
}

TEST_CASE("shadow fit: the depth range comes from the bounds, not a fixed far plane") {
    Bounds b;
    b.min = {-1, 0, -1};
    b.max = {1, 1, 1};
    const auto straight_down = passes::fit_directional_shadow(b, {0, -1, 0}, 512);
    // The bounds' own extents plus the documented padding (shadow_fit.cpp): depth + 2 (1 % of
    // it + 1e-4 · radius), and one texel of margin per side in x/y, 2 · 512/510. Float
    // rounding only: 1e-5 relative. (Was epsilon(0.05) on depth, ±0.1 on 1, and epsilon(0.01),
    // ±0.03 on 2, wide enough to hide a 5 % fixed far-plane error.)
    const double r = 1.5;  // half the diagonal of [-1, 1] × [0, 1] × [-1, 1]
    CHECK_REL(straight_down.depth_range, 1.0 + 2.0 * (0.01 * 1.0 + 1e-4 * r), 1e-5);
    CHECK_REL(straight_down.extent.x, 2.0 * 512.0 / 510.0, 1e-5);
    CHECK_REL(straight_down.extent.y, 2.0 * 512.0 / 510.0, 1e-5);
    Bounds big = b;
    big.min *= 100.0f;
    big.max *= 100.0f;
    CHECK_REL(passes::fit_directional_shadow(big, {0, -1, 0}, 512).depth_range,
              100.0 + 2.0 * (0.01 * 100.0 + 1e-4 * 100.0 * r), 1e-5);
}

TEST_CASE("shadow fit: up vector is never parallel to the light") {
    for (const glm::vec3 d : {glm::vec3(0, -1, 0), glm::vec3(0, 1, 0), glm::vec3(1e-6f, -1, 0),
                              glm::vec3(0.2f, -1, 0), glm::vec3(1, 0, 0)}) {
        const glm::vec3 up = passes::shadow_up_vector(d);
        CHECK(std::abs(glm::dot(glm::normalize(d), up)) < 0.995f);
    }
    // Degenerate inputs still give a usable box.
    const auto fit = passes::fit_directional_shadow(Bounds{}, {0, 0, 0}, 256);
    CHECK(finite(fit.view_proj));
    Bounds flat;
    flat.min = {-1, 0, -1};
    flat.max = {1, 0, 1};
    CHECK(finite(passes::fit_directional_shadow(flat, {1, 0, 0}, 256).view_proj));
}

// ---- The view fit, cascades and the auto resolution -------------------------------------

namespace {

Bounds box(glm::vec3 lo, glm::vec3 hi) {
    Bounds b;
    b.min = lo;
    b.max = hi;
    return b;
}

// A camera at `distance` from `target`, `yaw` degrees around +y, 25° above the horizon.
passes::ViewVolume orbit(glm::vec3 target, float distance, float yaw_deg,
                         float aspect = 16.0f / 9.0f) {
    const float yaw = glm::radians(yaw_deg), pitch = glm::radians(25.0f);
    passes::ViewVolume v;
    v.position = target + distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                               std::cos(pitch) * std::cos(yaw));
    v.forward = glm::normalize(target - v.position);
    v.tan_half_fov_y = std::tan(glm::radians(22.5f));
    v.aspect = aspect;
    v.znear = 0.05f;
    v.zfar = 200.0f;
    return v;
}

// The 8 corners of the view slice [n, f].
std::vector<glm::vec3> slice_corners(const passes::ViewVolume& v, float n, float f) {
    const glm::vec3 fwd = glm::normalize(v.forward);
    const glm::vec3 right = glm::normalize(glm::cross(fwd, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, fwd);
    std::vector<glm::vec3> out;
    for (float d : {n, f})
        for (float sx : {-1.0f, 1.0f})
            for (float sy : {-1.0f, 1.0f})
                out.push_back(v.position + fwd * d +
                              right * (sx * d * v.tan_half_fov_y * v.aspect) +
                              up * (sy * d * v.tan_half_fov_y));
    return out;
}

glm::vec3 ndc(const passes::ShadowFit& fit, glm::vec3 p) {
    const glm::vec4 c = fit.view_proj * glm::vec4(p, 1.0f);
    return glm::vec3(c) / c.w;
}

// The model on a large ground: a 1-unit model at the origin on a 50 × 50 ground.
const Bounds kLargeGround = box({-25.0f, -0.01f, -25.0f}, {25.0f, 1.0f, 25.0f});
const glm::vec3 kSun = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f));

}  // namespace

TEST_CASE("shadow fit view: the slice's bounding sphere holds its corners and does not depend on "
          "the orientation") {
    passes::ViewVolume v = orbit({0, 0, 0}, 4.0f, 0.0f);
    const float n = 0.05f, f = 6.0f;
    const passes::SliceSphere s0 = passes::slice_bounding_sphere(v, n, f);
    for (float yaw : {0.0f, 13.0f, 90.0f, 211.5f}) {
        CAPTURE(yaw);
        const passes::ViewVolume w = orbit({0, 0, 0}, 4.0f, yaw);
        const passes::SliceSphere s = passes::slice_bounding_sphere(w, n, f);
        CHECK(s.radius == s0.radius);  // bit for bit: the texel size must not flicker
        for (const glm::vec3& c : slice_corners(w, n, f))
            CHECK(glm::length(c - s.center) <= s.radius * (1 + 1e-5f));
    }
    // Narrow frustum: the centre equalises the near and far corners. tan 22.5° = 0.41421,
    // aspect 16/9: k² = 0.41421² (1 + (16/9)²) = 0.71380; z = (f + n)(1 + k²)/2 = 5.18425,
    // r² = (f − z)² + f² k² = 0.66545 + 25.69675.
    CHECK_REL(s0.radius, std::sqrt(0.665448 + 25.696758), 1e-4);
    CHECK_REL(glm::length(s0.center - v.position), 5.184246, 1e-4);
    // Wide: (1 + k²)(f + n)/2 beyond f → the far plane's centre, radius f·k.
    v.tan_half_fov_y = 2.0f;
    v.aspect = 1.0f;
    const passes::SliceSphere wide = passes::slice_bounding_sphere(v, 1.0f, 2.0f);
    CHECK_REL(wide.radius, 2.0 * std::sqrt(8.0), 1e-6);
    CHECK_REL(glm::length(wide.center - v.position), 2.0, 1e-6);
}

TEST_CASE("shadow fit view: a scene the view holds whole gets exactly the scene fit (cascade 1 = "
          "today)") {
    const Bounds small = box({-3.0f, 0.0f, -2.0f}, {3.0f, 1.0f, 2.0f});
    for (float yaw : {0.0f, 45.0f, 170.0f}) {
        const passes::ViewVolume v = orbit({0, 0.5f, 0}, 9.0f, yaw);
        const passes::ShadowFit scene = passes::fit_directional_shadow(small, kSun, 2048);
        const passes::ShadowFit view =
            passes::fit_directional_shadow_to_view(small, kSun, v, v.znear, 0.0f, 2048);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                CHECK(view.view_proj[c][r] == scene.view_proj[c][r]);
        CHECK(view.texel_world == scene.texel_world);
        const passes::CascadeFit one = passes::fit_cascades(small, kSun, v, 0.0f, 1, 0.5f, 2048);
        REQUIRE(one.boxes.size() == 1);
        CHECK(one.boxes[0].texel_world == scene.texel_world);
    }
}

TEST_CASE("shadow fit view: on a large ground the map covers the visible receivers and every "
          "caster, with smaller texels") {
    const float distance = 6.0f;  // shadow distance: the model and its surroundings
    const passes::ShadowFit scene = passes::fit_directional_shadow(kLargeGround, kSun, 2048);
    for (float yaw : {0.0f, 30.0f, 123.0f, 250.0f}) {
        CAPTURE(yaw);
        const passes::ViewVolume v = orbit({0, 0.5f, 0}, 3.0f, yaw);
        const passes::ShadowFit fit =
            passes::fit_directional_shadow_to_view(kLargeGround, kSun, v, v.znear, distance, 2048);
        // The sphere's diameter (≈ 10.4 for [0.05, 6]) against the ground's ~55-unit light-space
        // extent: texels about 5× smaller.
        CHECK(fit.texel_world < scene.texel_world / 4.5f);
        // Receivers: points of the slice inside the scene bounds, on a 9³ lattice of the slice.
        const auto corners = slice_corners(v, v.znear, distance);
        int inside = 0;
        for (int i = 0; i <= 8; ++i)
            for (int j = 0; j <= 8; ++j)
                for (int k = 0; k <= 8; ++k) {
                    const float a = float(i) / 8, b = float(j) / 8, t = float(k) / 8;
                    const glm::vec3 nearp = glm::mix(glm::mix(corners[0], corners[1], b),
                                                     glm::mix(corners[2], corners[3], b), a);
                    const glm::vec3 farp = glm::mix(glm::mix(corners[4], corners[5], b),
                                                    glm::mix(corners[6], corners[7], b), a);
                    const glm::vec3 p = glm::mix(nearp, farp, t);
                    if (glm::any(glm::lessThan(p, kLargeGround.min)) ||
                        glm::any(glm::greaterThan(p, kLargeGround.max)))
                        continue;
                    ++inside;
                    const glm::vec3 q = ndc(fit, p);
                    CHECK(std::abs(q.x) <= 1.0f);
                    CHECK(std::abs(q.y) <= 1.0f);
                }
        CHECK(inside > 100);
        // Casters: the whole scene's depth range is in the map (every corner of the bounds).
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 c((i & 1) ? kLargeGround.max.x : kLargeGround.min.x,
                              (i & 2) ? kLargeGround.max.y : kLargeGround.min.y,
                              (i & 4) ? kLargeGround.max.z : kLargeGround.min.z);
            CHECK(std::abs(ndc(fit, c).z) < 1.0f);
        }
    }
}

TEST_CASE("shadow fit view: orbiting in small steps, a fixed world point keeps its place in the "
          "texel grid") {
    // A point on the model's shadow edge on the ground, the camera orbiting by 0.25° a frame
    // (and dollying a little: the position changes too). The box moves, but only by whole
    // texels, so the point's map coordinate (in texels) keeps its fractional part: a shadow
    // edge through it is rasterized and looked up identically every frame.
    const glm::vec3 edge_point(0.83f, 0.0f, 0.61f);
    const int res = 2048;
    auto map_texel = [&](const passes::ShadowFit& fit) {
        const glm::vec3 q = ndc(fit, edge_point);
        return (glm::vec2(q) * 0.5f + 0.5f) * float(res);
    };
    const passes::ViewVolume v0 = orbit({0, 0.5f, 0}, 3.0f, 0.0f);
    const passes::ShadowFit f0 =
        passes::fit_directional_shadow_to_view(kLargeGround, kSun, v0, v0.znear, 6.0f, res);
    const glm::vec2 t0 = map_texel(f0);
    int moved = 0;
    glm::vec2 prev = t0;
    for (int frame = 1; frame <= 240; ++frame) {
        CAPTURE(frame);
        const passes::ViewVolume v =
            orbit({0, 0.5f, 0}, 3.0f + 0.002f * float(frame), 0.25f * float(frame));
        const passes::ShadowFit fit =
            passes::fit_directional_shadow_to_view(kLargeGround, kSun, v, v.znear, 6.0f, res);
        CHECK(fit.texel_world == f0.texel_world);
        const glm::vec2 t = map_texel(fit);
        // The shift since frame 0 is a whole number of texels (float rounding: 0.01 texel).
        const glm::vec2 shift = t - t0;
        CHECK_ABS(shift.x, std::round(shift.x), 0.01);
        CHECK_ABS(shift.y, std::round(shift.y), 0.01);
        if (glm::length(t - prev) > 0.5f) ++moved;
        prev = t;
    }
    // The orbit does move the box (60° in all): the test is not passing on a box that stands still.
    CHECK(moved > 3);
}

TEST_CASE("shadow fit cascades: practical split scheme, one box per slice, nearer slices finer") {
    // λ = 0: uniform; λ = 1: logarithmic; λ = 0.5: their mean.
    const auto uni = passes::cascade_splits(1.0f, 100.0f, 4, 0.0f);
    const auto log = passes::cascade_splits(1.0f, 100.0f, 4, 1.0f);
    const auto mid = passes::cascade_splits(1.0f, 100.0f, 4, 0.5f);
    REQUIRE(uni.size() == 5);
    const double u[5] = {1.0, 25.75, 50.5, 75.25, 100.0};
    const double l[5] = {1.0, std::sqrt(10.0), 10.0, std::pow(10.0, 1.5), 100.0};
    for (int i = 0; i < 5; ++i) {
        CHECK_REL(uni[std::size_t(i)], u[i], 1e-6);
        CHECK_REL(log[std::size_t(i)], l[i], 1e-5);
        CHECK_REL(mid[std::size_t(i)], 0.5 * (u[i] + l[i]), 1e-5);
    }
    CHECK(passes::cascade_splits(1.0f, 10.0f, 0, 0.5f).size() == 2);  // count clamped to 1..4
    CHECK(passes::cascade_splits(1.0f, 10.0f, 9, 0.5f).size() == 5);

    const passes::ViewVolume v = orbit({0, 0.5f, 0}, 3.0f, 40.0f);
    const passes::CascadeFit c = passes::fit_cascades(kLargeGround, kSun, v, 40.0f, 4, 0.75f, 1024);
    REQUIRE(c.boxes.size() == 4);
    REQUIRE(c.splits.size() == 5);
    CHECK(c.splits.front() == v.znear);
    CHECK(c.splits.back() == 40.0f);
    for (std::size_t i = 0; i + 1 < c.boxes.size(); ++i) {
        CHECK(c.splits[i] < c.splits[i + 1]);
        CHECK(c.boxes[i].texel_world < c.boxes[i + 1].texel_world);
        // Each box is exactly the single-slice view fit of its split range.
        const passes::ShadowFit one = passes::fit_directional_shadow_to_view(
            kLargeGround, kSun, v, c.splits[i], c.splits[i + 1], 1024);
        CHECK(one.texel_world == c.boxes[i].texel_world);
    }
    // The last cascade is capped by the scene: never coarser than the whole-scene fit.
    CHECK(c.boxes.back().texel_world <=
          passes::fit_directional_shadow(kLargeGround, kSun, 1024).texel_world * 1.001f);
    // A shadow distance of 0 (or past the far plane) means the far plane.
    CHECK(passes::fit_cascades(kLargeGround, kSun, v, 0.0f, 2, 0.5f, 1024).splits.back() == v.zfar);
}

TEST_CASE("shadow fit: the auto resolution follows the output size") {
    CHECK(passes::auto_shadow_resolution(320, 180) == 512);  // 1 MiB of depth32f, not 16
    CHECK(passes::auto_shadow_resolution(1280, 720) == 2048);
    CHECK(passes::auto_shadow_resolution(1024, 1024) == 1024);
    CHECK(passes::auto_shadow_resolution(3840, 2160) == 4096);  // clamped
    CHECK(passes::auto_shadow_resolution(16, 16) == 256);
    CHECK(passes::auto_shadow_resolution(0, 0) == 256);
    CHECK(passes::auto_shadow_resolution(300, 200, 64, 8192) == 512);
}
