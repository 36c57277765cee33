// White furnace: a uniform white environment on dielectric and metal spheres. The IBL term must
// return, per pixel, the glTF Sample Renderer's split sum (getIBLGGXFresnel): for each layer the
// single-scatter Fresnel k_S·A + B (k_S = F0 + (max(1 − r, F0) − F0)(1 − n·v)^5) plus the
// multiple-scattering term Ems·FssEss·Favg/(1 − Favg·Ems), the dielectric mixing its diffuse
// (the irradiance/π of a uniform white sky is 1) under that Fresnel. A and B are the exact
// directional albedo of the GGX lobe, ∫ F·D·V·(n·l) dω, which the CPU integrates here in double
// with tests/support/brdf_reference.h (a 256² stratified GGX quadrature, independent of the GPU's
// Hammersley LUT). Within 2 % for roughness 0.05 … 1 and n·v ≥ 0.2, on white and coloured bases;
// white gives 1 at every roughness (the multi-scatter term conserves energy: without it a fully
// rough white metal reflected about half of the sky).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "tests/passes/ibl_test_support.h"
#include "tests/passes/test_scene.h"
#include "tests/support/brdf_reference.h"

using namespace facet;
namespace ref = facet::passes::reference;

namespace {

// ∫ F D V (n·l) dω over the hemisphere for view n·v, by GGX importance sampling of the half
// vector on a stratified grid: estimator F · V · 4 (v·h)(n·l) / (n·h).
double specular_albedo(double ndotv, float roughness, float f0) {
    const float alpha = ref::alpha_from_roughness(roughness);
    const double a2 = double(alpha) * alpha;
    const glm::dvec3 v(std::sqrt(1.0 - ndotv * ndotv), 0.0, ndotv);
    const int n = 256;
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double u1 = (i + 0.5) / n, u2 = (j + 0.5) / n;
            const double phi = 2.0 * ref::kPi * u1;
            const double cos_t = std::sqrt((1.0 - u2) / (1.0 + (a2 - 1.0) * u2));
            const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
            const glm::dvec3 h(sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t);
            const double vdoth = glm::dot(v, h);
            const glm::dvec3 l = 2.0 * vdoth * h - v;
            if (l.z <= 0.0 || vdoth <= 0.0) continue;
            const float vis = ref::V_SmithGGXCorrelated(float(l.z), float(ndotv), alpha);
            const float F = ref::F_Schlick(glm::vec3(f0), float(vdoth)).x;
            sum += double(F) * vis * 4.0 * vdoth * l.z / cos_t;
        }
    return sum / (double(n) * n);
}

}  // namespace

