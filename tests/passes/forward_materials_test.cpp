// PBRForward's shading models besides metallic-roughness, against tests/support/brdf_reference.h:
// KHR_materials_pbrSpecularGlossiness (a dielectric with F0 = specular, roughness = 1 −
// glossiness, the diffuse colour as albedo), KHR_materials_unlit (base colour out, nothing lit),
// and the layered metallic mix at metallic 0.5. A quad at z = 0 facing the camera: every pixel's
// normal is +Z, so the CPU reference is exact but for float rounding.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

#include "tests/passes/test_scene.h"
#include "tests/support/brdf_reference.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
namespace ref = facet::passes::reference;

namespace {

constexpr int kSize = 40;
constexpr float kAmbient = 0.03f;

DirectionalLight light(glm::vec3 travel, glm::vec3 color, float lux) {
    DirectionalLight l;
    l.direction = glm::normalize(travel);
    l.color = color;
    l.intensity = lux;
    l.casts_shadow = false;
    return l;
}

const std::vector<DirectionalLight> kLights = {
    light({-0.3f, -0.4f, -0.85f}, {1.0f, 0.95f, 0.9f}, 3.0f),
    light({0.6f, 0.1f, -0.8f}, {0.8f, 0.9f, 1.0f}, 1.0f)};

test::ForwardOptions options(float ambient = kAmbient) {
    test::ForwardOptions o;
    o.shadows = false;
    o.forward_params = {{"ambient", ambient}, {"clear_color", glm::vec3(0.0f)}};
    return o;
}

Camera camera() {
    return test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f, 40.0f);
}

// A uniform 2 × 2 RGBA8 texture (every texel the same: any filter reads it exactly).
int add_texture(Scene& s, glm::u8vec4 rgba, bool srgb) {
    TextureData t;
    t.source = "<test texture>";
    t.srgb = srgb;
    t.image.width = 2;
    t.image.height = 2;
    t.image.channels = 4;
    for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 4; ++c)
            t.image.u8.push_back(rgba[c]);
    s.textures.push_back(std::move(t));
    return int(s.textures.size()) - 1;
}

float srgb_decode(std::uint8_t v) {
    const double c = v / 255.0;
    return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

// Compares every 4th pixel covering the quad with the reference for `m` (ambient × base colour
// + both lights) within `rel` relative (above 1; absolute below). 1e-4 for factors (RGBA32F
// target: float rounding only); textures add llvmpipe's 8-bit sRGB decode, up to 0.6 % off the
// exact curve. Returns the count.
int compare_quad(const test::TestFrame& tf, const test::ForwardRun& run, const ref::BrdfInput& m,
                 float rel = 1e-4f) {
    int compared = 0;
    const glm::vec3 N(0, 0, 1);
    for (int y = 2; y < kSize; y += 4)
        for (int x = 2; x < kSize; x += 4) {
            const test::Ray ray = test::pixel_ray(tf, x, y);
            const float t = -ray.origin.z / ray.dir.z;
            const glm::vec3 hit = ray.origin + t * ray.dir;
            if (std::abs(hit.x) > 0.95f || std::abs(hit.y) > 0.95f) continue;  // off or at the edge
            const glm::vec3 V = glm::normalize(camera().position - hit);
            glm::vec3 expect = ref::ambient(kAmbient, m.base_color, 1.0f);
            for (const auto& l : tf.scene.lights)
                expect += ref::directional_radiance(m, N, V, l.direction, l.color, l.intensity);
            const glm::vec4 got = run.pixel(x, y);
            CAPTURE(x);
            CAPTURE(y);
            for (int k = 0; k < 3; ++k)
                CHECK_ABS(got[k], expect[k], rel * std::max(1.0f, expect[k]));
            ++compared;
        }
    return compared;
}

}  // namespace

