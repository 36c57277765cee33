// KHR_materials_anisotropy in PBRForward (FACET_ANISOTROPY): a sphere lit by a sun from the
// camera shows its highlight head-on; stretching the roughness along the tangent (the uv
// sphere's tangent runs along the equator, screen x at the centre) widens the highlight along x
// and not along y, and a rotation of 90° swaps the two. Strength 0 draws the plain program
// (bit-identical), a white metal under a uniform sky stays ≤ 1 + 2 % of the sky, and roughness
// 0 / 1 at strength 1 give no NaN.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "tests/passes/ibl_test_support.h"
#include "tests/passes/test_scene.h"

using namespace facet;

namespace {

constexpr int kSize = 96;

DirectionalLight make_sun(glm::vec3 travel, float lux) {
    DirectionalLight l;
    l.direction = glm::normalize(travel);
    l.intensity = lux;
    l.casts_shadow = false;
    return l;
}

struct Shot {
    std::vector<glm::vec3> rgb;
    bool finite = true;
};

// The unit sphere seen from +z at distance 4; `chain` null: no IBL (constant ambient).
Shot render(const test::IblChain* chain, const Material& mat,
            const std::vector<DirectionalLight>& lights) {
    const Camera cam = test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f, 40.0f);
    const graph::Extent size{kSize, kSize};
    Scene scene;
    scene.source = "<anisotropic sphere>";
    scene.lights = lights;
    test::add_object(scene, make_uv_sphere(1.0f, 192, 96), mat, glm::mat4(1.0f));
    auto frame = test::make_frame(std::move(scene), cam, size);
    test::PassHarness forward("PBRForward");
    if (chain) {
        forward.input("irradiance", chain->irradiance_view);
        forward.input("prefiltered", chain->prefiltered_view);
        forward.input("brdf_lut", chain->lut_view);
    }
    const auto& color =
        forward.output("color", {graph::Format::RGBA32F, size.width, size.height, 1, 1});
    forward.output("depth", {graph::Format::Depth32F, size.width, size.height, 1, 1});
    forward.run(frame->frame);
    const std::vector<float> px = test::read_rgba(color);
    Shot im;
    for (std::size_t k = 0; k + 3 < px.size(); k += 4) {
        const glm::vec3 c(px[k], px[k + 1], px[k + 2]);
        im.finite = im.finite && std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
        im.rgb.push_back(c);
    }
    return im;
}

// The highlight's extent (pixels) along x and y: the bounding box of the pixels above half of
// the brightest one, minus that of the unlit-by-specular floor (the dark metal has no diffuse).
struct Extent {
    int x = 0, y = 0;
    float peak = 0.0f;
};
Extent highlight(const Shot& im) {
    Extent e;
    for (const glm::vec3& c : im.rgb)
        e.peak = std::max(e.peak, c.g);
    int x0 = kSize, x1 = -1, y0 = kSize, y1 = -1;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            if (im.rgb[std::size_t(y * kSize + x)].g > 0.5f * e.peak) {
                x0 = std::min(x0, x);
                x1 = std::max(x1, x);
                y0 = std::min(y0, y);
                y1 = std::max(y1, y);
            }
    e.x = x1 - x0 + 1;
    e.y = y1 - y0 + 1;
    return e;
}

Material brushed(float strength, float rotation, float roughness) {
    Material m = test::flat_material(glm::vec3(0.9f), 1.0f, roughness);
    m.anisotropy_strength = strength;
    m.anisotropy_rotation = rotation;
    return m;
}

const std::vector<DirectionalLight> kHeadOn = {make_sun({0.0f, 0.0f, -1.0f}, 3.0f)};

}  // namespace

