// PBRForward with the layered glTF lobes (KHR_materials_ior / _specular, _clearcoat, _sheen),
// against a CPU composition of tests/support/brdf_reference.h and passes/sheen_lut.h that follows
// the Khronos Sample Renderer: a quad at z = 0 facing the camera (every normal +Z), and the effect
// each extension must have: ior 1 removes the reflection at normal incidence, specular factor 0
// the dielectric highlight, a coat adds a sharp highlight over a rough base, a sheen brightens a
// dark dielectric towards grazing view. Draws without lobes keep the plain program's pixels.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

#include "passes/sheen_lut.h"
#include "tests/passes/test_scene.h"
#include "tests/support/brdf_reference.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
namespace ref = facet::passes::reference;
namespace sheen = facet::passes::sheen;

namespace {

constexpr int kSize = 40;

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

test::ForwardOptions options() {
    test::ForwardOptions o;
    o.shadows = false;
    o.forward_params = {{"ambient", 0.0f}, {"clear_color", glm::vec3(0.0f)}};
    return o;
}

Camera camera() {
    return test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f, 40.0f);
}

float f0_from_ior(float ior) {
    const float r = (ior - 1.0f) / (ior + 1.0f);
    return r * r;
}

float max3(glm::vec3 c) {
    return std::max(c.r, std::max(c.g, c.b));
}

// The layered f · (N·L) of material `mat` (factors only, normal +Z for base and coat), composed as
// shaders/common/layers.glsl does.
glm::vec3 layered_eval_cos(const Material& mat, const glm::vec3& N, const glm::vec3& V,
                           const glm::vec3& L) {
    ref::BrdfInput m{glm::vec3(mat.base_color_factor), mat.metallic_factor, mat.roughness_factor};
    if (mat.uses_specular_ext()) {
        m.f0_dielectric =
            glm::min(glm::vec3(f0_from_ior(mat.ior)) * mat.specular_color, glm::vec3(1.0f));
        m.specular_weight = mat.specular_strength;
    }
    glm::vec3 color = ref::brdf_eval_cos(m, N, V, L);
    const float NdotL = std::clamp(glm::dot(N, L), 0.0f, 1.0f);
    const float NdotV = std::max(std::abs(glm::dot(N, V)), ref::kMinNdotV);
    const glm::vec3 H = ref::half_vector(N, V, L);
    const float NdotH = std::clamp(glm::dot(N, H), 0.0f, 1.0f);
    if (mat.uses_sheen() && NdotL > 0.0f) {
        const float r = mat.sheen_roughness;
        const glm::vec3 lobe = mat.sheen_color * sheen::eval_cos(NdotV, NdotL, NdotH, r);
        const float mx = max3(mat.sheen_color);
        const float scaling =
            std::min(1.0f - mx * sheen::albedo(NdotV, r), 1.0f - mx * sheen::albedo(NdotL, r));
        color = lobe + color * scaling;
    }
    if (mat.uses_clearcoat()) {
        const glm::vec3 w =
            mat.clearcoat_factor *
            ref::F_Schlick(glm::vec3(f0_from_ior(mat.ior)), std::clamp(glm::dot(N, V), 0.0f, 1.0f));
        float coat = 0.0f;
        if (NdotL > 0.0f) {
            const float alpha = ref::alpha_from_roughness(mat.clearcoat_roughness);
            coat =
                ref::D_GGX(NdotH, alpha) * ref::V_SmithGGXCorrelated(NdotL, NdotV, alpha) * NdotL;
        }
        color = color * (glm::vec3(1.0f) - w) + coat * w;
    }
    return color;
}

std::unique_ptr<test::TestFrame> quad_frame(const Material& mat,
                                            const std::vector<DirectionalLight>& lights) {
    Scene s;
    test::add_object(s, test::make_quad(2.0f, 2.0f), mat, glm::mat4(1.0f));
    s.lights = lights;
    return test::make_frame(std::move(s), camera(), {kSize, kSize});
}

