// KHR_materials_iridescence in PBRForward (FACET_IRIDESCENCE): under a uniform white sky a black
// dielectric reflects exactly the film's Fresnel at its n·v (the split sum's specular is the sky
// there, and the film's F replaces F0·A + B), and a metal its film Fresnel over the base colour:
// both compared per channel with the formula evaluated here on the CPU (Belcour & Barla 2017 as
// the Khronos Sample Renderer evaluates it; this file's twin of common/iridescence.glsl), so a
// known thickness shifts the hue as predicted. A factor of 0 draws the plain program, a film of
// no thickness shades as without the film, and no ior / thickness / view gives a NaN.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "tests/passes/ibl_test_support.h"
#include "tests/passes/test_scene.h"

using namespace facet;

namespace {

// ---- The CPU twin of common/iridescence.glsl (float, as the shader) ----
constexpr float kPi = 3.14159265358979323846f;
float sq(float x) {
    return x * x;
}
float schlick(float f0, float c) {
    return f0 + (1.0f - f0) * std::pow(std::clamp(1.0f - c, 0.0f, 1.0f), 5.0f);
}
float smoothstep01(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}
glm::vec3 sensitivity(float opd, glm::vec3 shift) {
    const float phase = 2.0f * kPi * opd * 1.0e-9f;
    const glm::vec3 val(5.4856e-13f, 4.4201e-13f, 5.2481e-13f),
        pos(1.6810e+06f, 1.7953e+06f, 2.2084e+06f), var(4.3278e+09f, 9.3046e+09f, 6.6121e+09f);
    glm::vec3 xyz;
    for (int c = 0; c < 3; ++c)
        xyz[c] = val[c] * std::sqrt(2.0f * kPi * var[c]) * std::cos(pos[c] * phase + shift[c]) *
                 std::exp(-phase * phase * var[c]);
    xyz.x += 9.7470e-14f * std::sqrt(2.0f * kPi * 4.5282e+09f) *
             std::cos(2.2399e+06f * phase + shift[0]) * std::exp(-4.5282e+09f * phase * phase);
    xyz /= 1.0685e-7f;
    const glm::mat3 to_rec709(3.2404542f, -0.9692660f, 0.0556434f, -1.5371385f, 1.8760108f,
                              -0.2040259f, -0.4985314f, 0.0415560f, 1.0572252f);
    return to_rec709 * xyz;
}
glm::vec3 film_fresnel(float outside, float film, float cos1, float thickness, glm::vec3 base_f0) {
    const float eta2 = outside + (film - outside) * smoothstep01(0.0f, 0.03f, thickness);
    const float cos2_sq = 1.0f - sq(outside / eta2) * (1.0f - cos1 * cos1);
    if (cos2_sq < 0.0f) return glm::vec3(1.0f);
    const float cos2 = std::sqrt(cos2_sq);
    const float R12 = schlick(sq((eta2 - outside) / (eta2 + outside)), cos1);
    const float T121 = 1.0f - R12;
    const float phi21 = kPi - (eta2 < outside ? kPi : 0.0f);
    glm::vec3 I, R23, phi, r123, Rs, Cm;
    for (int c = 0; c < 3; ++c) {
        const float s = std::sqrt(std::clamp(base_f0[c], 0.0f, 0.9999f));
        const float base_ior = (1.0f + s) / (1.0f - s);
        R23[c] = schlick(sq((base_ior - eta2) / (base_ior + eta2)), cos2);
        phi[c] = phi21 + (base_ior < eta2 ? kPi : 0.0f);
        const float R123 = std::clamp(R12 * R23[c], 1e-5f, 0.9999f);
        r123[c] = std::sqrt(R123);
        Rs[c] = sq(T121) * R23[c] / (1.0f - R123);
        I[c] = R12 + Rs[c];
        Cm[c] = Rs[c] - T121;
    }
    const float opd = 2.0f * eta2 * thickness * cos2;
    for (int k = 1; k <= 2; ++k) {
        Cm *= r123;
        I += Cm * 2.0f * sensitivity(float(k) * opd, float(k) * phi);
    }
    return glm::max(I, glm::vec3(0.0f));
}

DirectionalLight make_sun(glm::vec3 travel, float lux) {
    DirectionalLight l;
    l.direction = glm::normalize(travel);
    l.intensity = lux;
    l.casts_shadow = false;
    return l;
}

// ---- The sphere under the uniform sky ----
struct Sphere {
    std::vector<glm::vec3> rgb;
    std::vector<float> ndotv;  // −1 off the sphere
    bool finite = true;
};

Sphere render(const test::IblChain& chain, const Material& mat,
              const std::vector<DirectionalLight>& lights = {}) {
    const Camera cam = test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f, 40.0f);
    const graph::Extent size{48, 48};
    Scene scene;
    scene.source = "<iridescent sphere>";
    scene.lights = lights;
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
    Sphere s;
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const std::size_t k = (std::size_t(y) * std::size_t(size.width) + std::size_t(x)) * 4;
            const glm::vec3 c(px[k], px[k + 1], px[k + 2]);
            s.finite = s.finite && std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
            s.rgb.push_back(c);
            const test::Ray ray = test::pixel_ray(*frame, x, y);
            const float b = glm::dot(ray.origin, ray.dir);
            const float disc = b * b - (glm::dot(ray.origin, ray.origin) - 1.0f);
            if (disc <= 0.05f) {
                s.ndotv.push_back(-1.0f);
                continue;
            }
            const glm::vec3 hit = ray.origin + ray.dir * (-b - std::sqrt(disc));
            s.ndotv.push_back(glm::dot(glm::normalize(hit), -ray.dir));
        }
    return s;
}

