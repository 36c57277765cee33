// The model on a large ground (bench/lib/bench_shadow_fit.h): the built-in spheres on a ground 50×
// the built-in one. A shadow map fitted to the whole scene gives the spheres a few texels; one
// fitted to the view (ShadowDepth fit=view) brings the shadow-mask mismatch against exact
// visibility back to within 2× of the built-in scene's (issue 15's done-when).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "bench/lib/bench_measure.h"
#include "bench/lib/bench_shadow_fit.h"
#include "passes/shadow_fit.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::app::bench;

TEST_CASE("shadow fit, model on a large ground: the view fit is within 2x of the small scene, the "
          "scene fit is not") {
    test::GlErrorGuard guard;
    const graph::Extent size{320, 180};
    const FitResult small = measure_fit({1.0f, "scene", 0.0f}, size, 2048);
    const FitResult large_scene = measure_fit({50.0f, "scene", 0.0f}, size, 2048);
    const FitResult large_view = measure_fit({50.0f, "view", 10.0f}, size, 2048);
    MESSAGE("mismatch: small " << small.mismatch_pct << "%, large ground fit scene "
                               << large_scene.mismatch_pct << "%, fit view (distance 10) "
                               << large_view.mismatch_pct << "%");
    // The maps' texels: the large ground's whole-scene map is 50× coarser; the view fit's is
    // within 1.5× of the small scene's (shadow_fit_test.cpp checks the fit itself).
    CHECK(large_scene.texel_world > 40.0 * small.texel_world);
    CHECK(large_view.texel_world < 1.5 * small.texel_world);
    // Recorded at 640x360 (docs/bench/shadow_fit.csv): 0.12 %, 3.72 %, 0.16 %.
    CHECK(small.mismatch_pct > 0.0);
    CHECK(small.mismatch_pct < 0.3);
    CHECK(large_scene.mismatch_pct > 10.0 * small.mismatch_pct);
    CHECK(large_view.mismatch_pct <= 2.0 * small.mismatch_pct);
}