TEST_CASE(
    "PBRForward: specular-glossiness factors shade as F0 = specular, roughness = 1 - glossiness") {
    test::GlErrorGuard guard;
    Material mat;
    mat.shading = ShadingModel::SpecularGlossiness;
    mat.base_color_factor = {0.5f, 0.3f, 0.2f, 1.0f};  // diffuseFactor
    mat.specular_factor = {0.9f, 0.6f, 0.2f};
    mat.glossiness_factor = 0.7f;
    mat.metallic_factor = 1.0f;  // must be ignored by a specular-glossiness material
    Scene s;
    test::add_object(s, test::make_quad(2.0f, 2.0f), mat, glm::mat4(1.0f));
    s.lights = kLights;
    auto tf = test::make_frame(std::move(s), camera(), {kSize, kSize});
    test::ForwardRun run(*tf, options());
    ref::BrdfInput m{{0.5f, 0.3f, 0.2f}, 0.0f, 0.3f};
    m.f0_dielectric = {0.9f, 0.6f, 0.2f};
    CHECK(compare_quad(*tf, run, m) > 30);
    // Not the metallic-roughness reading of the same numbers (a grey 0.04 F0): the red F0 of 0.9
    // takes most of the red diffuse (1 − F) and shows in the highlight.
    const glm::vec4 centre = run.pixel(kSize / 2, kSize / 2);
    const ref::BrdfInput plain{{0.5f, 0.3f, 0.2f}, 0.0f, 0.3f};
    const glm::vec3 V(0, 0, 1), N(0, 0, 1);
    glm::vec3 as_mr = ref::ambient(kAmbient, plain.base_color, 1.0f);
    for (const auto& l : kLights)
        as_mr += ref::directional_radiance(plain, N, V, l.direction, l.color, l.intensity);
    MESSAGE("centre red: specular-glossiness " << centre.r << ", read as metallic-roughness "
                                               << as_mr.r);
    CHECK(std::abs(centre.r - as_mr.r) > 0.05f);
}

TEST_CASE("PBRForward: specular-glossiness textures (sRGB specular, linear glossiness) and diffuse "
          "alpha") {
    test::GlErrorGuard guard;
    Scene s;
    Material mat;
    mat.shading = ShadingModel::SpecularGlossiness;
    mat.base_color_factor = {0.8f, 1.0f, 0.9f, 1.0f};
    mat.specular_factor = {1.0f, 0.5f, 1.0f};
    mat.glossiness_factor = 0.9f;
    mat.base_color.texture = add_texture(s, {200, 100, 50, 255}, true);  // diffuseTexture
    mat.specular_glossiness.texture =
        add_texture(s, {180, 120, 60, 153}, true);  // rgb sRGB, a linear
    test::add_object(s, test::make_quad(2.0f, 2.0f), mat, glm::mat4(1.0f));
    s.lights = kLights;
    auto tf = test::make_frame(std::move(s), camera(), {kSize, kSize});
    test::ForwardRun run(*tf, options());
    ref::BrdfInput m{{0.8f * srgb_decode(200), srgb_decode(100), 0.9f * srgb_decode(50)},
                     0.0f,
                     1.0f - 0.9f * (153.0f / 255.0f)};
    m.f0_dielectric = {srgb_decode(180), 0.5f * srgb_decode(120), srgb_decode(60)};
    CHECK(compare_quad(*tf, run, m, 1e-2f) > 30);
    // Read linear, the specular map would give F0 red 0.71 instead of 0.46: 50 % apart.

    // diffuseFactor's alpha is the coverage: MASK at 0.5 drops a quad at 0.3, keeps one at 0.8.
    Scene masked;
    Material low = mat, high = mat;
    low.alpha_mode = high.alpha_mode = AlphaMode::Mask;
    low.base_color_factor.a = 0.3f;
    high.base_color_factor.a = 0.8f;
    masked.textures = tf->scene.textures;
    test::add_object(masked, test::make_quad(1.0f, 1.0f), low,
                     glm::translate(glm::mat4(1.0f), {-0.75f, 0, 0}));
    test::add_object(masked, test::make_quad(1.0f, 1.0f), high,
                     glm::translate(glm::mat4(1.0f), {0.75f, 0, 0}));
    masked.lights = kLights;
    auto tm = test::make_frame(std::move(masked), camera(), {kSize, kSize});
    test::ForwardRun mrun(*tm, options());
    const auto l = test::project(*tm, {-0.75f, 0, 0}), h = test::project(*tm, {0.75f, 0, 0});
    REQUIRE(l);
    REQUIRE(h);
    for (int k = 0; k < 3; ++k)
        CHECK(mrun.pixel(l->x, l->y)[k] == 0.0f);
    CHECK(mrun.pixel(h->x, h->y).r > 0.1f);
}