// Every 4th pixel of the quad against the CPU composition, within `rel` relative (absolute
// below 1). Returns the count compared.
int compare_quad(const Material& mat, float rel) {
    auto tf = quad_frame(mat, kLights);
    test::ForwardRun run(*tf, options());
    int compared = 0;
    const glm::vec3 N(0, 0, 1);
    for (int y = 2; y < kSize; y += 4)
        for (int x = 2; x < kSize; x += 4) {
            const test::Ray ray = test::pixel_ray(*tf, x, y);
            const float t = -ray.origin.z / ray.dir.z;
            const glm::vec3 hit = ray.origin + t * ray.dir;
            if (std::abs(hit.x) > 0.95f || std::abs(hit.y) > 0.95f) continue;
            const glm::vec3 V = glm::normalize(camera().position - hit);
            glm::vec3 expect(0.0f);
            for (const auto& l : kLights)
                expect += layered_eval_cos(mat, N, V, -l.direction) * l.color * l.intensity;
            const glm::vec4 got = run.pixel(x, y);
            CAPTURE(x);
            CAPTURE(y);
            for (int k = 0; k < 3; ++k)
                CHECK_ABS(got[k], expect[k], rel * std::max(1.0f, expect[k]));
            ++compared;
        }
    return compared;
}

// The centre pixel under one light along the view (normal incidence for V, L and H).
glm::vec4 head_on(const Material& mat) {
    auto tf = quad_frame(mat, {light({0, 0, -1}, glm::vec3(1.0f), 3.0f)});
    test::ForwardRun run(*tf, options());
    return run.pixel(kSize / 2, kSize / 2);
}

}  // namespace

TEST_CASE("PBRForward layers: ior and specular set the dielectric's F0 and weight (per pixel, CPU "
          "reference)") {
    test::GlErrorGuard guard;
    Material m = test::flat_material({0.5f, 0.3f, 0.2f}, 0.0f, 0.35f);
    for (float ior : {1.0f, 1.33f, 1.8f, 3.0f}) {
        CAPTURE(ior);
        m.ior = ior;
        CHECK(compare_quad(m, 1e-4f) > 30);
    }
    m.ior = 1.6f;
    m.specular_strength = 0.4f;
    m.specular_color = {1.5f, 0.6f, 0.2f};
    CHECK(compare_quad(m, 1e-4f) > 30);
    // Over a half-metal the dielectric part alone changes.
    m.metallic_factor = 0.5f;
    CHECK(compare_quad(m, 1e-4f) > 30);
}

TEST_CASE("PBRForward layers: ior 1 reflects nothing at normal incidence; specular factor 0 "
          "removes the highlight") {
    test::GlErrorGuard guard;
    // A black dielectric shows only its specular reflection.
    Material black = test::flat_material(glm::vec3(0.0f), 0.0f, 0.3f);
    const glm::vec4 plain = head_on(black);
    black.ior = 1.0f;
    const glm::vec4 ior1 = head_on(black);
    black.ior = 1.5f;
    black.specular_strength = 0.0f;
    const glm::vec4 spec0 = head_on(black);
    black.specular_strength = 1.0f;
    black.ior = 3.0f;
    const glm::vec4 ior3 = head_on(black);
    MESSAGE("black dielectric head-on: ior 1.5 " << plain.r << ", ior 1 " << ior1.r
                                                 << ", specular 0 " << spec0.r << ", ior 3 "
                                                 << ior3.r);
    CHECK(plain.r > 0.1f);
    for (int k = 0; k < 3; ++k) {
        // F0 = 0: only Schlick's (1 − V·H)^5 is left, V·H ≈ 1 − 1e-4 off the centre of the view.
        CHECK(ior1[k] < 1e-6f);
        CHECK(spec0[k] == 0.0f);  // the weight is exactly 0
    }
    // F0 0.25 against 0.04: 6.25 times the highlight (the diffuse is black).
    CHECK_REL(ior3.r, plain.r * 6.25f, 1e-3);
}

TEST_CASE(
    "PBRForward layers: a clearcoat adds a sharp highlight over a rough base and dims the base") {
    test::GlErrorGuard guard;
    Material base = test::flat_material({0.6f, 0.1f, 0.1f}, 0.0f, 1.0f);
    Material coated = base;
    coated.clearcoat_factor = 1.0f;
    coated.clearcoat_roughness = 0.1f;
    CHECK(compare_quad(coated, 1e-3f) > 30);
    coated.clearcoat_factor = 0.5f;
    coated.clearcoat_roughness = 0.4f;
    coated.ior = 2.0f;  // the coat's F0 follows the ior
    CHECK(compare_quad(coated, 1e-3f) > 30);

    coated.clearcoat_factor = 1.0f;
    coated.clearcoat_roughness = 0.1f;
    coated.ior = 1.5f;
    const glm::vec4 rough = head_on(base), coat = head_on(coated);
    MESSAGE("head-on: rough base " << rough.r << ", with a coat " << coat.r);
    CHECK(coat.g > 10.0f * rough.g);  // the coat's highlight (green: the base reflects little)
    // Away from the highlight the coat only takes its Fresnel share of the base.
    Material side_base = base, side_coat = coated;
    auto off_axis = [](const Material& m) {
        auto tf = quad_frame(m, {light({0.8f, 0, -0.6f}, glm::vec3(1.0f), 3.0f)});
        test::ForwardRun run(*tf, options());
        return run.pixel(kSize / 2, kSize / 2);
    };
    const glm::vec4 a = off_axis(side_base), b = off_axis(side_coat);
    CHECK(b.r < a.r);
    CHECK(b.r > 0.9f * a.r);
}

