// The CPU BRDF (tests/support/brdf_reference.h, the twin of shaders/common/brdf.glsl): known
// values, finiteness over a roughness × angle sweep, and a white-furnace energy check.
#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "tests/support/brdf_reference.h"
#include "tests/support/tolerance.h"

using namespace facet;
namespace ref = facet::passes::reference;

namespace {

glm::vec3 dir_from_angles(float theta, float phi) {
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

float radical_inverse(unsigned i) {
    float f = 0.5f, r = 0.0f;
    while (i) {
        if (i & 1u) r += f;
        i >>= 1u;
        f *= 0.5f;
    }
    return r;
}

// ∫ f(V, L) (N·L) dL over the hemisphere for a white material (all channels equal; returns R),
// by multiple importance sampling of cosine and GGX-NDF directions (balance heuristic).
double furnace(float metallic, float roughness, float view_theta, int n = 8192) {
    const glm::vec3 N(0, 0, 1);
    const glm::vec3 V = dir_from_angles(view_theta, 0.0f);
    const float a = ref::alpha_from_roughness(roughness);
    const ref::BrdfInput m{glm::vec3(1.0f), metallic, roughness};
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
        const float u1 = (float(i) + 0.5f) / float(n), u2 = radical_inverse(unsigned(i));
        for (int technique = 0; technique < 2; ++technique) {
            glm::vec3 L;
            if (technique == 0) {
                const float r = std::sqrt(u1), phi = 2.0f * ref::kPi * u2;
                L = {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u1))};
            } else {
                const float ct = std::sqrt((1.0f - u1) / (1.0f + (a * a - 1.0f) * u1));
                const glm::vec3 H =
                    dir_from_angles(std::acos(std::min(ct, 1.0f)), 2.0f * ref::kPi * u2);
                L = 2.0f * glm::dot(V, H) * H - V;
                if (L.z <= 0.0f) continue;
                L = glm::normalize(L);
            }
            const double pdf_cos = L.z / ref::kPi;
            const glm::vec3 H = ref::half_vector(N, V, L);
            const double vh = std::max(glm::dot(V, H), 1e-8f);
            const double pdf_ggx = ref::D_GGX(H.z, a) * H.z / (4.0 * vh);
            total += ref::brdf_eval_cos(m, N, V, L).r / (pdf_cos + pdf_ggx);
        }
    }
    return total / n;
}

}  // namespace

TEST_CASE("BRDF reference: hand-computed values") {
    // At V = L = N: H = N, V·H = 1 → F = F0 = 0.04, D = 1/(π α²), Vis = 1/4. Float rounding
    // over ~20 operations: 2e-6 relative (was Approx epsilon(1e-5), i.e. ~1e-5 absolute on
    // values of 0.1..2, up to 1e-4 relative on the small ones).
    const float r = 0.5f, a = r * r;
    const glm::vec3 N(0, 0, 1);
    const ref::BrdfInput m{glm::vec3(0.8f, 0.5f, 0.2f), 0.0f, r};
    const glm::vec3 got = ref::brdf_eval_cos(m, N, N, N);
    const double D = 1.0 / (3.14159265358979323846 * a * a);
    const double Vis = 0.25;  // N·L = N·V = 1: 0.5 / (1 + 1)
    for (int c = 0; c < 3; ++c) {
        const double expect =
            (1.0 - 0.04) * m.base_color[c] / 3.14159265358979323846 + 0.04 * D * Vis;
        CHECK_REL(got[c], expect, 2e-6);
    }
    // A metal reflects with F0 = base colour and has no diffuse term.
    const ref::BrdfInput metal{glm::vec3(0.9f, 0.6f, 0.3f), 1.0f, r};
    const glm::vec3 gm = ref::brdf_eval_cos(metal, N, N, N);
    for (int c = 0; c < 3; ++c)
        CHECK_REL(gm[c], metal.base_color[c] * D * Vis, 2e-6);
    // Light below the horizon contributes nothing.
    CHECK(ref::brdf_eval_cos(m, N, N, glm::vec3(0, 0.6f, -0.8f)) == glm::vec3(0.0f));
    // Roughness below the floor is the floor (the same float product: exact).
    CHECK(ref::alpha_from_roughness(0.0f) == ref::kMinRoughness * ref::kMinRoughness);
}