TEST_CASE("shadow fit, model on a large ground: orbiting, each frame's map is the last one moved "
          "by whole texels") {
    // End to end through ShadowDepth: the camera orbits the spheres by 0.5° a frame. The map
    // moves (the view fit follows the camera) but, being texel-snapped, frame k's depth map is
    // frame k-1's shifted by a whole number of texels, value for value: shadow edges stay put.
    test::GlErrorGuard guard;
    Scene scene = model_on_ground_scene(50.0f);
    const Camera cam0 = scene.cameras.front();
    Renderer r(std::move(scene), cam0);
    const int res = 512;
    graph::PipelineDesc desc = point_desc({res, "pcf3", 1});
    set(desc, "shadow.fit=view");
    set(desc, "shadow.shadow_distance=10");
    r.use(desc, {160, 90});
    auto orbit = [&](float deg) {
        Camera c = cam0;
        const glm::vec3 off = c.position - c.target;
        const float a = glm::radians(deg), ca = std::cos(a), sa = std::sin(a);
        c.position = c.target + glm::vec3(ca * off.x + sa * off.z, off.y, -sa * off.x + ca * off.z);
        return c;
    };
    // Where the world origin falls in the map (texels), by the fit ShadowDepth computes.
    const Scene& sc = r.scene();
    const glm::vec3 dir = sc.lights[std::size_t(sc.shadow_light_indices().front())].direction;
    auto origin_texel = [&](const Camera& c) {
        const passes::ViewVolume v = passes::view_volume(c, 160.0f / 90.0f);
        const passes::ShadowFit fit =
            passes::fit_directional_shadow_to_view(sc.bounds, dir, v, v.znear, 10.0f, res);
        const glm::vec4 p = fit.view_proj * glm::vec4(0, 0, 0, 1);
        return (glm::vec2(p) * 0.5f + 0.5f) * float(res);
    };
    r.render();
    Image prev = r.read("shadow_map[0]");
    REQUIRE(prev.width == res);
    const std::size_t ch = std::size_t(prev.channels);  // depth in channel 0
    glm::vec2 prev_t = origin_texel(cam0);
    int moved = 0;
    for (int frame = 1; frame <= 8; ++frame) {
        CAPTURE(frame);
        r.camera() = orbit(0.5f * float(frame));
        r.render();
        const Image cur = r.read("shadow_map[0]");
        const glm::vec2 t = origin_texel(r.camera());
        const glm::vec2 shift = t - prev_t;  // whole texels (shadow_fit_test.cpp)
        const int sx = int(std::lround(shift.x)), sy = int(std::lround(shift.y));
        // cur(x, y) shows the world point prev showed at (x − sx, y − sy); the read-back rows run
        // top to bottom, so the y shift is negated in row terms.
        // Depth values agree to float rounding (the ground is two 500-unit triangles: its depth
        // at a texel centre is interpolated from far-away vertices). A sub-texel move would
        // change the ground's depth at every texel by up to its slope × one texel: ~1e-4 here.
        const float tol = 2e-6f;
        std::size_t diff = 0, n = 0;
        float worst = 0.0f;
        const int m = std::max(std::abs(sx), std::abs(sy)) + 1;
        for (int y = m; y < res - m; ++y)
            for (int x = m; x < res - m; ++x) {
                ++n;
                const float d =
                    std::abs(cur.f32[(std::size_t(y) * res + std::size_t(x)) * ch] -
                             prev.f32[(std::size_t(y + sy) * res + std::size_t(x - sx)) * ch]);
                worst = std::max(worst, d);
                diff += d > tol;
            }
        MESSAGE("frame " << frame << ": map moved (" << sx << ", " << sy
                         << ") texels; against the last map moved so, " << diff << " of " << n
                         << " texels differ by more than " << tol << " (largest " << worst << ")");
        // Rasterizing the same triangles a whole texel over may cover a few edge texels
        // differently (a sphere's silhouette): at most 0.1 %.
        CHECK(double(diff) <= 1e-3 * double(n));
        if (sx != 0 || sy != 0) {
            ++moved;
            // The tolerance tells maps apart: compared in place, the moved map differs at the
            // spheres and wherever the ground's light depth changes across a texel (measured:
            // ~6.6k texels for a 1-texel move along x), aligned at none.
            std::size_t in_place = 0;
            for (std::size_t i = 0; i < cur.pixel_count(); ++i)
                in_place += std::abs(cur.f32[i * ch] - prev.f32[i * ch]) > tol;
            CHECK(in_place > 1000);
            CHECK(in_place > 50 * diff);
        }
        prev = cur;
        prev_t = t;
    }
    CHECK(moved >= 3);
}

TEST_CASE(
    "shadow fit: the bench scenes seen from their own cameras keep exactly the whole-scene map") {
    // ShadowDepth's new default (fit view, shadow_distance 0) changes nothing where the view holds
    // the whole scene: the built-in scene, DamagedHelmet and the sci-fi case from the cameras
    // `facet render` and `facet bench` use, at 16:9 and 1:1. So their figures stand as recorded.
    const auto helmet = test::asset_or_skip("damaged_helmet/glTF-Binary/DamagedHelmet.glb");
    if (helmet.empty()) return;
    std::vector<BenchScene> scenes = asset_scenes(helmet.parent_path().parent_path().parent_path());
    REQUIRE(scenes.size() == 2);
    scenes.push_back(builtin_scene());
    for (const BenchScene& s : scenes) {
        CAPTURE(s.name);
        for (int light : s.scene.shadow_light_indices()) {
            const glm::vec3 dir = s.scene.lights[std::size_t(light)].direction;
            const passes::ShadowFit whole =
                passes::fit_directional_shadow(s.scene.bounds, dir, 2048);
            for (float aspect : {16.0f / 9.0f, 1.0f}) {
                const passes::ViewVolume v = passes::view_volume(s.camera, aspect);
                const passes::ShadowFit view = passes::fit_directional_shadow_to_view(
                    s.scene.bounds, dir, v, v.znear, 0.0f, 2048);
                CHECK(view.view_proj == whole.view_proj);
            }
        }
    }
}
