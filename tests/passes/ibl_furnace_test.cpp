// White furnace: a uniform white environment on white dielectric and metal spheres. The IBL
// term must return, per pixel, c_diff (the irradiance/π of a uniform white sky is 1) plus the
// exact directional albedo of the specular lobe, ∫ F·D·V·(n·l) dω, which the CPU integrates
// here in double with passes/brdf_reference.h (a 256² stratified GGX quadrature, independent of
// the GPU's Hammersley LUT). Within 2 % for roughness 0.05 … 1 and n·v ≥ 0.2.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "passes/brdf_reference.h"
#include "tests/passes/ibl_test_support.h"
#include "tests/passes/test_scene.h"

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

TEST_CASE("IBL white furnace: uniform white sky gives the exact albedo within 2 %") {
    test::GlErrorGuard guard;
    test::use_temp_cache("ibl-furnace");
    test::IblChain chain("", "uniform", {});
    chain.run();

    // The products of a uniform environment are uniform: E/π = 1 and every prefiltered level 1.
    for (const auto& [name, view] :
         {std::pair{"irradiance", chain.irradiance_view}, std::pair{"prefiltered", chain.prefiltered_view}}) {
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
    for (const float metallic : {0.0f, 1.0f}) {
        for (const float roughness : {0.05f, 0.25f, 0.5f, 0.75f, 1.0f}) {
            Scene scene;
            scene.source = "<furnace sphere>";
            test::add_object(scene, make_uv_sphere(1.0f, 128, 64),
                             test::flat_material(glm::vec3(1.0f), metallic, roughness), glm::mat4(1.0f));
            auto frame = test::make_frame(std::move(scene), cam, size);
            test::PassHarness forward("PBRForward");
            forward.set("ambient", 0.5f);  // must be ignored: IBL replaces it
            forward.input("irradiance", chain.irradiance_view);
            forward.input("prefiltered", chain.prefiltered_view);
            forward.input("brdf_lut", chain.lut_view);
            const auto& color = forward.output("color", {graph::Format::RGBA32F, size.width, size.height, 1, 1});
            forward.output("depth", {graph::Format::Depth32F, size.width, size.height, 1, 1});
            forward.run(frame->frame);
            const std::vector<float> px = test::read_rgba(color);

            const float f0 = metallic > 0.5f ? 1.0f : 0.04f;
            const double c_diff = metallic > 0.5f ? 0.0 : 1.0;
            // The exact albedo on a fine n·v table (linear in between: smooth there).
            constexpr int kTable = 161;
            std::vector<double> table(kTable);
            for (int i = 0; i < kTable; ++i)
                table[std::size_t(i)] = specular_albedo(0.2 + 0.8 * i / (kTable - 1), roughness, f0);
            auto albedo = [&](double ndotv) {
                const double t = std::clamp((ndotv - 0.2) / 0.8, 0.0, 1.0) * (kTable - 1);
                const int i = std::min(int(t), kTable - 2);
                return table[std::size_t(i)] + (t - i) * (table[std::size_t(i) + 1] - table[std::size_t(i)]);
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
                    const std::size_t k = (std::size_t(y) * std::size_t(size.width) + std::size_t(x)) * 4;
                    REQUIRE(std::isfinite(px[k]));
                    const double expected = c_diff + albedo(ndotv);
                    worst = std::max(worst, std::abs(px[k] - expected) / expected);
                    ++tested;
                }
            std::printf("furnace metallic %.0f roughness %.2f: %d px, worst relative error %.3f %%\n",
                        metallic, roughness, tested, worst * 100.0);
            INFO("metallic " << metallic << " roughness " << roughness);
            CHECK(tested > 500);
            CHECK(worst < 0.02);
        }
    }
}