TEST_CASE("Anisotropy: strength 0 is bit-identical to the plain material") {
    test::GlErrorGuard guard;
    test::use_temp_cache("anisotropy-off");
    const std::vector<DirectionalLight> sun = {make_sun({-0.3f, -0.5f, -1.0f}, 2.0f)};
    const Material plain = test::flat_material(glm::vec3(0.7f, 0.3f, 0.2f), 0.3f, 0.4f);
    Material off = plain;
    off.anisotropy_rotation = 0.7f;
    CHECK_FALSE(off.uses_anisotropy());
    const Shot a = render(nullptr, plain, sun);
    const Shot b = render(nullptr, off, sun);
    float diff = 0.0f, lit = 0.0f;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        for (int ch = 0; ch < 3; ++ch) {
            diff = std::max(diff, std::abs(a.rgb[i][ch] - b.rgb[i][ch]));
            lit = std::max(lit, a.rgb[i][ch]);
        }
    std::printf("anisotropy off: strength 0 max diff %g (max radiance %.3f)\n", diff, lit);
    CHECK(lit > 0.1f);
    CHECK(diff == 0.0f);
}

TEST_CASE("Anisotropy: a strong anisotropy stretches the highlight along its direction; 90° swaps "
          "the axes") {
    test::GlErrorGuard guard;
    test::use_temp_cache("anisotropy-stretch");
    const Extent iso = highlight(render(nullptr, brushed(0.0f, 0.0f, 0.3f), kHeadOn));
    const Extent along = highlight(render(nullptr, brushed(0.8f, 0.0f, 0.3f), kHeadOn));
    const Extent turned = highlight(render(nullptr, brushed(0.8f, 1.5707963f, 0.3f), kHeadOn));
    std::printf(
        "anisotropy highlight extent (px, x by y): isotropic %d x %d, strength 0.8 %d x %d, "
        "rotated 90 deg %d x %d\n",
        iso.x, iso.y, along.x, along.y, turned.x, turned.y);
    // Isotropic: round (within a pixel).
    CHECK(std::abs(iso.x - iso.y) <= 1);
    // Along the tangent (screen x at the centre): at least twice as long as across, and longer
    // than the isotropic one.
    CHECK(along.x >= 2 * along.y);
    CHECK(along.x > iso.x + 4);
    // Turned by 90°: the same highlight along y (a pixel of rasterization either way).
    CHECK(turned.y >= 2 * turned.x);
    CHECK(std::abs(turned.y - along.x) <= 2);
    CHECK(std::abs(turned.x - along.y) <= 2);
}

TEST_CASE("Anisotropy: a white metal under a uniform sky stays within 1 + 2 % of the sky") {
    test::GlErrorGuard guard;
    test::use_temp_cache("anisotropy-furnace");
    test::IblChain chain("", "uniform", {});
    chain.run();
    const float sky = test::read_layers(chain.env_view)[0];
    REQUIRE(sky > 0.0f);
    for (const float r : {0.0f, 0.3f, 0.7f, 1.0f})
        for (const float a : {0.5f, 1.0f}) {
            CAPTURE(r);
            CAPTURE(a);
            Material m = brushed(a, 0.4f, r);
            m.base_color_factor = glm::vec4(1.0f);
            const Shot im = render(&chain, m, {});
            CHECK(im.finite);
            float top = 0.0f;
            for (const glm::vec3& c : im.rgb)
                top = std::max({top, c.r, c.g, c.b});
            std::printf("anisotropy furnace roughness %.1f strength %.1f: max %.4f of the sky\n", r,
                        a, top / sky);
            CHECK(top <= 1.02f * sky);
            CHECK(top >= 0.9f * sky);
        }
}

TEST_CASE("Anisotropy: roughness 0 and 1 at strength 1 stay finite (lights and IBL)") {
    test::GlErrorGuard guard;
    test::use_temp_cache("anisotropy-finite");
    test::IblChain chain("", "sky", {});
    chain.run();
    const std::vector<DirectionalLight> suns = {make_sun({0.0f, 0.0f, -1.0f}, 3.0f),
                                                make_sun({0.9f, -0.1f, -0.2f}, 3.0f)};
    for (const float r : {0.0f, 1.0f})
        for (const float metal : {0.0f, 1.0f}) {
            CAPTURE(r);
            CAPTURE(metal);
            Material m = brushed(1.0f, 0.0f, r);
            m.metallic_factor = metal;
            CHECK(render(&chain, m, suns).finite);
            CHECK(render(nullptr, m, suns).finite);
        }
}
