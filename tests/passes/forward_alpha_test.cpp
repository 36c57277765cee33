// PBRForward's alpha modes and sidedness: MASK discards below the cutoff, BLEND composites
// over the opaque image back to front whatever the scene order, single-sided back faces are
// culled and double-sided ones shade with the normal turned towards the viewer.
#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

constexpr int kSize = 48;

Material emissive(glm::vec3 e, float alpha = 1.0f, AlphaMode mode = AlphaMode::Opaque) {
    Material m = test::flat_material(glm::vec3(0.0f), 0.0f, 1.0f);
    m.base_color_factor.a = alpha;
    m.emissive_factor = e;
    m.alpha_mode = mode;
    return m;
}

test::ForwardOptions unlit() {
    test::ForwardOptions o;
    o.shadows = false;
    o.forward_params = {{"ambient", 0.0f}, {"clear_color", glm::vec3(0.0f)}};
    return o;
}

void check_rgb(glm::vec4 got, glm::vec3 expect) {
    for (int c = 0; c < 3; ++c) {
        CAPTURE(c);
        // Unlit emissive values and 50 % blends of them (0.5, 0.25, 0.125) are exact on the
        // RGBA32F target: 1e-6 absolute for the shader's rounding (was epsilon(1e-3): ±1.5e-3).
        CHECK_ABS(got[c], expect[c], 1e-6);
    }
}

glm::mat4 at_z(float z) {
    return glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, z));
}

}  // namespace

TEST_CASE("PBRForward: alpha MASK discards below the cutoff") {
    test::GlErrorGuard guard;
    Scene s;
    TextureData t;
    t.source = "<alpha>";
    t.srgb = true;
    t.image.width = 2;
    t.image.height = 1;
    t.image.channels = 4;
    t.image.u8 = {255, 255, 255, 0, 255, 255, 255, 255};  // left texel transparent
    s.textures.push_back(t);
    Material m = emissive({0.5f, 0.5f, 0.5f}, 1.0f, AlphaMode::Mask);
    m.base_color.texture = 0;
    test::add_object(s, test::make_quad(2.0f, 2.0f), m, glm::mat4(1.0f));
    auto tf = test::make_frame(std::move(s), test::look_camera({0, 0, 3}, {0, 0, 0}, 1.0f, 10.0f),
                               {kSize, kSize});
    test::ForwardRun run(*tf, unlit());
    const auto left = test::project(*tf, {-0.8f, 0, 0}), right = test::project(*tf, {0.8f, 0, 0});
    REQUIRE(left);
    REQUIRE(right);
    check_rgb(run.pixel(left->x, left->y), glm::vec3(0.0f));
    check_rgb(run.pixel(right->x, right->y), glm::vec3(0.5f));
}

TEST_CASE("PBRForward: BLEND composites after opaque, back to front") {
    test::GlErrorGuard guard;
    Scene s;
    // Scene order: nearest blended quad first, so only sorting gets the order right.
    test::add_object(s, test::make_quad(1.0f, 1.0f), emissive({0, 1, 0}, 0.5f, AlphaMode::Blend),
                     at_z(0.5f));
    test::add_object(s, test::make_quad(1.5f, 1.5f), emissive({1, 0, 0}, 0.5f, AlphaMode::Blend),
                     at_z(0.0f));
    test::add_object(s, test::make_quad(3.0f, 3.0f), emissive({0, 0, 0.5f}), at_z(-1.0f));
    auto tf = test::make_frame(std::move(s), test::look_camera({0, 0, 3}, {0, 0, 0}, 1.0f, 10.0f),
                               {kSize, kSize});
    test::ForwardRun run(*tf, unlit());
    const int c = kSize / 2;
    // blue, then red at 50 %, then green at 50 %.
    check_rgb(run.pixel(c, c), {0.25f, 0.5f, 0.125f});
    // Where only the red quad covers the blue one.
    const auto red_only = test::project(*tf, {0.65f, 0.0f, 0.0f});
    REQUIRE(red_only);
    check_rgb(run.pixel(red_only->x, red_only->y), {0.5f, 0.0f, 0.25f});
}

TEST_CASE("PBRForward: single-sided back faces are culled, double-sided ones are shaded") {
    test::GlErrorGuard guard;
    for (bool double_sided : {false, true}) {
        CAPTURE(double_sided);
        Scene s;
        Material m = test::flat_material(glm::vec3(0.8f), 0.0f, 0.5f);
        m.double_sided = double_sided;
        test::add_object(s, test::make_quad(2.0f, 2.0f), m, glm::mat4(1.0f));  // faces +Z
        DirectionalLight l;
        l.direction = glm::vec3(0, 0, 1);  // shines on the back (-Z side)
        l.casts_shadow = false;
        s.lights = {l};
        // Seen from behind.
        auto tf = test::make_frame(
            std::move(s), test::look_camera({0, 0, -3}, {0, 0, 0}, 1.0f, 10.0f), {kSize, kSize});
        test::ForwardRun run(*tf, unlit());
        const glm::vec4 px = run.pixel(kSize / 2, kSize / 2);
        if (double_sided)
            CHECK(px.r > 0.1f);  // lit: the normal turned to the viewer and the light
        else
            CHECK(px.r == 0.0f);  // culled: the background
    }
}