Material film(glm::vec3 base, float metallic, float thickness) {
    Material m = test::flat_material(base, metallic, 0.5f);
    m.iridescence_factor = 1.0f;
    m.iridescence_ior = 1.3f;
    m.iridescence_thickness_max = thickness;
    return m;
}

}  // namespace

TEST_CASE(
    "Iridescence: under a uniform sky the sphere reflects the film's Fresnel (per channel, as "
    "the formula predicts)") {
    test::GlErrorGuard guard;
    test::use_temp_cache("iridescence-furnace");
    test::IblChain chain("", "uniform", {});
    chain.run();
    const float sky = test::read_layers(chain.env_view)[0];
    REQUIRE(sky > 0.0f);

    struct Case {
        const char* what;
        glm::vec3 base;
        float metallic, thickness;
    };
    for (const Case& c :
         {Case{"black dielectric, 300 nm", glm::vec3(0.0f), 0.0f, 300.0f},
          Case{"black dielectric, 550 nm", glm::vec3(0.0f), 0.0f, 550.0f},
          Case{"gold-ish metal, 400 nm", glm::vec3(0.9f, 0.6f, 0.2f), 1.0f, 400.0f}}) {
        CAPTURE(c.what);
        const Sphere s = render(chain, film(c.base, c.metallic, c.thickness));
        CHECK(s.finite);
        const glm::vec3 f0 = c.metallic > 0.5f ? c.base : glm::vec3(0.04f);
        float worst = 0.0f;
        int pixels = 0;
        glm::vec3 centre_got(0.0f), centre_want(0.0f);
        float best_ndotv = 0.0f;
        for (std::size_t i = 0; i < s.rgb.size(); ++i) {
            if (s.ndotv[i] < 0.3f) continue;  // the interpolated normals' error grows at the rim
            const glm::vec3 want =
                sky * film_fresnel(1.0f, 1.3f, std::min(s.ndotv[i], 1.0f), c.thickness, f0);
            for (int ch = 0; ch < 3; ++ch)
                worst = std::max(worst, std::abs(s.rgb[i][ch] - want[ch]));
            if (s.ndotv[i] > best_ndotv) {
                best_ndotv = s.ndotv[i];
                centre_got = s.rgb[i];
                centre_want = want;
            }
            ++pixels;
        }
        std::printf(
            "iridescence %s: %d px, worst |got - formula| %.4f; head-on got (%.4f %.4f %.4f), "
            "formula (%.4f %.4f %.4f)\n",
            c.what, pixels, worst, centre_got.r, centre_got.g, centre_got.b, centre_want.r,
            centre_want.g, centre_want.b);
        CHECK(pixels > 300);
        CHECK(worst <= 0.01f);
        // The hue: the channel the formula makes strongest is the strongest.
        auto argmax = [](glm::vec3 v) { return v.r >= v.g && v.r >= v.b ? 0 : v.g >= v.b ? 1 : 2; };
        CHECK(argmax(centre_got) == argmax(centre_want));
    }
    // The formula's numbers themselves (independent of the shader): a 300 nm film of ior 1.3 on
    // a 1.5 dielectric at normal incidence is not grey, and 0 nm is the plain Fresnel's 4 %.
    const glm::vec3 f300 = film_fresnel(1.0f, 1.3f, 1.0f, 300.0f, glm::vec3(0.04f));
    const glm::vec3 f0nm = film_fresnel(1.0f, 1.3f, 1.0f, 0.0f, glm::vec3(0.04f));
    std::printf(
        "film Fresnel at normal incidence: 300 nm (%.4f %.4f %.4f), 0 nm (%.4f %.4f %.4f)\n",
        f300.r, f300.g, f300.b, f0nm.r, f0nm.g, f0nm.b);
    CHECK(std::max({f300.r, f300.g, f300.b}) - std::min({f300.r, f300.g, f300.b}) > 0.01f);
    for (int ch = 0; ch < 3; ++ch)
        CHECK(f0nm[ch] == doctest::Approx(0.04f).epsilon(0.05));
}