TEST_CASE("BRDF reference: the terms at their published limits") {
    // Schlick 1994: F(V·H = 1) = F0, F(V·H = 0) = 1.
    const glm::vec3 f0(0.04f, 0.5f, 0.9f);
    for (int c = 0; c < 3; ++c) {
        CHECK(ref::F_Schlick(f0, 1.0f)[c] == f0[c]);
        CHECK_REL(ref::F_Schlick(f0, 0.0f)[c], 1.0, 1e-7);
    }
    // GGX (Walter et al. 2007): D(N·H = 1) = 1/(π α²); at θh = 20°, α = 0.25 the tan form
    // α² / (π cos⁴θ (α² + tan²θ)²) = 0.67116917 (python3, double).
    CHECK_REL(ref::D_GGX(1.0f, 0.25f), 5.09295818, 2e-6);
    CHECK_REL(ref::D_GGX(std::cos(20.0f * ref::kPi / 180.0f), 0.25f), 0.67116917, 1e-5);
    // Height-correlated Smith (Heitz 2014, G2 = 1/(1 + Λ(v) + Λ(l)), Λ = (−1 + √(1 + α² tan²θ))/2)
    // over 4 N·L N·V: 1/4 at N·L = N·V = 1 for any α; 0.580870467 at N·L = 0.5, N·V = 0.8,
    // α = 0.3 (python3, double; Facet folds the same function into another algebraic form).
    for (float alpha : {0.002f, 0.3f, 1.0f})
        CHECK_REL(ref::V_SmithGGXCorrelated(1.0f, 1.0f, alpha), 0.25, 1e-6);
    CHECK_REL(ref::V_SmithGGXCorrelated(0.5f, 0.8f, 0.3f), 0.580870467, 2e-6);
}

TEST_CASE("BRDF reference: glTF 2.0 Appendix B at published-formula sample points") {
    // f·(N·L) for the glTF metallic-roughness model in the specification's layered form,
    // f = mix(dielectric, metal, metallic), dielectric = (1 − F(0.04)) base/π + F(0.04) D G2 /
    // (4 N·L N·V), metal = F(base) D G2 / (4 N·L N·V), α = roughness², with
    // D, G2 and F from the papers' own forms as in the test above (not Facet's algebra),
    // evaluated in double by python3 for these directions (θ, φ in degrees, N = +z). 1e-5
    // relative: float directions built from the angles, and float rounding.
    struct Point {
        glm::vec3 base;
        float metallic, roughness, view_theta, light_theta, light_phi;
        glm::vec3 expect;
    };
    // clang-format off
    const Point points[] = {
        {{0.8f, 0.5f, 0.2f}, 0.0f, 0.5f, 30.0f, 45.0f, 180.0f, {0.209679293f, 0.144880945f, 0.0800825973f}},
        {{0.9f, 0.6f, 0.3f}, 1.0f, 0.3f, 60.0f, 20.0f, 57.2957795f, {0.00845382108f, 0.00563590797f, 0.00281799486f}},
        // Metallic 0.5: the lerped-F0 shortcut gave 0.158897586 (its diffuse weighted by a
        // Fresnel with F0 = 0.32); metallic 0 and 1 are the same in both forms.
        {{0.6f, 0.6f, 0.6f}, 0.5f, 0.8f, 75.0f, 70.0f, 180.0f, glm::vec3(0.166513273f)},
        {{0.2f, 0.5f, 0.9f}, 0.0f, 1.0f, 10.0f, 80.0f, 90.0f, {0.0115756379f, 0.0274831654f, 0.0486932022f}},
    };
    // clang-format on
    const glm::vec3 N(0, 0, 1);
    const float deg = ref::kPi / 180.0f;
    for (const Point& p : points) {
        CAPTURE(p.metallic);
        CAPTURE(p.roughness);
        const glm::vec3 V = dir_from_angles(p.view_theta * deg, 0.0f);
        const glm::vec3 L = dir_from_angles(p.light_theta * deg, p.light_phi * deg);
        const glm::vec3 got = ref::brdf_eval_cos({p.base, p.metallic, p.roughness}, N, V, L);
        for (int c = 0; c < 3; ++c)
            CHECK_REL(got[c], p.expect[c], 1e-5);
    }
}

TEST_CASE("BRDF reference: finite and non-negative over roughness × angles, incl. 0 and grazing") {
    const std::vector<float> roughness = {0.0f, 1e-6f, 1e-3f, 0.02f, 0.045f,
                                          0.1f, 0.3f,  0.6f,  1.0f};
    const std::vector<float> thetas = {0.0f,    0.3f,       1.0f,  1.4f, 1.5607f,
                                       1.5707f, 1.5707963f, 1.58f, 2.0f, 3.1415926f};
    const glm::vec3 N(0, 0, 1);
    int evaluated = 0;
    for (float metallic : {0.0f, 0.5f, 1.0f})
        for (float r : roughness)
            for (float tv : thetas)
                for (float tl : thetas)
                    for (float phi : {0.0f, 1.0f, 3.1415926f}) {
                        const glm::vec3 V = dir_from_angles(tv, 0.0f);
                        const glm::vec3 L = dir_from_angles(tl, phi);
                        const glm::vec3 f =
                            ref::brdf_eval_cos({glm::vec3(1.0f), metallic, r}, N, V, L);
                        for (int c = 0; c < 3; ++c) {
                            REQUIRE(std::isfinite(f[c]));
                            REQUIRE(f[c] >= 0.0f);
                        }
                        ++evaluated;
                    }
    // V exactly opposite L (degenerate half vector) and V = L at grazing.
    const glm::vec3 L = glm::normalize(glm::vec3(0.3f, 0.0f, 1.0f));
    CHECK(std::isfinite(ref::brdf_eval_cos({glm::vec3(1.0f), 0.0f, 0.0f}, N, -L, L).r));
    CHECK(std::isfinite(
        ref::brdf_eval_cos({glm::vec3(1.0f), 1.0f, 0.0f}, N, glm::vec3(1, 0, 0), glm::vec3(1, 0, 0))
            .r));
    CHECK(evaluated > 5000);
}

