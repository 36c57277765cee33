// Vertex colours (glTF COLOR_0) multiply the base colour in PBRForward, alpha included: MASK
// discards where the vertex alpha takes coverage below the cutoff, in the forward image and in
// the shadow map. Meshes without colours read white (the attribute array is disabled for them).
#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

constexpr int kSize = 48;

MeshData colored_quad(float size, glm::vec4 color) {
    MeshData m = test::make_quad(size, size);
    m.colors.assign(m.vertices.size(), color);
    return m;
}

glm::mat4 at_x(float x) {
    return glm::translate(glm::mat4(1.0f), glm::vec3(x, 0, 0));
}

// No lights, ambient 1: the image is base colour × vertex colour exactly (no specular term).
test::ForwardOptions ambient_only() {
    test::ForwardOptions o;
    o.shadows = false;
    o.forward_params = {{"ambient", 1.0f}, {"clear_color", glm::vec3(0.0f)}};
    return o;
}

}  // namespace

TEST_CASE("PBRForward: a vertex colour multiplies the base colour, a mesh without reads white") {
    test::GlErrorGuard guard;
    Scene s;
    const Material white = test::flat_material(glm::vec3(1.0f), 0.0f, 1.0f);
    // The plain quad comes first in scene order: GpuScene puts coloured meshes first in the
    // vertex buffer, and the plain one must still read (1, 1, 1, 1) after a coloured draw.
    test::add_object(s, test::make_quad(1.0f, 1.0f), white, at_x(0.75f));
    test::add_object(s, colored_quad(1.0f, {0.5f, 0.25f, 1.0f, 1.0f}), white, at_x(-0.75f));
    test::add_object(s, test::make_quad(1.0f, 1.0f), white,
                     glm::translate(glm::mat4(1.0f), {0, 1.0f, 0}));
    auto tf = test::make_frame(std::move(s), test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f),
                               {kSize, kSize});
    test::ForwardRun run(*tf, ambient_only());
    const auto colored = test::project(*tf, {-0.75f, 0, 0}),
               plain = test::project(*tf, {0.75f, 0, 0}), plain2 = test::project(*tf, {0, 1.0f, 0});
    REQUIRE(colored);
    REQUIRE(plain);
    REQUIRE(plain2);
    const glm::vec4 c = run.pixel(colored->x, colored->y), p = run.pixel(plain->x, plain->y),
                    p2 = run.pixel(plain2->x, plain2->y);
    REQUIRE(p.r > 0.5f);  // the plain quad is drawn and lit by the ambient term
    // Same surface, same light: the ratio is the vertex colour (1e-6: float rounding only).
    CHECK_ABS(c.r, 0.5f * p.r, 1e-6);
    CHECK_ABS(c.g, 0.25f * p.g, 1e-6);
    CHECK_ABS(c.b, p.b, 1e-6);
    for (int k = 0; k < 3; ++k)
        CHECK_ABS(p2[k], p[k], 1e-6);
}

TEST_CASE("PBRForward: alpha MASK discards where the vertex alpha is below the cutoff") {
    test::GlErrorGuard guard;
    Scene s;
    Material m = test::flat_material(glm::vec3(1.0f), 0.0f, 1.0f);
    m.alpha_mode = AlphaMode::Mask;
    m.alpha_cutoff = 0.5f;
    test::add_object(s, colored_quad(1.0f, {1, 1, 1, 0.25f}), m, at_x(-0.75f));
    test::add_object(s, colored_quad(1.0f, {1, 1, 1, 0.75f}), m, at_x(0.75f));
    auto tf = test::make_frame(std::move(s), test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f),
                               {kSize, kSize});
    test::ForwardRun run(*tf, ambient_only());
    const auto below = test::project(*tf, {-0.75f, 0, 0}),
               above = test::project(*tf, {0.75f, 0, 0});
    REQUIRE(below);
    REQUIRE(above);
    const glm::vec4 b = run.pixel(below->x, below->y), a = run.pixel(above->x, above->y);
    for (int k = 0; k < 3; ++k)
        CHECK(b[k] == 0.0f);  // discarded: the clear colour
    CHECK(a.r > 0.5f);
}

TEST_CASE("ShadowDepth: a MASK quad whose vertex alpha is below the cutoff casts no shadow") {
    test::GlErrorGuard guard;
    DirectionalLight sun;
    sun.direction = glm::normalize(glm::vec3(0.0f, -1.0f, -0.2f));
    sun.intensity = 3.0f;
    auto shade_under = [&](float vertex_alpha) {
        Scene s = test::plane_and_box_scene({sun}, false);
        Material m = test::flat_material(glm::vec3(1.0f), 0.0f, 1.0f);
        m.alpha_mode = AlphaMode::Mask;
        m.double_sided = true;
        // A horizontal 2 × 2 roof at y = 1 over the origin.
        const glm::mat4 roof = glm::rotate(glm::translate(glm::mat4(1.0f), {0, 1, 0}),
                                           glm::radians(-90.0f), glm::vec3(1, 0, 0));
        test::add_object(s, colored_quad(2.0f, {1, 1, 1, vertex_alpha}), m, roof);
        auto tf = test::make_frame(
            std::move(s), test::look_camera({0, 0.5f, 4}, {0, 0, 0}, 0.1f, 20.0f), {kSize, kSize});
        test::ForwardOptions o;
        o.forward_params = {{"ambient", 0.0f}};
        test::ForwardRun run(*tf, o);
        // Ground right under the roof's centre, seen below its front edge.
        const auto px = test::project(*tf, {0, 0, 0.6f});
        REQUIRE(px);
        return run.pixel(px->x, px->y).r;
    };
    const float cut = shade_under(0.25f), solid = shade_under(0.75f);
    CHECK(solid < 0.05f * cut);  // the opaque roof shadows the ground
    CHECK(cut > 0.1f);           // the cut-out one lets the sun through
}
