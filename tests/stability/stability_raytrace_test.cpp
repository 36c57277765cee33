// core/raytrace: rays against the built-in scene give the answers its construction implies
// (sphere centres (x_i, 0.4, ±0.7), radius 0.4, ground y = 0), batches agree with single rays,
// alpha MASK cut-outs let rays through and BLEND surfaces do not cast.
#include <cmath>
#include <vector>

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/raytrace/ray_scene.h"
#include "core/raytrace/visibility.h"
#include "core/scene/default_scene.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {
float sphere_x(int i) {
    return (float(i) - float(kDefaultSceneSpheresPerRow - 1) * 0.5f) * 1.0f;
}
constexpr float kRowZ[2] = {0.7f, -0.7f};
constexpr int kGround = 2 * kDefaultSceneSpheresPerRow;

// A unit quad in the xz plane at height y, material `mat`.
Scene quad_scene(AlphaMode mode, bool textured) {
    Scene s;
    MeshData q = make_ground_plane(2.0f, 2.0f, 1.0f);
    q.material = 0;
    s.meshes.push_back(q);
    Material m;
    m.alpha_mode = mode;
    m.alpha_cutoff = 0.5f;
    m.base_color_factor.a = textured ? 1.0f : 0.3f;
    if (textured) {
        // 2x1 texels: left (u < 0.5) transparent, right opaque.
        TextureData t;
        t.source = "<test>";
        t.image.width = 2;
        t.image.height = 1;
        t.image.channels = 4;
        t.image.u8 = {255, 255, 255, 0, 255, 255, 255, 255};
        s.textures.push_back(t);
        m.base_color.texture = 0;
    }
    s.materials.push_back(m);
    MeshInstance inst;
    inst.transform = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0));
    s.instances.push_back(inst);
    s.update_bounds();
    return s;
}
}  // namespace

TEST_CASE("raytrace: vertical rays hit the spheres' poles and the ground at exact distances") {
    const Scene scene = make_default_scene();
    rt::RayScene rs(scene);
    CHECK(rs.triangle_count() == scene.triangle_count());
    for (int row = 0; row < 2; ++row)
        for (int i = 0; i < kDefaultSceneSpheresPerRow; ++i) {
            rt::Ray r{{sphere_x(i), 5.0f, kRowZ[row]}, {0, -1, 0}};
            auto hit = rs.intersect(r);
            REQUIRE(hit);
            CHECK(hit->instance == row * kDefaultSceneSpheresPerRow + i);
            // Pole at y = 2r. Float ray/triangle rounding: 1e-6 relative, two ulps at 4.2
            // (was epsilon(1e-6), 5.2e-6 absolute = 1.24e-6 relative).
            CHECK_REL(hit->t, 5.0f - 0.8f, 1e-6);
            CHECK(hit->geom_normal.y > 0.99f);
        }
    auto ground = rs.intersect({{0.0f, 5.0f, 0.0f}, {0, -1, 0}});
    REQUIRE(ground);
    CHECK(ground->instance == kGround);
    CHECK_REL(ground->t, 5.0, 1e-7);  // one ulp at 5 (was epsilon(1e-7): 6e-7 absolute)
    // Off the 10 x 7 plane: nothing.
    CHECK_FALSE(rs.intersect({{0.0f, 5.0f, 3.6f}, {0, -1, 0}}));
    CHECK_FALSE(rs.intersect({{0.0f, -1.0f, 0.0f}, {0, -1, 0}}));
}

TEST_CASE("raytrace: a horizontal ray meets sphere 0 at its equator vertex") {
    rt::RayScene rs(make_default_scene());
    // The equator (ring 12 of 24) has a vertex at phi = 3π/2, i.e. the -x extreme.
    auto hit = rs.intersect({{-10.0f, 0.4f, kRowZ[0]}, {1, 0, 0}});
    REQUIRE(hit);
    CHECK(hit->instance == 0);
    CHECK_REL(hit->t, 10.0f + sphere_x(0) - 0.4f, 1e-6);  // was epsilon(1e-6): ~1.1e-6 relative
}