TEST_CASE("IBL white furnace: the glTF Sample Renderer's split sum with multiple scattering, "
          "within 2 %") {
    test::GlErrorGuard guard;
    test::use_temp_cache("ibl-furnace");
    test::IblChain chain("", "uniform", {});
    chain.run();

    // The products of a uniform environment are uniform: E/π = 1 and every prefiltered level 1.
    for (const auto& [name, view] : {std::pair{"irradiance", chain.irradiance_view},
                                     std::pair{"prefiltered", chain.prefiltered_view}}) {
        const std::vector<float> px = test::read_layers(view);
        float lo = 1e9f, hi = -1e9f;
        for (std::size_t i = 0; i < px.size(); i += 4) {
            lo = std::min(lo, std::min(px[i], std::min(px[i + 1], px[i + 2])));
            hi = std::max(hi, std::max(px[i], std::max(px[i + 1], px[i + 2])));
        }
        INFO(name << " in [" << lo << ", " << hi << "]");
        CHECK(lo > 0.995f);
        CHECK(hi < 1.005f);
    }

    const Camera cam = test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f, 40.0f);
    const graph::Extent size{64, 64};
    const glm::dvec3 gold(0.9, 0.55, 0.2);
    for (const glm::dvec3 base : {glm::dvec3(1.0), gold}) {
        for (const float metallic : {0.0f, 1.0f}) {
            for (const float roughness : {0.05f, 0.25f, 0.5f, 0.75f, 1.0f}) {
                Scene scene;
                scene.source = "<furnace sphere>";
                test::add_object(scene, make_uv_sphere(1.0f, 128, 64),
                                 test::flat_material(glm::vec3(base), metallic, roughness),
                                 glm::mat4(1.0f));
                auto frame = test::make_frame(std::move(scene), cam, size);
                test::PassHarness forward("PBRForward");
                forward.set("ambient", 0.5f);  // must be ignored: IBL replaces it
                forward.input("irradiance", chain.irradiance_view);
                forward.input("prefiltered", chain.prefiltered_view);
                forward.input("brdf_lut", chain.lut_view);
                const auto& color = forward.output(
                    "color", {graph::Format::RGBA32F, size.width, size.height, 1, 1});
                forward.output("depth", {graph::Format::Depth32F, size.width, size.height, 1, 1});
                forward.run(frame->frame);
                const std::vector<float> px = test::read_rgba(color);

                // The split-sum table A(n·v), B(n·v) on a fine n·v grid (linear in between: smooth
                // there).
                constexpr int kTable = 161;
                std::vector<double> ta(kTable), tb(kTable);
                for (int i = 0; i < kTable; ++i) {
                    const double mu = 0.2 + 0.8 * i / (kTable - 1);
                    tb[std::size_t(i)] = specular_albedo(mu, roughness, 0.0f);
                    ta[std::size_t(i)] = specular_albedo(mu, roughness, 1.0f) - tb[std::size_t(i)];
                }
                auto lerp_table = [&](const std::vector<double>& t, double ndotv) {
                    const double u = std::clamp((ndotv - 0.2) / 0.8, 0.0, 1.0) * (kTable - 1);
                    const int i = std::min(int(u), kTable - 2);
                    return t[std::size_t(i)] +
                           (u - i) * (t[std::size_t(i) + 1] - t[std::size_t(i)]);
                };
                // getIBLGGXFresnel of the glTF Sample Renderer, one channel.
                auto fresnel = [&](double ndotv, double f0) {
                    const double a = lerp_table(ta, ndotv), b = lerp_table(tb, ndotv);
                    const double k_s =
                        f0 + (std::max(1.0 - roughness, f0) - f0) * std::pow(1.0 - ndotv, 5.0);
                    const double fss_ess = k_s * a + b;
                    const double ems = 1.0 - (a + b);
                    const double f_avg = f0 + (1.0 - f0) / 21.0;
                    return fss_ess + ems * fss_ess * f_avg / (1.0 - f_avg * ems);
                };
                double worst = 0.0;
                int tested = 0;
                for (int y = 0; y < size.height; ++y)
                    for (int x = 0; x < size.width; ++x) {
                        const test::Ray ray = test::pixel_ray(*frame, x, y);
                        // Analytic unit sphere hit.
                        const float b = glm::dot(ray.origin, ray.dir);
                        const float disc = b * b - (glm::dot(ray.origin, ray.origin) - 1.0f);
                        if (disc <= 0.0f) continue;
                        const glm::vec3 p = ray.origin + (-b - std::sqrt(disc)) * ray.dir;
                        const double ndotv = glm::dot(glm::normalize(p), -ray.dir);
                        if (ndotv < 0.2) continue;
                        const std::size_t k =
                            (std::size_t(y) * std::size_t(size.width) + std::size_t(x)) * 4;
                        for (int c = 0; c < 3; ++c) {
                            REQUIRE(std::isfinite(px[k + std::size_t(c)]));
                            const double fd = fresnel(ndotv, 0.04);
                            const double expected = metallic > 0.5f ? fresnel(ndotv, base[c])
                                                                    : base[c] * (1.0 - fd) + fd;
                            worst = std::max(worst, std::abs(px[k + std::size_t(c)] - expected) /
                                                        expected);
                        }
                        ++tested;
                    }
                std::printf("furnace base %.2f %.2f %.2f metallic %.0f roughness %.2f: %d px, "
                            "worst relative error %.3f %%\n",
                            base.r, base.g, base.b, metallic, roughness, tested, worst * 100.0);
                INFO("base " << base.r << " " << base.g << " " << base.b << " metallic " << metallic
                             << " roughness " << roughness);
                CHECK(tested > 500);
                CHECK(worst < 0.02);
            }
        }
    }
}
