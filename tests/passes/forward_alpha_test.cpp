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

glm::mat4 at_z(float z) { return glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, z)); }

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
    auto tf = test::make_frame(std::move(s), test::look_camera({0, 0, 3}, {0, 0, 0}, 1.0f, 10.0f), {kSize, kSize});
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
    test::add_object(s, test::make_quad(1.0f, 1.0f), emissive({0, 1, 0}, 0.5f, AlphaMode::Blend), at_z(0.5f));
    test::add_object(s, test::make_quad(1.5f, 1.5f), emissive({1, 0, 0}, 0.5f, AlphaMode::Blend), at_z(0.0f));
    test::add_object(s, test::make_quad(3.0f, 3.0f), emissive({0, 0, 0.5f}), at_z(-1.0f));
    auto tf = test::make_frame(std::move(s), test::look_camera({0, 0, 3}, {0, 0, 0}, 1.0f, 10.0f), {kSize, kSize});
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
        auto tf = test::make_frame(std::move(s), test::look_camera({0, 0, -3}, {0, 0, 0}, 1.0f, 10.0f),
                                   {kSize, kSize});
        test::ForwardRun run(*tf, unlit());
        const glm::vec4 px = run.pixel(kSize / 2, kSize / 2);
        if (double_sided) CHECK(px.r > 0.1f);  // lit: the normal turned to the viewer and the light
        else CHECK(px.r == 0.0f);              // culled: the background
    }
}