TEST_CASE("BRDF reference: white furnace — each lobe reflects no more than it receives") {
    // A white metal is the specular lobe alone with F = 1: single-scattering GGX can only lose
    // energy (more so when rough), at every view angle.
    for (float r : {0.0f, 0.1f, 0.3f, 0.5f, 0.8f, 1.0f})
        for (float deg : {0.0f, 30.0f, 60.0f, 80.0f, 89.0f}) {
            const double e = furnace(1.0f, r, deg * ref::kPi / 180.0f);
            CAPTURE(r);
            CAPTURE(deg);
            CHECK(e <= 1.0 + 2e-3);
            CHECK(e > 0.25);  // and it does reflect
        }
    // A white dielectric: (1 − F) Lambert + F·spec. Up to 45° from the normal the spec's
    // mix stays within the incoming energy; a smooth surface loses almost nothing.
    for (float r : {0.0f, 0.3f, 0.5f, 1.0f})
        for (float deg : {0.0f, 20.0f, 45.0f}) {
            const double e = furnace(0.0f, r, deg * ref::kPi / 180.0f);
            CAPTURE(r);
            CAPTURE(deg);
            CHECK(e <= 1.0 + 2e-3);
            CHECK(e > 0.95);
        }
    // Known property of glTF Appendix B (not a bug of ours): fresnel_mix weights the diffuse
    // base by 1 − F(V·H) per light direction, so at grazing view a smooth dielectric's lobes
    // add up to more than 1 (the Khronos sample viewer does the same). Kept visible here.
    MESSAGE("white dielectric, roughness 0.3, view 80°: reflects "
            << furnace(0.0f, 0.3f, 80.0f * ref::kPi / 180.0f) << " of the incoming energy");
}

TEST_CASE("BRDF reference: partly metallic is the layered mix, not a lerped F0 (metallic 0.5)") {
    // glTF 2.0 Appendix B: material = mix(dielectric_brdf, metal_brdf, metallic). At metallic
    // 0.5 and base (0.9, 0.4, 0.1), roughness 0.4, view 40°, light 35° at φ 120° (python3, double,
    // the papers' forms as above): the layered value, and what the lerped-F0 shortcut gives, which
    // must be far off in red (its diffuse is weighted by 1 − F with F0 = 0.47 instead of 0.04).
    const float deg = ref::kPi / 180.0f;
    const glm::vec3 N(0, 0, 1), V = dir_from_angles(40.0f * deg, 0.0f),
                                L = dir_from_angles(35.0f * deg, 120.0f * deg);
    const glm::vec3 got = ref::brdf_eval_cos({{0.9f, 0.4f, 0.1f}, 0.5f, 0.4f}, N, V, L);
    const glm::vec3 layered(0.166551942f, 0.0753024874f, 0.0205528147f);
    const glm::vec3 shortcut(0.116101841f, 0.0659164221f, 0.0201617287f);
    for (int c = 0; c < 3; ++c)
        CHECK_REL(got[c], layered[c], 1e-5);
    CHECK(std::abs(got.r - shortcut.r) > 0.04f);
    // The mix is linear in metallic: halfway between the dielectric and the metal.
    const glm::vec3 d = ref::brdf_eval_cos({{0.9f, 0.4f, 0.1f}, 0.0f, 0.4f}, N, V, L);
    const glm::vec3 m = ref::brdf_eval_cos({{0.9f, 0.4f, 0.1f}, 1.0f, 0.4f}, N, V, L);
    for (int c = 0; c < 3; ++c)
        CHECK_REL(got[c], 0.5f * (d[c] + m[c]), 1e-6);
}

TEST_CASE("BRDF reference: specular-glossiness is a dielectric with F0 = the specular colour") {
    // KHR_materials_pbrSpecularGlossiness as the Khronos sample renderer shades it: diffuse
    // (0.5, 0.3, 0.2) as albedo, F0 = specular (0.9, 0.6, 0.2), roughness 1 − glossiness = 0.3;
    // view 20°, light 40° at φ 150° (python3, double).
    const float deg = ref::kPi / 180.0f;
    const glm::vec3 N(0, 0, 1), V = dir_from_angles(20.0f * deg, 0.0f),
                                L = dir_from_angles(40.0f * deg, 150.0f * deg);
    ref::BrdfInput sg{{0.5f, 0.3f, 0.2f}, 0.0f, 0.3f};
    sg.f0_dielectric = {0.9f, 0.6f, 0.2f};
    const glm::vec3 got = ref::brdf_eval_cos(sg, N, V, L);
    const glm::vec3 expect(0.20501564798f, 0.15781142330f, 0.08186808779f);
    for (int c = 0; c < 3; ++c)
        CHECK_REL(got[c], expect[c], 1e-5);
}
