// The built-in scene and the Scene helpers: counts, bounds, lights, cameras, tangent frames.
#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/scene/default_scene.h"
#include "core/scene/tangents.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/tolerance.h"

using namespace facet;

TEST_CASE("default scene: counts, materials and bounds") {
    const Scene s = make_default_scene();
    CHECK(s.source == "<built-in>");
    CHECK(s.meshes.size() == 13);
    CHECK(s.materials.size() == 13);
    CHECK(s.instances.size() == 13);
    CHECK(s.cameras.size() == 1);
    CHECK(s.textures.empty());
    REQUIRE(s.lights.size() == 2);
    CHECK(s.shadow_light_count() == 2);
    CHECK(s.shadow_light_indices() == std::vector<int>{0, 1});

    const std::size_t sphere_tris = s.meshes[0].indices.size() / 3;
    CHECK(sphere_tris == 48 * 24 * 2 - 2 * 48);  // quads minus one triangle per pole quad
    CHECK(s.triangle_count() == 12 * sphere_tris + 2);

    for (int row = 0; row < 2; ++row)
        for (int i = 0; i < kDefaultSceneSpheresPerRow; ++i) {
            const Material& m = s.materials[std::size_t(row * kDefaultSceneSpheresPerRow + i)];
            CHECK(m.metallic_factor == (row == 0 ? 0.0f : 1.0f));
            CHECK_REL(m.roughness_factor, float(i) / 5.0f, 1e-6);
            CHECK(s.meshes[std::size_t(row * 6 + i)].material == row * 6 + i);
        }
    CHECK(s.materials.back().name == "ground");
    CHECK(s.meshes.back().material == 12);

    // Ground 10 x 7 at y = 0; spheres of radius 0.4 resting on it. Float rounding of the
    // sphere's sin/cos and the instance transforms: 1e-6 relative, 1e-6 absolute at y = 0
    // (was the default Approx, and epsilon(1e-5) at 0).
    CHECK_REL(s.bounds.min.x, -5.0, 1e-6);
    CHECK_REL(s.bounds.max.x, 5.0, 1e-6);
    CHECK_REL(s.bounds.min.z, -3.5, 1e-6);
    CHECK_REL(s.bounds.max.z, 3.5, 1e-6);
    CHECK_ABS(s.bounds.min.y, 0.0, 1e-6);
    CHECK_REL(s.bounds.max.y, 0.8, 1e-6);
    const Bounds b0 = s.instance_bounds(s.instances[0]);
    CHECK_ABS(b0.min.y, 0.0, 1e-6);
    CHECK_REL(b0.extent().x, 0.8, 1e-6);
    CHECK(test::bad_frames(s) == 0);
}

TEST_CASE("default scene: both lights cast their sphere shadows onto the ground, apart") {
    const Scene s = make_default_scene();
    const float half_x = 5.0f, half_z = 3.5f;
    std::vector<glm::vec2> hits;
    for (const auto& l : s.lights) {
        CHECK(l.direction.y < -0.3f);  // high enough for short shadows
        CHECK_REL(glm::length(l.direction), 1.0, 1e-6);
        for (std::size_t i = 0; i < 12; ++i) {
            const glm::vec3 c = glm::vec3(s.instances[i].transform[3]);
            // Where the shadow of the sphere's centre falls on y = 0.
            const glm::vec3 p = c + l.direction * (c.y / -l.direction.y);
            CHECK(std::abs(p.x) < half_x);
            CHECK(std::abs(p.z) < half_z);
        }
        const glm::vec3 c = glm::vec3(s.instances[0].transform[3]);
        const glm::vec3 p = c + l.direction * (c.y / -l.direction.y);
        hits.push_back(glm::vec2(p.x, p.z));
    }
    // The two shadows of one sphere do not coincide (they fall to different sides).
    CHECK(glm::length(hits[0] - hits[1]) > 0.3f);
    CHECK(s.lights[0].intensity == 3.0f);  // set, not computed
    CHECK(s.lights[1].intensity == 1.0f);
    CHECK(s.lights[0].name == "key");
    CHECK(s.lights[1].name == "fill");
}

