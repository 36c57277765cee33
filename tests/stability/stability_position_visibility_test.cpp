// core/raytrace position_visibility: the exact reference for point and spot lights. A shadow ray
// runs from the surface to the light's position and no further: an occluder between the point
// and the light shadows it, one beside the segment or beyond the light does not.
#include <vector>

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "bench/lib/bench_measure.h"
#include "core/raytrace/ray_scene.h"
#include "core/raytrace/visibility.h"
#include "core/scene/default_scene.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

// A 1 × 1 horizontal quad (both sides block rays) centred at `at`.
Scene occluder_scene(const std::vector<glm::vec3>& quads) {
    Scene s;
    MeshData q = make_ground_plane(1.0f, 1.0f, 1.0f);
    q.material = 0;
    s.meshes.push_back(q);
    s.materials.push_back(Material{});
    for (const glm::vec3& at : quads) {
        MeshInstance inst;
        inst.transform = glm::translate(glm::mat4(1.0f), at);
        s.instances.push_back(inst);
    }
    s.update_bounds();
    return s;
}

std::vector<std::uint8_t> trace(const rt::RayScene& rs, const std::vector<glm::vec3>& points,
                                glm::vec3 normal, glm::vec3 light) {
    std::vector<glm::vec4> pos, nrm;
    for (const glm::vec3& p : points) {
        pos.emplace_back(p, 1.0f);
        nrm.emplace_back(normal, 0.0f);
    }
    std::vector<std::uint8_t> out(points.size(), 7);
    rt::VisibilityScratch scratch;
    rt::position_visibility(rs, pos, nrm, light, 1e-4f, out, scratch, 1);
    return out;
}

}  // namespace

TEST_CASE("position visibility: an occluder between the point and the light shadows it, one beside "
          "does not") {
    // The occluder at y = 1 over x in [-0.5, 0.5]; the light at (0, 2, 0); receivers at y = 0.
    const rt::RayScene rs(occluder_scene({{0.0f, 1.0f, 0.0f}}));
    const glm::vec3 light(0.0f, 2.0f, 0.0f);
    // Directly below (segment through the quad's centre), and x = 0.9: the segment from
    // (0.9, 0) to (0, 2) crosses y = 1 at x = 0.45, still on the quad. x = 1.1 crosses at 0.55,
    // past its edge: lit. x = 3 (far beside): lit.
    const auto v =
        trace(rs, {{0, 0, 0}, {0.9f, 0, 0}, {1.1f, 0, 0}, {3.0f, 0, 0}}, {0, 1, 0}, light);
    CHECK(v[0] == rt::kShadowed);
    CHECK(v[1] == rt::kShadowed);
    CHECK(v[2] == rt::kLit);
    CHECK(v[3] == rt::kLit);
}

TEST_CASE(
    "position visibility: the ray stops at the light, so an occluder beyond it casts nothing") {
    // The light below the quad (y = 0.5 < 1): a receiver at y = 0 sees it; a directional light
    // from the same direction would be blocked by the quad.
    const rt::RayScene rs(occluder_scene({{0.0f, 1.0f, 0.0f}}));
    const auto v = trace(rs, {{0, 0, 0}, {0.3f, 0, 0.2f}}, {0, 1, 0}, {0.0f, 0.5f, 0.0f});
    CHECK(v[0] == rt::kLit);
    CHECK(v[1] == rt::kLit);
    std::vector<glm::vec4> pos{{0, 0, 0, 1}}, nrm{{0, 1, 0, 0}};
    std::vector<std::uint8_t> dir_out(1, 7);
    rt::VisibilityScratch scratch;
    rt::directional_visibility(rs, pos, nrm, {0, -1, 0}, 1e-4f, dir_out, scratch, 1);
    CHECK(dir_out[0] == rt::kShadowed);
}