namespace {
// Two quads in ONE mesh, the near one (z = 0.5, green) first in index order, the far one
// (z = 0, red) second: only depth writes inside the blended mesh can tell them apart.
MeshData near_then_far() {
    MeshData near = test::make_quad(1.0f, 1.0f), far = test::make_quad(1.5f, 1.5f);
    for (auto& v : near.vertices)
        v.position.z += 0.5f;
    const auto base = std::uint32_t(near.vertices.size());
    near.vertices.insert(near.vertices.end(), far.vertices.begin(), far.vertices.end());
    for (std::uint32_t i : far.indices)
        near.indices.push_back(base + i);
    near.local_bounds = compute_bounds(near.vertices);
    return near;
}
}  // namespace

TEST_CASE("PBRForward: a blended mesh writes depth (blend_depth_write), or blends every layer") {
    test::GlErrorGuard guard;
    for (bool depth_write : {true, false}) {
        CAPTURE(depth_write);
        Scene s;
        // Vertex order decides the colour within one mesh, so both quads share one material:
        // the near layer is told apart by coverage (the far quad is larger).
        test::add_object(s, near_then_far(), emissive({0, 1, 0}, 0.5f, AlphaMode::Blend),
                         glm::mat4(1.0f));
        test::add_object(s, test::make_quad(3.0f, 3.0f), emissive({0, 0, 0.5f}), at_z(-1.0f));
        auto tf = test::make_frame(
            std::move(s), test::look_camera({0, 0, 3}, {0, 0, 0}, 1.0f, 10.0f), {kSize, kSize});
        auto opts = unlit();
        opts.forward_params.emplace_back("blend_depth_write", depth_write);
        test::ForwardRun run(*tf, opts);
        const int c = kSize / 2;
        // Blue background; the near layer at 50 % over it, then (without depth writes) the far
        // layer at 50 % over that; with depth writes the far fragment fails the depth test.
        if (depth_write)
            check_rgb(run.pixel(c, c), {0.0f, 0.5f, 0.25f});
        else
            check_rgb(run.pixel(c, c), {0.0f, 0.75f, 0.125f});
        // Where only the far layer covers: 50 % over blue either way.
        const auto far_only = test::project(*tf, {0.65f, 0.0f, 0.0f});
        REQUIRE(far_only);
        check_rgb(run.pixel(far_only->x, far_only->y), {0.0f, 0.5f, 0.25f});
    }
}

TEST_CASE("PBRForward: blended draws are ordered by the view depth of their centroids") {
    // A is a long thin strip reaching from z = -2 to z = 1.6 whose triangles mostly lie far
    // away (its centroid is at z ≈ -1.4, its bounds' centre at z = -0.2); B is a small quad at
    // z = -0.6. By bounds centre, B would be drawn first (farther); by centroid (the Khronos
    // renderer's order), A is drawn first and B composites over it.
    test::GlErrorGuard guard;
    MeshData strip;
    const auto quad_at = [&](float z0, float z1) {
        const auto b = std::uint32_t(strip.vertices.size());
        for (const glm::vec3 p : {glm::vec3(-1, -1, z0), glm::vec3(1, -1, z1), glm::vec3(1, 1, z1),
                                  glm::vec3(-1, 1, z0)}) {
            Vertex v;
            v.position = p;
            v.normal = glm::vec3(0, 0, 1);
            strip.vertices.push_back(v);
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
            strip.indices.push_back(b + i);
    };
    for (int k = 0; k < 6; ++k)
        quad_at(-2.0f, -2.0f);  // six coincident far quads: the weight
    quad_at(1.6f, 1.6f);        // one near quad, off to the side below
    for (std::size_t i = strip.vertices.size() - 4; i < strip.vertices.size(); ++i)
        strip.vertices[i].position += glm::vec3(0.0f, -3.0f, 0.0f);
    strip.local_bounds = compute_bounds(strip.vertices);
    CHECK(mesh_centroid(strip).z == doctest::Approx((6 * -2.0 + 1.6) / 7));
    CHECK(strip.local_bounds.center().z == doctest::Approx(-0.2));
    Scene s;
    test::add_object(s, test::make_quad(0.5f, 0.5f), emissive({0, 1, 0}, 0.5f, AlphaMode::Blend),
                     at_z(-0.6f));
    test::add_object(s, std::move(strip), emissive({1, 0, 0}, 0.5f, AlphaMode::Blend),
                     glm::mat4(1.0f));
    auto tf = test::make_frame(std::move(s), test::look_camera({0, 0, 3}, {0, 0, 0}, 1.0f, 20.0f),
                               {kSize, kSize});
    test::ForwardRun run(*tf, unlit());
    const int c = kSize / 2;
    // Black background; red (A) at 50 %, then green (B) at 50 % over it. The bounds-centre
    // order would draw B first, and A's far quads behind it would then fail the depth test
    // (blended draws write depth): (0, 0.5, 0).
    check_rgb(run.pixel(c, c), {0.25f, 0.5f, 0.0f});
}