TEST_CASE("light_from_angles: azimuth about +Y from +Z, elevation above the horizon") {
    auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-5f; };
    CHECK(near(light_from_angles(0, 0, 1).direction, {0, 0, -1}));   // arrives from +Z
    CHECK(near(light_from_angles(90, 0, 1).direction, {-1, 0, 0}));  // arrives from +X
    CHECK(near(light_from_angles(180, 0, 1).direction, {0, 0, 1}));
    CHECK(near(light_from_angles(0, 90, 1).direction, {0, -1, 0}));  // straight down
    const auto l = light_from_angles(30, 45, 2.5f, {1, 0.5f, 0.25f});
    CHECK_REL(l.direction.y, -std::sqrt(0.5), 1e-6);
    CHECK(l.intensity == 2.5f);
    CHECK(l.color == glm::vec3(1, 0.5f, 0.25f));
    CHECK(l.casts_shadow);
}

TEST_CASE("orbit_camera frames the bounds and fits near/far to them") {
    Bounds b;
    b.extend(glm::vec3(-1, 0, -2));
    b.extend(glm::vec3(3, 2, 2));
    const float r = b.radius();
    const Camera c = orbit_camera(b, 0, 0, 3);
    CHECK(c.target == b.center());
    CHECK_REL(c.position.z, b.center().z + 3 * r, 1e-6);
    CHECK_REL(c.forward().z, -1.0, 1e-6);
    CHECK(c.znear > 0.0f);
    CHECK(c.znear <= 2 * r);
    CHECK(c.zfar >= 4 * r);
    CHECK(c.zfar < 5 * r);
    const Camera side = orbit_camera(b, 90, 0, 3);
    CHECK_REL(side.position.x, b.center().x + 3 * r, 1e-6);
    const Camera top = orbit_camera(b, 0, 60, 2);
    CHECK(top.position.y > b.center().y + r);
    // Inside the bounding sphere: near stays positive, far still covers the far side.
    const Camera inside = orbit_camera(b, 0, 0, 0.5f);
    CHECK(inside.znear > 0.0f);
    CHECK(inside.zfar >= 1.5f * r);

    // view/projection put the target at the centre of the screen, inside the depth range.
    const glm::vec4 clip = c.projection(16.0f / 9.0f) * c.view() * glm::vec4(c.target, 1);
    // NDC of the target: 0 up to float rounding of view × projection (a 1e-6 NDC offset is
    // 1/1000 of a pixel at 2000 px; was epsilon(1e-5)).
    CHECK_ABS(clip.x / clip.w, 0.0, 1e-6);
    CHECK_ABS(clip.y / clip.w, 0.0, 1e-6);
    CHECK(std::abs(clip.z / clip.w) < 1.0f);
    // Degenerate up (looking straight down) still gives a finite view.
    Camera down;
    down.position = {0, 5, 0};
    down.target = {0, 0, 0};
    const glm::mat4 v = down.view();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            CHECK(std::isfinite(v[i][j]));
}

TEST_CASE("generated tangents match the sphere's analytic frame") {
    MeshData analytic = make_uv_sphere(1.0f, 32, 16);
    MeshData gen = analytic;
    for (auto& v : gen.vertices)
        v.tangent = glm::vec4(0);
    const std::size_t fallbacks = generate_tangents(gen);
    CHECK(fallbacks == 2);  // the two pole vertices no triangle uses (first column of each pole)
    REQUIRE(gen.vertices.size() == analytic.vertices.size());  // no handedness splits
    int checked = 0;
    for (std::size_t i = 0; i < gen.vertices.size(); ++i) {
        const float y = analytic.vertices[i].position.y;
        if (std::abs(y) > 0.95f) continue;  // poles: the analytic frame is singular-ish
        CHECK(gen.vertices[i].tangent.w == analytic.vertices[i].tangent.w);
        CHECK(glm::dot(glm::vec3(gen.vertices[i].tangent),
                       glm::vec3(analytic.vertices[i].tangent)) > 0.98f);
        ++checked;
    }
    CHECK(checked > 300);
    CHECK(analytic.vertices[40].tangent.w == 1.0f);
}

