// PBRForward renders into whatever sample count its target has: at 4x MSAA the edges of a
// flat-shaded (emissive, unlit) quad take intermediate values after the resolve; at 1x every
// pixel is either the surface or the background.
#include <map>

#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

std::map<float, int> histogram(const test::ForwardRun& run) {
    std::map<float, int> h;
    const auto& px = run.pixels();
    for (std::size_t i = 0; i < px.size(); i += 4)
        ++h[px[i]];
    return h;
}

std::unique_ptr<test::TestFrame> quad_frame() {
    Scene s;
    Material m = test::flat_material(glm::vec3(0.0f), 0.0f, 1.0f);
    m.emissive_factor = glm::vec3(0.5f);
    // Rotated so that its edges cross pixels at every coverage.
    test::add_object(s, test::make_quad(1.6f, 1.6f), m,
                     glm::rotate(glm::mat4(1.0f), glm::radians(17.0f), glm::vec3(0, 0, 1)));
    return test::make_frame(std::move(s),
                            test::look_camera({0, 0, 3}, {0, 0, 0}, 1.0f, 10.0f, 45.0f), {48, 48});
}

test::ForwardOptions unlit(int samples) {
    test::ForwardOptions o;
    o.shadows = false;
    o.samples = samples;
    o.format = graph::Format::RGBA16F;
    o.forward_params = {{"ambient", 0.0f}, {"clear_color", glm::vec3(0.0f)}};
    return o;
}

}  // namespace

TEST_CASE("MSAA: edge pixels take intermediate values at 4x and only two values at 1x") {
    test::GlErrorGuard guard;
    auto tf = quad_frame();
    const auto one = histogram(test::ForwardRun(*tf, unlit(1)));
    CHECK(one.size() == 2);
    CHECK(one.count(0.0f) == 1);
    CHECK(one.count(0.5f) == 1);

    const auto four = histogram(test::ForwardRun(*tf, unlit(4)));
    int intermediate = 0;
    for (const auto& [v, n] : four) {
        // Every resolved value is k/4 of the surface: 0, 0.125, 0.25, 0.375, 0.5.
        const float k = v / 0.125f;
        CHECK(std::abs(k - std::round(k)) < 1e-3f);
        if (v > 0.0f && v < 0.5f) intermediate += n;
    }
    CHECK(four.size() >= 4);
    CHECK(intermediate > 40);  // the edges of the quad (about 4 × 35 pixels long)
}
