// A node whose transform mirrors (negative determinant: glTF's NegativeScaleTest) keeps its front
// faces: its triangles wind clockwise on screen, so GpuScene::draw flips glFrontFace for it.
// Without that, a single-sided mirrored surface is culled as a back face, and a double-sided one
// is shaded from behind (gl_FrontFacing false: its normal flipped away from the light).
#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

// Two 1×1 quads facing +Z side by side: the left one as modelled, the right one mirrored in x.
Scene mirrored_pair(bool double_sided) {
    Scene s;
    Material m = test::flat_material(glm::vec3(0.8f), 0.0f, 0.5f);
    m.double_sided = double_sided;
    test::add_object(s, test::make_quad(1.0f, 1.0f), m,
                     glm::translate(glm::mat4(1.0f), glm::vec3(-0.6f, 0.0f, 0.0f)));
    test::add_object(s, test::make_quad(1.0f, 1.0f), m,
                     glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.6f, 0.0f, 0.0f)),
                                glm::vec3(-1.0f, 1.0f, 1.0f)));
    DirectionalLight light;
    light.direction = glm::vec3(0.0f, 0.0f, -1.0f);  // from the camera's side
    light.intensity = 3.0f;
    light.casts_shadow = false;
    s.lights.push_back(light);
    return s;
}

}  // namespace

TEST_CASE("negative scale: a mirrored quad is drawn and shaded like its unmirrored twin") {
    test::GlErrorGuard guard;
    for (const bool double_sided : {false, true}) {
        CAPTURE(double_sided);
        const Camera cam = test::look_camera({0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, 0.0f});
        auto tf = test::make_frame(mirrored_pair(double_sided), cam, {96, 48});
        REQUIRE(tf->gpu->draws().size() == 2);
        CHECK_FALSE(tf->gpu->draws()[0].mirrored);
        CHECK(tf->gpu->draws()[1].mirrored);
        test::ForwardOptions o;
        o.shadows = false;
        test::ForwardRun run(*tf, o);
        const auto left = test::project(*tf, {-0.6f, 0.0f, 0.0f});
        const auto right = test::project(*tf, {0.6f, 0.0f, 0.0f});
        REQUIRE(left);
        REQUIRE(right);
        const glm::vec4 a = run.pixel(left->x, left->y), b = run.pixel(right->x, right->y);
        MESSAGE("unmirrored " << a.g << ", mirrored " << b.g);
        CHECK(a.g > 0.1f);  // lit head-on, far above the ambient term
        // The two sit symmetrically about the camera: the same light, view and normal, so the
        // same radiance up to float rounding in the interpolation (1e-4 relative).
        CHECK_REL(b.g, a.g, 1e-4f);
        CHECK(b.a == a.a);
    }
}