namespace {
// A quad made of two triangles sharing an edge, whose uvs mirror across that edge (u runs
// 0 → 1 → 0): the two halves need opposite handedness.
MeshData mirrored_quad() {
    MeshData m;
    auto vtx = [](glm::vec3 p, glm::vec2 uv) {
        Vertex v;
        v.position = p;
        v.normal = {0, 0, 1};
        v.uv0 = v.uv1 = uv;
        return v;
    };
    m.vertices = {vtx({0, 0, 0}, {0, 1}), vtx({1, 0, 0}, {1, 1}), vtx({1, 1, 0}, {1, 0}),
                  vtx({0, 1, 0}, {0, 0}), vtx({2, 0, 0}, {0, 1}), vtx({2, 1, 0}, {0, 0})};
    // Left square (0,1,2,3) normal mapping; right square (1,4,5,2) mirrored in u. Shared: 1, 2.
    m.indices = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
    return m;
}
}  // namespace

TEST_CASE("tangents: mirrored uvs get opposite handedness, shared vertices are split") {
    MeshData m = mirrored_quad();
    CHECK(generate_tangents(m) == 0);
    CHECK(m.vertices.size() == 8);  // vertices 1 and 2 were split
    // Left half: T = +X, B = +Y (v grows downwards, so "up" is +Y), w = +1.
    const auto& left = m.vertices[m.indices[0]];
    CHECK(left.tangent.w == 1.0f);
    CHECK_REL(left.tangent.x, 1.0, 1e-6);
    // Right half: u decreases with x, so T = -X and w = -1 (B still +Y).
    const auto& right = m.vertices[m.indices[7]];
    CHECK(right.tangent.w == -1.0f);
    CHECK_REL(right.tangent.x, -1.0, 1e-6);
    for (std::size_t f = 0; f < 4; ++f) {
        const float w = m.vertices[m.indices[3 * f]].tangent.w;
        for (int c = 1; c < 3; ++c)
            CHECK(m.vertices[m.indices[3 * f + std::size_t(c)]].tangent.w == w);
        const glm::vec3 b = w * glm::cross(m.vertices[m.indices[3 * f]].normal,
                                           glm::vec3(m.vertices[m.indices[3 * f]].tangent));
        CHECK_REL(b.y, 1.0, 1e-6);
    }
}

TEST_CASE("tangents: degenerate uvs and zero normals stay finite") {
    MeshData m;
    Vertex a, b, c;
    a.position = {0, 0, 0};
    b.position = {1, 0, 0};
    c.position = {0, 1, 0};
    for (Vertex* v : {&a, &b, &c}) {
        v->normal = glm::vec3(0.0f);  // broken normals
        v->uv0 = glm::vec2(0.5f);     // all uvs equal: no gradient
    }
    b.normal = glm::vec3(std::nanf(""), 0, 0);
    m.vertices = {a, b, c};
    m.indices = {0, 1, 2};
    CHECK(repair_normals(m) == 3);
    for (const auto& v : m.vertices)
        CHECK_REL(v.normal.z, 1.0, 1e-6);

    CHECK(generate_tangents(m) == 3);
    Scene s;
    s.meshes.push_back(m);
    CHECK(test::bad_frames(s) == 0);
    // A triangle with zero area and a NaN uv.
    MeshData d;
    d.vertices = {a, a, a};
    d.vertices[1].uv0 = glm::vec2(std::nanf(""), 0);
    d.indices = {0, 1, 2};
    repair_normals(d);
    generate_tangents(d);
    for (const auto& v : d.vertices) {
        CHECK(std::isfinite(v.tangent.x));
        CHECK(std::isfinite(v.normal.y));
    }
}
