// PBRForward against the CPU BRDF: a flat-lit sphere's pixels match tests/support/brdf_reference.h
// (itself pinned to published values in brdf_reference_test.cpp) within 1e-4 (relative above
// 1), no NaN/Inf over a roughness × metallic × light sweep.
#include <cmath>

#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "tests/passes/test_scene.h"
#include "tests/support/brdf_reference.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
namespace ref = facet::passes::reference;

namespace {

struct Hit {
    glm::vec3 position, normal;
};

// Nearest hit of a ray with the mesh's triangles; the normal interpolated with the hit's
// barycentrics (what perspective-correct interpolation gives the fragment).
std::optional<Hit> intersect(const MeshData& mesh, const glm::mat4& model, const test::Ray& ray) {
    float best = std::numeric_limits<float>::max();
    std::optional<Hit> hit;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[i]];
        const Vertex& b = mesh.vertices[mesh.indices[i + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[i + 2]];
        const glm::vec3 p0(model * glm::vec4(a.position, 1)), p1(model * glm::vec4(b.position, 1)),
            p2(model * glm::vec4(c.position, 1));
        const glm::vec3 e1 = p1 - p0, e2 = p2 - p0, pv = glm::cross(ray.dir, e2);
        const float det = glm::dot(e1, pv);
        if (std::abs(det) < 1e-12f) continue;
        const float inv = 1.0f / det;
        const glm::vec3 tv = ray.origin - p0;
        const float u = glm::dot(tv, pv) * inv;
        if (u < 0.0f || u > 1.0f) continue;
        const glm::vec3 qv = glm::cross(tv, e1);
        const float v = glm::dot(ray.dir, qv) * inv;
        if (v < 0.0f || u + v > 1.0f) continue;
        const float t = glm::dot(e2, qv) * inv;
        if (t <= 0.0f || t >= best) continue;
        best = t;
        const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(model)));
        const glm::vec3 n = nm * ((1.0f - u - v) * a.normal + u * b.normal + v * c.normal);
        hit = Hit{ray.origin + t * ray.dir, glm::normalize(n)};
    }
    return hit;
}

Scene sphere_scene(const Material& m, const std::vector<DirectionalLight>& lights,
                   int segments = 96) {
    Scene s;
    s.source = "<test sphere>";
    test::add_object(s, make_uv_sphere(1.0f, segments, segments / 2), m, glm::mat4(1.0f));
    s.lights = lights;
    for (auto& l : s.lights)
        l.casts_shadow = false;
    return s;
}

}  // namespace

TEST_CASE("PBRForward: a flat-lit sphere matches the CPU BRDF within 1e-4") {
    test::GlErrorGuard guard;
    struct Case {
        glm::vec3 base;
        float metallic, roughness;
    };
    const Case cases[] = {{{0.8f, 0.3f, 0.2f}, 0.0f, 0.5f},
                          {{0.9f, 0.7f, 0.4f}, 1.0f, 0.35f},
                          {{0.2f, 0.5f, 0.9f}, 0.0f, 1.0f},
                          {{0.6f, 0.6f, 0.6f}, 0.5f, 0.7f},
                          {{1.0f, 1.0f, 1.0f}, 0.0f, 0.25f}};
    DirectionalLight key;
    key.direction = glm::normalize(glm::vec3(-0.4f, -0.5f, -0.75f));
    key.color = {1.0f, 0.95f, 0.9f};
    key.intensity = 3.0f;
    DirectionalLight fill;
    fill.direction = glm::normalize(glm::vec3(0.8f, -0.2f, -0.3f));
    fill.color = {0.8f, 0.9f, 1.0f};
    fill.intensity = 1.0f;
    const Camera cam = test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f, 40.0f);
    const float ambient = 0.03f;
    for (const Case& c : cases) {
        CAPTURE(c.metallic);
        CAPTURE(c.roughness);
        const Material mat = test::flat_material(c.base, c.metallic, c.roughness);
        auto tf = test::make_frame(sphere_scene(mat, {key, fill}), cam, {96, 96});
        test::ForwardOptions opt;
        opt.shadows = false;
        test::ForwardRun run(*tf, opt);
        int compared = 0;
        float worst = 0.0f;
        for (int y = 2; y < tf->size.height; y += 5)
            for (int x = 3; x < tf->size.width; x += 5) {
                const auto ray = test::pixel_ray(*tf, x, y);
                const auto hit = intersect(tf->scene.meshes[0], glm::mat4(1.0f), ray);
                const glm::vec4 got = run.pixel(x, y);
                if (!hit) continue;
                const glm::vec3 V = glm::normalize(cam.position - hit->position);
                if (glm::dot(hit->normal, V) < 0.25f) continue;  // silhouette: coverage may differ
                const ref::BrdfInput m{c.base, c.metallic, c.roughness};
                glm::vec3 expect = ref::ambient(ambient, c.base, 1.0f);
                for (const auto& l : tf->scene.lights)
                    expect += ref::directional_radiance(m, hit->normal, V, l.direction, l.color,
                                                        l.intensity);
                for (int k = 0; k < 3; ++k) {
                    // RGBA32F target: the GPU and the CPU differ by float rounding and the
                    // interpolated normal, 1.4e-5 at worst on llvmpipe. Was 1/255 (an 8-bit
                    // code, 0.4 %), which a 2 % error in a dark lobe could hide in.
                    const float tol = 1e-4f * std::max(1.0f, expect[k]);
                    const float err = std::abs(got[k] - expect[k]);
                    worst = std::max(worst, err / tol);
                    CAPTURE(x);
                    CAPTURE(y);
                    CHECK(err <= tol);
                }
                ++compared;
            }
        MESSAGE("compared " << compared << " pixels, worst error " << worst << " of the tolerance");
        CHECK(compared > 100);
    }
}