TEST_CASE(
    "PBRForward: unlit is base colour x vertex colour x texture, whatever the lights and ambient") {
    test::GlErrorGuard guard;
    auto render = [](float lux, float ambient, AlphaMode mode, float alpha) {
        Scene s;
        Material mat;
        mat.shading = ShadingModel::Unlit;
        mat.base_color_factor = {1.0f, 0.217637641f, 0.5f, alpha};
        mat.base_color.texture = add_texture(s, {255, 128, 200, 255}, true);
        mat.metallic_factor = 1.0f;  // unused: nothing is lit
        mat.roughness_factor = 0.1f;
        mat.emissive_factor = glm::vec3(5.0f);  // unused: unlit has no emission
        mat.alpha_mode = mode;
        MeshData quad = test::make_quad(2.0f, 2.0f);
        quad.colors.assign(quad.vertices.size(), glm::vec4(0.5f, 1.0f, 0.8f, 1.0f));
        test::add_object(s, std::move(quad), mat, glm::mat4(1.0f));
        s.lights = {light({0, 0, -1}, glm::vec3(1.0f), lux)};
        auto tf = test::make_frame(std::move(s), camera(), {kSize, kSize});
        test::ForwardRun run(*tf, options(ambient));
        return run.pixel(kSize / 2, kSize / 2);
    };
    const glm::vec4 expect(1.0f * srgb_decode(255) * 0.5f, 0.217637641f * srgb_decode(128) * 1.0f,
                           0.5f * srgb_decode(200) * 0.8f, 1.0f);
    for (const auto& [lux, ambient] :
         {std::pair{0.0f, 0.0f}, std::pair{3.0f, 0.03f}, std::pair{50.0f, 1.0f}}) {
        CAPTURE(lux);
        const glm::vec4 got = render(lux, ambient, AlphaMode::Opaque, 1.0f);
        // Unlit is the product exactly but for llvmpipe's 8-bit sRGB decode (0.4 % here).
        for (int k = 0; k < 3; ++k)
            CHECK_REL(got[k], expect[k], 5e-3);
        CHECK(got.a == 1.0f);
    }
    // Alpha modes still apply: MASK below the cutoff is discarded.
    const glm::vec4 cut = render(3.0f, 0.03f, AlphaMode::Mask, 0.25f);
    for (int k = 0; k < 3; ++k)
        CHECK(cut[k] == 0.0f);
    const glm::vec4 kept = render(3.0f, 0.03f, AlphaMode::Mask, 0.75f);
    CHECK_REL(kept.r, expect.r, 5e-3);
}

TEST_CASE("PBRForward: metallic 0.5 is the layered mix of the dielectric and the metal") {
    test::GlErrorGuard guard;
    Scene s;
    test::add_object(s, test::make_quad(2.0f, 2.0f),
                     test::flat_material({0.9f, 0.4f, 0.1f}, 0.5f, 0.4f), glm::mat4(1.0f));
    s.lights = kLights;
    auto tf = test::make_frame(std::move(s), camera(), {kSize, kSize});
    test::ForwardRun run(*tf, options());
    CHECK(compare_quad(*tf, run, {{0.9f, 0.4f, 0.1f}, 0.5f, 0.4f}) > 30);
    // The lerped-F0 shortcut (F0 = mix(0.04, base, metallic) for one Fresnel weighting both
    // lobes) reads visibly darker in red at the centre (N = V = +Z): its diffuse is weighted by
    // 1 − F with F0 = 0.47 instead of 0.04.
    auto shortcut = [](const ref::BrdfInput& b, glm::vec3 N, glm::vec3 V, glm::vec3 L) {
        const float NdotL = std::max(glm::dot(N, L), 0.0f);
        const glm::vec3 H = glm::normalize(V + L);
        const float a = ref::alpha_from_roughness(b.roughness);
        const glm::vec3 F =
            ref::F_Schlick(glm::mix(glm::vec3(0.04f), b.base_color, b.metallic), glm::dot(V, H));
        const float spec =
            ref::D_GGX(glm::dot(N, H), a) * ref::V_SmithGGXCorrelated(NdotL, glm::dot(N, V), a);
        return ((1.0f - F) * b.base_color * (1.0f - b.metallic) / ref::kPi + F * spec) * NdotL;
    };
    const ref::BrdfInput b{{0.9f, 0.4f, 0.1f}, 0.5f, 0.4f};
    const glm::vec3 N(0, 0, 1);
    const test::Ray ray = test::pixel_ray(*tf, kSize / 2, kSize / 2);
    const glm::vec3 V = glm::normalize(-ray.dir);
    float lerped = kAmbient * 0.9f;
    for (const auto& l : kLights)
        lerped += shortcut(b, N, V, -l.direction).r * l.color.r * l.intensity;
    const float got = run.pixel(kSize / 2, kSize / 2).r;
    MESSAGE("metallic 0.5, centre red: layered " << got << ", lerped-F0 shortcut " << lerped);
    CHECK(got - lerped > 0.1f);
}
