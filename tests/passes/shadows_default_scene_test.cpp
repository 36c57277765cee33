// The default scene (spheres on a ground plane, key + fill lights) with default ShadowDepth and
// PBRForward params: every pixel whose shadow state is certain from geometry (ray against the
// analytic spheres) has the expected radiance — no acne on lit ground or lit sphere sides, no
// light leaking into contact shadows. Light elevations swept 10°..89° as well.
#include <cmath>

#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "tests/passes/test_scene.h"
#include "tests/support/brdf_reference.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
namespace ref = facet::passes::reference;

namespace {

struct Sphere {
    glm::vec3 c;
    float r;
    int material;
};

std::vector<Sphere> spheres_of(const Scene& s) {
    std::vector<Sphere> out;
    for (const auto& inst : s.instances) {
        if (s.meshes[std::size_t(inst.mesh)].name.rfind("sphere", 0) != 0) continue;
        out.push_back({glm::vec3(inst.transform[3]), glm::length(glm::vec3(inst.transform[0])),
                       s.meshes[std::size_t(inst.mesh)].material});
    }
    return out;
}

// Ray-sphere: nearest t > 0 or -1.
float ray_sphere(glm::vec3 o, glm::vec3 d, const Sphere& s) {
    const glm::vec3 oc = o - s.c;
    const float b = glm::dot(oc, d), c = glm::dot(oc, oc) - s.r * s.r, disc = b * b - c;
    if (disc < 0.0f) return -1.0f;
    const float q = std::sqrt(disc);
    if (-b - q > 1e-4f) return -b - q;
    if (-b + q > 1e-4f) return -b + q;
    return -1.0f;
}

// 1 shadowed by some sphere (ray passes `margin` inside it), 0 certainly clear, -1 unsure.
int sphere_shadow(glm::vec3 p, glm::vec3 to_light, const std::vector<Sphere>& spheres, float margin,
                  int skip = -1) {
    int state = 0;
    for (int i = 0; i < int(spheres.size()); ++i) {
        if (i == skip) continue;
        const Sphere& s = spheres[std::size_t(i)];
        const glm::vec3 oc = s.c - p;
        const float t = glm::dot(oc, to_light);
        if (t <= 0.0f) continue;
        const float dist = glm::length(oc - t * to_light);
        if (dist < s.r - margin) return 1;
        if (dist < s.r + margin) state = -1;
    }
    return state;
}

struct Tally {
    int checked = 0, wrong = 0, shadowed = 0;
    float worst = 0.0f;
};

Tally check_scene(test::TestFrame& tf, float tolerance) {
    test::ForwardRun run(tf, {});
    const auto spheres = spheres_of(tf.scene);
    const Material& ground = tf.scene.materials.back();
    const glm::vec3 eye = tf.frame.camera.position;
    Tally t;
    for (int y = 0; y < tf.size.height; ++y)
        for (int x = 0; x < tf.size.width; ++x) {
            const auto ray = test::pixel_ray(tf, x, y);
            float best = std::numeric_limits<float>::max();
            int hit_sphere = -1;
            for (int i = 0; i < int(spheres.size()); ++i) {
                const float ts = ray_sphere(ray.origin, ray.dir, spheres[std::size_t(i)]);
                if (ts > 0.0f && ts < best) {
                    best = ts;
                    hit_sphere = i;
                }
            }
            glm::vec3 p, n;
            const Material* mat = nullptr;
            if (hit_sphere >= 0) {
                const Sphere& s = spheres[std::size_t(hit_sphere)];
                p = ray.origin + best * ray.dir;
                n = glm::normalize(p - s.c);
                // Silhouettes: the tessellated mesh and the analytic sphere disagree there.
                if (glm::dot(n, -ray.dir) < 0.3f) continue;
                mat = &tf.scene.materials[std::size_t(s.material)];
                // Smooth spheres' highlights are too sharp for the analytic normal to stand in
                // for the 48-segment mesh's; their shadows are checked on the ground.
                if (mat->roughness_factor < 0.4f) continue;
            } else {
                if (ray.dir.y >= 0.0f) continue;
                p = ray.origin - ray.dir * (ray.origin.y / ray.dir.y);
                if (std::abs(p.x) > 4.9f || std::abs(p.z) > 3.4f) continue;
                // Skip pixels close to a sphere's outline (coverage differs).
                bool near_outline = false;
                for (const auto& s : spheres) {
                    const glm::vec3 oc = s.c - ray.origin;
                    const float tc = glm::dot(oc, ray.dir);
                    if (glm::length(oc - tc * ray.dir) < s.r * 1.08f && tc > 0.0f)
                        near_outline = true;
                }
                if (near_outline) continue;
                n = {0, 1, 0};
                mat = &ground;
            }
            const ref::BrdfInput m{glm::vec3(mat->base_color_factor), mat->metallic_factor,
                                   mat->roughness_factor};
            glm::vec3 expect = ref::ambient(0.03f, m.base_color, 1.0f);
            bool certain = true, any_shadow = false;
            for (const auto& l : tf.scene.lights) {
                const glm::vec3 to_light = -glm::normalize(l.direction);
                const float ndl = glm::dot(n, to_light);
                if (ndl <= 0.0f) continue;  // unlit side: nothing to compare for this light
                if (ndl < 0.25f) {
                    certain = false;  // the shadow terminator: self-shadowing there is expected
                    break;
                }
                const int s = sphere_shadow(p, to_light, spheres, 0.05f, hit_sphere);
                if (s < 0) {
                    certain = false;
                    break;
                }
                if (s == 1) {
                    any_shadow = true;
                    continue;
                }
                expect += ref::directional_radiance(m, n, glm::normalize(eye - p), l.direction,
                                                    l.color, l.intensity);
            }
            if (!certain) continue;
            const glm::vec3 got(run.pixel(x, y));
            float err = 0.0f;
            for (int k = 0; k < 3; ++k)
                err = std::max(err, std::abs(got[k] - expect[k]) / std::max(expect[k], 0.02f));
            ++t.checked;
            if (any_shadow) ++t.shadowed;
            t.worst = std::max(t.worst, err);
            if (err > tolerance) {
                ++t.wrong;
                if (t.wrong <= 5)
                    MESSAGE("pixel " << x << "," << y << (hit_sphere >= 0 ? " sphere" : " ground")
                                     << " rough " << mat->roughness_factor << " metal "
                                     << mat->metallic_factor << " shadowed " << any_shadow
                                     << ": got " << got.r << "," << got.g << "," << got.b
                                     << " expected " << expect.r << "," << expect.g << ","
                                     << expect.b);
            }
        }
    return t;
}

}  // namespace

