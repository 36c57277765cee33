// Scene scale and position: the built-in scene scaled by 1e-3 and 1e3, and moved 1e4 units from
// the origin (camera and bounds with it). Shadows stay as right as at scale 1 because the light
// frusta and the camera's near/far follow the bounds: the mismatch against exact visibility
// stays within 1 percentage point of the scale-1 figure.
#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "tests/stability/stability_util.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::app::bench;

namespace {
BenchScene transformed(const glm::mat4& m, float scale) {
    BenchScene bs = builtin_scene();
    for (auto& inst : bs.scene.instances)
        inst.transform = m * inst.transform;
    bs.scene.update_bounds();
    bs.camera.position = glm::vec3(m * glm::vec4(bs.camera.position, 1.0f));
    bs.camera.target = glm::vec3(m * glm::vec4(bs.camera.target, 1.0f));
    bs.camera.znear *= scale;
    bs.camera.zfar *= scale;
    return bs;
}
double mismatch_of(BenchScene bs) {
    Renderer r(bs.scene, bs.camera);
    const graph::Extent size{192, 108};
    CHECK(stability::all_finite(stability::render_default(r, size)));
    return stability::realtime_vs_exact(r, size).percent;
}
}  // namespace

TEST_CASE("scene scale 1e-3, 1e3 and 1e4 units from the origin: shadows as right as at scale 1") {
    test::GlErrorGuard guard;
    const double base = mismatch_of(builtin_scene());
    MESSAGE("scale 1: " << base << "%");
    CHECK(base < 2.0);
    const struct {
        const char* name;
        glm::mat4 m;
        float scale;
    } cases[] = {
        {"scale 1e-3", glm::scale(glm::mat4(1.0f), glm::vec3(1e-3f)), 1e-3f},
        {"scale 1e3", glm::scale(glm::mat4(1.0f), glm::vec3(1e3f)), 1e3f},
        {"1e4 from the origin", glm::translate(glm::mat4(1.0f), glm::vec3(1e4f, 0.0f, -1e4f)),
         1.0f},
    };
    for (const auto& c : cases) {
        CAPTURE(c.name);
        const double m = mismatch_of(transformed(c.m, c.scale));
        MESSAGE(c.name << ": " << m << "%");
        CHECK(m < base + 1.0);
    }
}