TEST_CASE("raytrace: batched occlusion equals single rays and the analytic footprint") {
    const Scene scene = make_default_scene();
    rt::RayScene rs(scene);
    std::vector<rt::Ray> rays;
    std::vector<int> expect;  // 1 blocked, 0 free, -1 too close to the silhouette to call
    const float r = kDefaultSceneSphereRadius;
    for (float x = -4.0f; x <= 4.0f; x += 0.013f)
        for (float z = -1.5f; z <= 1.5f; z += 0.017f) {
            rays.push_back({{x, 1e-3f, z}, {0, 1, 0}});
            float dmin = 1e9f;
            for (int row = 0; row < 2; ++row)
                for (int i = 0; i < kDefaultSceneSpheresPerRow; ++i)
                    dmin = std::min(dmin, std::hypot(x - sphere_x(i), z - kRowZ[row]));
            // The tessellated sphere is inscribed: its silhouette lies within 1% inside r.
            expect.push_back(dmin < 0.98f * r ? 1 : (dmin > 1.001f * r ? 0 : -1));
        }
    REQUIRE(rays.size() > 40000);  // enough to split across both threads
    std::vector<std::uint8_t> blocked(rays.size(), 7);
    rs.occluded(rays, blocked, 2);
    std::size_t checked = 0;
    for (std::size_t k = 0; k < rays.size(); ++k) {
        REQUIRE(blocked[k] == (rs.occluded(rays[k]) ? 1 : 0));
        if (expect[k] >= 0) {
            REQUIRE(int(blocked[k]) == expect[k]);
            ++checked;
        }
    }
    CHECK(checked > rays.size() * 9 / 10);
}

TEST_CASE("raytrace: directional visibility of ground samples under the spheres") {
    const Scene scene = make_default_scene();
    rt::RayScene rs(scene);
    // Light straight down: the ground under each sphere centre is shadowed, between them lit;
    // a background sample is lit; a surface facing away from the light is shadowed.
    std::vector<glm::vec4> pos = {
        {sphere_x(2), 0, kRowZ[0], 1}, {sphere_x(2) + 0.5f, 0, 0, 1}, {0, 0, 0, 0}, {0, 3, 0, 1}};
    std::vector<glm::vec4> nrm = {{0, 1, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}, {0, -1, 0, 0}};
    std::vector<std::uint8_t> out(pos.size(), 9);
    rt::VisibilityScratch scratch;
    const auto traced = rt::directional_visibility(
        rs, pos, nrm, {0, -1, 0}, rt::shadow_ray_offset(scene.bounds), out, scratch);
    CHECK(traced == 2);
    CHECK(out == std::vector<std::uint8_t>{rt::kShadowed, rt::kLit, rt::kLit, rt::kShadowed});
}

TEST_CASE(
    "raytrace: alpha MASK cut-outs pass light, Ignore treats them as opaque, BLEND never casts") {
    const rt::Ray left{{-0.5f, 0.0f, 0.0f}, {0, 1, 0}}, right{{0.5f, 0.0f, 0.0f}, {0, 1, 0}};
    {
        rt::RayScene rs(quad_scene(AlphaMode::Mask, true));
        CHECK_FALSE(rs.occluded(left));
        CHECK(rs.occluded(right));
        auto hit = rs.intersect({{-0.5f, 5.0f, 0.0f}, {0, -1, 0}});
        CHECK_FALSE(hit);  // the intersect filter agrees
    }
    {
        rt::RayScene rs(quad_scene(AlphaMode::Mask, true), {rt::AlphaMaskPolicy::Ignore, 2});
        CHECK(rs.occluded(left));
        CHECK(rs.occluded(right));
    }
    {
        // Factor alpha 0.3 < cutoff 0.5 and no texture: the whole quad is cut out.
        rt::RayScene rs(quad_scene(AlphaMode::Mask, false));
        CHECK_FALSE(rs.occluded(right));
    }
    {
        rt::RayScene rs(quad_scene(AlphaMode::Blend, true));
        CHECK_FALSE(rs.occluded(right));
        CHECK(rs.triangle_count() == 0);
    }
    {
        rt::RayScene rs(quad_scene(AlphaMode::Opaque, true));
        CHECK(rs.occluded(left));
    }
}

TEST_CASE("raytrace: the shadow-ray offset grows with scene size and distance from the origin") {
    Bounds unit{{-1, -1, -1}, {1, 1, 1}};
    Bounds far_away{{1e4f - 1, -1, -1}, {1e4f + 1, 1, 1}};
    Bounds tiny{{-1e-3f, -1e-3f, -1e-3f}, {1e-3f, 1e-3f, 1e-3f}};
    const float o_unit = rt::shadow_ray_offset(unit), o_far = rt::shadow_ray_offset(far_away),
                o_tiny = rt::shadow_ray_offset(tiny);
    CHECK_REL(o_unit, 1e-4f * std::sqrt(3.0f), 1e-6);

    // At 1e4 the float spacing is ~1e-3: the offset must be well above it.
    CHECK(o_far > 8.0f * (std::nextafter(1e4f, 2e4f) - 1e4f));
    CHECK(o_far >= 0.015f);
    CHECK(o_tiny < 1e-6f);
    CHECK(o_tiny > 0.0f);
}
