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
    const glm::vec3 dirs[] = {{0, -1, 0},  {0, 1, 0},       {1e-7f, -1, 0}, {0.3f, -1, 0.2f}, {1, 0, 0},
                              {0, 0, -1},  {-0.5f, -0.2f, 0.8f}, {0.01f, -1, 0.01f}, {0.2f, -0.98f, 0}};
    for (const auto& d : dirs) {
        CAPTURE(d.x);
        CAPTURE(d.y);
        CAPTURE(d.z);
        const passes::ShadowFit fit = passes::fit_directional_shadow(b, d, res);
        REQUIRE(finite(fit.view_proj));
        glm::vec3 lo(1e9f), hi(-1e9f);
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 c((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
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
    const double r = 1.5; // half the diagonal of [-1, 1] × [0, 1] × [-1, 1]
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