TEST_CASE("position visibility: facing away, background and a sample at the light") {
    const rt::RayScene rs(occluder_scene({{5.0f, 1.0f, 5.0f}}));
    std::vector<glm::vec4> pos{{0, 0, 0, 1}, {0, 0, 0, 0}, {0, 2, 0, 1}, {1, 0, 0, 1}};
    std::vector<glm::vec4> nrm{{0, -1, 0, 0}, {0, 1, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}};
    std::vector<std::uint8_t> out(pos.size(), 7);
    rt::VisibilityScratch scratch;
    const std::size_t traced =
        rt::position_visibility(rs, pos, nrm, {0, 2, 0}, 1e-4f, out, scratch, 1);
    CHECK(out[0] == rt::kShadowed);  // normal points away from the light: no direct light
    CHECK(out[1] == rt::kLit);       // background
    CHECK(out[2] == rt::kLit);       // at the light itself
    CHECK(out[3] == rt::kLit);       // degenerate normal: lifted towards the light, nothing between
    CHECK(traced == 1);              // only sample 3 needs a ray
    std::vector<std::uint8_t> short_out(1);
    CHECK_THROWS_AS(rt::position_visibility(rs, pos, nrm, {0, 2, 0}, 1e-4f, short_out, scratch, 1),
                    std::invalid_argument);
}

TEST_CASE("ReferenceShadow: a point light's exact shadow is the occluder projected from the "
          "light's position") {
    // A 1 × 1 quad at y = 1 over an 8 × 8 ground, a point light at (0, 2, 0): its exact shadow on
    // the ground is the quad scaled 2× about the light's foot, |x|, |z| < 1 (a directional light
    // straight down would give |x|, |z| < 0.5). A camera straight above sees the ground at
    // x = 0.75 (the quad covers |x| < 0.5 there, seen from y = 10) and beyond the shadow at 1.25.
    test::GlErrorGuard guard;
    Scene scene = occluder_scene({{0.0f, 1.0f, 0.0f}});
    MeshData ground = make_ground_plane(8.0f, 8.0f, 1.0f);
    ground.material = 0;
    scene.meshes.push_back(ground);
    MeshInstance gi;
    gi.mesh = 1;
    scene.instances.push_back(gi);
    Light point;
    point.type = LightType::Point;
    point.position = {0.0f, 2.0f, 0.0f};
    point.intensity = 10.0f;
    scene.lights.push_back(point);
    scene.update_bounds();
    Camera cam;
    cam.position = {0.0f, 10.0f, 0.0f};
    cam.target = {0.0f, 0.0f, 0.0f};
    cam.up = {0.0f, 0.0f, -1.0f};
    cam.yfov = glm::radians(30.0f);
    cam.znear = 1.0f;
    cam.zfar = 20.0f;
    const int size = 128;
    app::bench::Renderer r(scene, cam);
    const std::vector<Image> vis = app::bench::reference_visibility(r, {size, size});
    REQUIRE(vis.size() == 1);
    const glm::mat4 vp = cam.projection(1.0f) * cam.view();
    auto at = [&](glm::vec3 p) {  // visibility at the pixel showing world point p
        const glm::vec4 c = vp * glm::vec4(p, 1.0f);
        const int x = int((c.x / c.w * 0.5f + 0.5f) * float(size));
        const int y = int((0.5f - c.y / c.w * 0.5f) * float(size));  // rows top to bottom
        return vis[0].f32[std::size_t(y) * std::size_t(size) + std::size_t(x)];
    };
    for (const glm::vec3 p : {glm::vec3(0.75f, 0, 0), glm::vec3(-0.75f, 0, 0),
                              glm::vec3(0, 0, 0.8f), glm::vec3(0.7f, 0, -0.7f)}) {
        CAPTURE(p.x);
        CAPTURE(p.z);
        CHECK(at(p) == 0.0f);
    }
    for (const glm::vec3 p :
         {glm::vec3(1.25f, 0, 0), glm::vec3(0, 0, -1.3f), glm::vec3(2.5f, 0, 2.5f)}) {
        CAPTURE(p.x);
        CAPTURE(p.z);
        CHECK(at(p) == 1.0f);
    }
}