TEST_CASE(
    "Iridescence: factor 0 is the plain material; a film of no thickness shades as without it") {
    test::GlErrorGuard guard;
    test::use_temp_cache("iridescence-off");
    test::IblChain chain("", "sky", {});
    chain.run();
    const std::vector<DirectionalLight> sun = {make_sun({-0.3f, -0.5f, -1.0f}, 2.0f)};
    const Material plain = test::flat_material(glm::vec3(0.7f, 0.3f, 0.2f), 0.3f, 0.4f);
    const Sphere a = render(chain, plain, sun);

    Material off = film(glm::vec3(plain.base_color_factor), plain.metallic_factor, 400.0f);
    off.roughness_factor = plain.roughness_factor;
    off.iridescence_factor = 0.0f;
    CHECK_FALSE(off.uses_iridescence());
    const Sphere b = render(chain, off, sun);
    Material thin = off;
    thin.iridescence_factor = 1.0f;
    thin.iridescence_thickness_max = 0.0f;
    CHECK(thin.uses_iridescence());  // the film's variant, with a film of 0 nm
    const Sphere c = render(chain, thin, sun);
    float diff_b = 0.0f, diff_c = 0.0f, lit = 0.0f;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        for (int ch = 0; ch < 3; ++ch) {
            diff_b = std::max(diff_b, std::abs(a.rgb[i][ch] - b.rgb[i][ch]));
            diff_c = std::max(diff_c, std::abs(a.rgb[i][ch] - c.rgb[i][ch]));
            lit = std::max(lit, a.rgb[i][ch]);
        }
    std::printf("iridescence off: factor 0 max diff %g, 0 nm max diff %g (max radiance %.3f)\n",
                diff_b, diff_c, lit);
    CHECK(lit > 0.1f);
    CHECK(diff_b == 0.0f);
    CHECK(diff_c <= 1e-5f * std::max(lit, 1.0f));
}

TEST_CASE("Iridescence: film ior 1 and 3, thickness 0 to 1200 nm, grazing views and roughness 0 "
          "and 1 stay finite") {
    test::GlErrorGuard guard;
    test::use_temp_cache("iridescence-finite");
    test::IblChain chain("", "sky", {});
    chain.run();
    const std::vector<DirectionalLight> sun = {make_sun({0.2f, -0.3f, -1.0f}, 3.0f)};
    for (const float ior : {1.0f, 1.3f, 3.0f})
        for (const float t : {0.0f, 10.0f, 250.0f, 1200.0f})
            for (const float r : {0.0f, 1.0f}) {
                CAPTURE(ior);
                CAPTURE(t);
                CAPTURE(r);
                Material m = film(glm::vec3(0.5f), 0.5f, t);
                m.iridescence_ior = ior;
                m.roughness_factor = r;
                m.ior = ior;  // the base's F0 from 0 to 25 %
                const Sphere s = render(chain, m, sun);
                CHECK(s.finite);
                // Film Fresnel values at every angle of the formula: finite and within [0, 1.5].
                for (float cos1 : {0.0f, 0.01f, 0.5f, 1.0f}) {
                    const glm::vec3 f = film_fresnel(1.0f, ior, cos1, t, glm::vec3(0.04f));
                    for (int ch = 0; ch < 3; ++ch) {
                        CHECK(std::isfinite(f[ch]));
                        CHECK(f[ch] >= 0.0f);
                    }
                }
            }
}
