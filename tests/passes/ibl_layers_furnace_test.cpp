// White furnace for the layered lobes under image-based lighting (PBRForward's IBL variant with
// FACET_CLEARCOAT / FACET_SHEEN / FACET_SPECULAR_EXT): a uniform white sky on spheres. The coat
// over a white metal and a sheen over an albedo-0.8 dielectric reflect at most 1 + 2 % at every
// pixel (n·v from 1 down to grazing); a coat and sheen over a white dielectric never reflect more
// than that dielectric alone (the split sum with multiple scattering gives a white dielectric 1,
// tests/passes/ibl_furnace_test.cpp); ior 1 and 3, roughness 0
// and 1: finite.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "tests/passes/ibl_test_support.h"
#include "tests/passes/test_scene.h"

using namespace facet;

namespace {

struct Stats {
    float max = 0.0f;
    int pixels = 0;
    bool finite = true;
    std::vector<float> px;  // r per pixel, -1 off the sphere
};

Stats furnace(const test::IblChain& chain, const Material& mat) {
    const Camera cam = test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f, 40.0f);
    const graph::Extent size{48, 48};
    Scene scene;
    scene.source = "<layered furnace sphere>";
    test::add_object(scene, make_uv_sphere(1.0f, 96, 48), mat, glm::mat4(1.0f));
    auto frame = test::make_frame(std::move(scene), cam, size);
    test::PassHarness forward("PBRForward");
    forward.input("irradiance", chain.irradiance_view);
    forward.input("prefiltered", chain.prefiltered_view);
    forward.input("brdf_lut", chain.lut_view);
    const auto& color =
        forward.output("color", {graph::Format::RGBA32F, size.width, size.height, 1, 1});
    forward.output("depth", {graph::Format::Depth32F, size.width, size.height, 1, 1});
    forward.run(frame->frame);
    const std::vector<float> px = test::read_rgba(color);
    Stats s;
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const test::Ray ray = test::pixel_ray(*frame, x, y);
            const float b = glm::dot(ray.origin, ray.dir);
            const float disc = b * b - (glm::dot(ray.origin, ray.origin) - 1.0f);
            // Pixels whose centre is well inside the silhouette (edge pixels mix the background).
            if (disc <= 0.05f) {
                s.px.push_back(-1.0f);
                continue;
            }
            const std::size_t k = (std::size_t(y) * std::size_t(size.width) + std::size_t(x)) * 4;
            float m = 0.0f;
            for (int c = 0; c < 3; ++c) {
                s.finite = s.finite && std::isfinite(px[k + std::size_t(c)]) &&
                           px[k + std::size_t(c)] >= 0.0f;
                m = std::max(m, px[k + std::size_t(c)]);
            }
            s.max = std::max(s.max, m);
            s.px.push_back(m);
            ++s.pixels;
        }
    return s;
}

}  // namespace

TEST_CASE("IBL white furnace: clearcoat and sheen add no energy (<= 1 + 2 % over a base <= 1)") {
    test::GlErrorGuard guard;
    test::use_temp_cache("ibl-layers-furnace");
    test::IblChain chain("", "uniform", {});
    chain.run();

    for (const float r : {0.0f, 0.3f, 1.0f}) {
        CAPTURE(r);
        // Coat over a white metal.
        Material coat = test::flat_material(glm::vec3(1.0f), 1.0f, 0.5f);
        coat.clearcoat_factor = 1.0f;
        coat.clearcoat_roughness = r;
        const Stats a = furnace(chain, coat);
        // Sheen (white) over a dielectric of albedo 0.8, and coat + sheen + ior 1.3 over it.
        Material velvet = test::flat_material(glm::vec3(0.8f), 0.0f, 0.6f);
        velvet.sheen_color = glm::vec3(1.0f);
        velvet.sheen_roughness = r;
        const Stats b = furnace(chain, velvet);
        Material all = velvet;
        all.clearcoat_factor = 1.0f;
        all.clearcoat_roughness = r;
        all.ior = 1.3f;
        const Stats c = furnace(chain, all);
        std::printf(
            "IBL layered furnace r %.1f: coat over metal max %.4f, sheen over 0.8 dielectric %.4f, "
            "coat + sheen %.4f (%d px)\n",
            r, a.max, b.max, c.max, a.pixels);
        for (const Stats* s : {&a, &b, &c}) {
            CHECK(s->finite);
            CHECK(s->pixels > 500);
            CHECK(s->max <= 1.02f);
        }
    }

    // Over a white dielectric (at ior 1, 1.5 and 3): no pixel above the same dielectric without
    // the lobes (2 % for the table lookups).
    for (const float ior : {1.0f, 1.5f, 3.0f}) {
        Material white = test::flat_material(glm::vec3(1.0f), 0.0f, 0.5f);
        white.ior = ior;
        const Stats plain = furnace(chain, white);
        Material m = white;
        m.sheen_color = glm::vec3(1.0f);
        m.sheen_roughness = 0.5f;
        m.clearcoat_factor = 1.0f;
        m.clearcoat_roughness = 0.2f;
        const Stats s = furnace(chain, m);
        CAPTURE(ior);
        CHECK(s.finite);
        CHECK(plain.finite);
        int above = 0;
        for (std::size_t i = 0; i < s.px.size(); ++i)
            if (s.px[i] >= 0.0f && plain.px[i] >= 0.0f &&
                s.px[i] > std::max(1.0f, plain.px[i]) * 1.02f)
                ++above;
        std::printf("IBL layered furnace over a white dielectric, ior %.1f: max %.4f (without the "
                    "lobes %.4f), "
                    "%d px above\n",
                    ior, s.max, plain.max, above);
        CHECK(above == 0);
    }
}