TEST_CASE("PBRForward layers: a sheen brightens a dark dielectric towards grazing view") {
    test::GlErrorGuard guard;
    Material dark = test::flat_material(glm::vec3(0.02f), 0.0f, 0.7f);
    Material velvet = dark;
    velvet.sheen_color = {1.0f, 0.4f, 0.2f};
    velvet.sheen_roughness = 0.5f;
    // Per pixel against the CPU composition (the table's bilinear lookup: within 1 %).
    CHECK(compare_quad(velvet, 1e-2f) > 30);
    velvet.sheen_roughness = 1.0f;
    CHECK(compare_quad(velvet, 1e-2f) > 30);
    velvet.sheen_roughness = 0.5f;

    // The quad turned to 80° from the view, lit from the front: the sheen's gain over the plain
    // dielectric is larger there than head-on.
    auto tilted = [](const Material& m, float degrees) {
        Scene s;
        test::add_object(s, test::make_quad(2.0f, 2.0f), m,
                         glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 1, 0)));
        s.lights = {light({-0.2f, -0.3f, -1.0f}, glm::vec3(1.0f), 3.0f)};
        auto tf = test::make_frame(std::move(s), camera(), {kSize, kSize});
        test::ForwardRun run(*tf, options());
        return run.pixel(kSize / 2, kSize / 2);
    };
    const float front_gain = tilted(velvet, 0.0f).r / tilted(dark, 0.0f).r;
    const float grazing_gain = tilted(velvet, 80.0f).r / tilted(dark, 80.0f).r;
    MESSAGE("sheen gain over the dark dielectric: head-on " << front_gain << ", at 80 degrees "
                                                            << grazing_gain);
    // Head-on the sheen lobe is faint and its albedo scaling takes a little of the base (0.97
    // here).
    CHECK(front_gain > 0.9f);
    CHECK(grazing_gain > 2.0f);
    CHECK(grazing_gain > 1.5f * front_gain);
}

TEST_CASE(
    "PBRForward layers: the lobes are per draw; a plain draw keeps the plain program's pixels") {
    test::GlErrorGuard guard;
    const Material plain = test::flat_material({0.4f, 0.5f, 0.6f}, 0.3f, 0.5f);
    Material layered = plain;
    layered.clearcoat_factor = 1.0f;
    layered.sheen_color = glm::vec3(0.5f);
    layered.sheen_roughness = 0.3f;
    layered.ior = 1.7f;
    auto render = [&](bool with_layered) {
        Scene s;
        test::add_object(s, test::make_quad(1.0f, 2.0f), plain,
                         glm::translate(glm::mat4(1.0f), {-0.5f, 0, 0}));
        test::add_object(s, test::make_quad(1.0f, 2.0f), with_layered ? layered : plain,
                         glm::translate(glm::mat4(1.0f), {0.5f, 0, 0}));
        s.lights = kLights;
        auto tf = test::make_frame(std::move(s), camera(), {kSize, kSize});
        test::ForwardRun run(*tf, options());
        std::vector<glm::vec4> px;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                px.push_back(run.pixel(x, y));
        return px;
    };
    const auto a = render(false), b = render(true);
    int same_left = 0, differ_right = 0, left = 0, right = 0;
    for (int y = 4; y < kSize - 4; ++y)
        for (int x = 2; x < kSize - 2; ++x) {
            const std::size_t i = std::size_t(y * kSize + x);
            if (a[i].r <= 0.0f) continue;  // background (the quads cover x 6..33, y 6..33)
            if (x < kSize / 2 - 2) {
                ++left;
                same_left += a[i] == b[i];
            } else if (x > kSize / 2 + 2) {
                ++right;
                differ_right += a[i] != b[i];
            }
        }
    CHECK(left > 100);
    CHECK(right > 100);
    CHECK(same_left == left);  // bit-identical
    CHECK(differ_right == right);
}