TEST_CASE("default scene, default params: no acne, no peter-panning") {
    test::GlErrorGuard guard;
    Scene scene = make_default_scene();
    const Camera cam = scene.cameras[0];
    auto tf = test::make_frame(std::move(scene), cam, {128, 96});
    // Relative error; the spheres' analytic normals differ from the 48-segment mesh's by a
    // little, acne or a leak by an order of magnitude more.
    const Tally t = check_scene(*tf, 0.06f);
    MESSAGE("checked " << t.checked << " pixels (" << t.shadowed
                       << " in a sphere's shadow), worst relative error " << t.worst);
    CHECK(t.checked > 5000);
    CHECK(t.shadowed > 100);
    CHECK(t.wrong == 0);
}

TEST_CASE("default scene: no acne for a key light from 10° to 89° elevation") {
    test::GlErrorGuard guard;
    for (float elevation : {10.0f, 25.0f, 45.0f, 70.0f, 89.0f}) {
        CAPTURE(elevation);
        Scene scene = make_default_scene();
        scene.lights = {light_from_angles(-40.0f, elevation, 3.0f)};
        const Camera cam = scene.cameras[0];
        auto tf = test::make_frame(std::move(scene), cam, {128, 96});
        const Tally t = check_scene(*tf, 0.06f);
        CHECK(t.checked > 1000);
        CHECK(t.wrong == 0);
    }
}