TEST_CASE("PBRForward: no NaN or Inf over roughness x metallic x grazing lights") {
    test::GlErrorGuard guard;
    const Camera cam = test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f, 40.0f);
    std::vector<DirectionalLight> lights(3);
    lights[0].direction = glm::vec3(-1, 0, 0);  // perpendicular to the view: grazing terminator
    lights[1].direction =
        glm::normalize(glm::vec3(0, 0, 1));     // from behind the sphere: rim at grazing V
    lights[2].direction = glm::vec3(0, 0, -1);  // from the camera: mirror highlight at N = V
    for (auto& l : lights)
        l.intensity = 20.0f;
    for (float metallic : {0.0f, 1.0f})
        for (float roughness : {0.0f, 0.001f, 0.045f, 0.2f, 0.6f, 1.0f}) {
            CAPTURE(metallic);
            CAPTURE(roughness);
            auto tf = test::make_frame(
                sphere_scene(test::flat_material(glm::vec3(1.0f), metallic, roughness), lights, 64),
                cam, {64, 64});
            test::ForwardOptions opt;
            opt.shadows = false;
            opt.format = graph::Format::RGBA16F;  // the default target format: must not overflow
            test::ForwardRun run(*tf, opt);
            int bad = 0, lit = 0;
            for (float v : run.pixels()) {
                if (!std::isfinite(v) || v < 0.0f) ++bad;
                if (v > 0.1f) ++lit;
            }
            CHECK(bad == 0);
            CHECK(lit > 100);
        }
}

// A perfect mirror (roughness 0) lit by a directional light reflects it into a delta: a
// rasterizer at 128 px sees at most a pixel or two lit where the normal is within a pixel's
// angle of the half vector, as the glTF formulas and the Khronos glTF Sample Renderer (no floor)
// give. Facet clamps roughness to BRDF_MIN_ROUGHNESS for fp32 safety; at the former floor (0.045)
// GGX's α²/δ⁴ tail lit a visible spot (MetalRoughSpheresNoTextures' roughness-0 row; 14 px
// above 0.25 here), at 0.025 it stays a few pixels (4 here).
TEST_CASE("PBRForward: a roughness-0 mirror sphere under a directional light shows no visible "
          "highlight spot") {
    test::GlErrorGuard guard;
    DirectionalLight key;
    key.direction = glm::normalize(glm::vec3(-0.3f, -0.4f, -1.0f));
    key.intensity = 3.0f;
    const Camera cam = test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f, 40.0f);
    auto tf =
        test::make_frame(sphere_scene(test::flat_material(glm::vec3(1.0f), 1.0f, 0.0f), {key}, 192),
                         cam, {128, 128});
    test::ForwardOptions opt;
    opt.shadows = false;
    opt.forward_params = {{"ambient", 0.0f}, {"clear_color", glm::vec3(0.0f)}};
    test::ForwardRun run(*tf, opt);
    int bright = 0, finite = 0;
    for (std::size_t i = 0; i < run.pixels().size(); i += 4) {
        if (std::isfinite(run.pixels()[i])) ++finite;
        if (run.pixels()[i] > 0.25f) ++bright;
    }
    MESSAGE(bright << " pixels above 0.25");
    CHECK(finite == 128 * 128);
    CHECK(bright >= 1);  // the highlight is there (at the pixel nearest the mirror direction)
    CHECK(bright <= 8);
}
