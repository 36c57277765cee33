// KHR_materials_transmission and KHR_materials_volume through the real compiler and executor: a
// pipeline as the shipped ones declare it (PBRForward with draws = opaque into scene_color.mip[0],
// GenerateMips, then PBRForward reading the chain), a slab in front of an unlit background of two
// colours, no lights and no ambient, so every pixel of the slab is what it transmits. Checked: the
// background shows through tinted by the base colour (× the dielectric's Fresnel, twice, as the
// Khronos renderer), roughness blurs it unless the ior is 1, absorption is attenuationColor^(t/d)
// per channel with t × the node's scale, ior 1 does not shift what is seen, the transmitted light
// never exceeds what is behind (furnace), and nothing is NaN. A scene without transmission
// compiles the shipped pipelines without the opaque passes and without scene-colour memory.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "passes/registry.h"
#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

constexpr graph::Extent kSize{64, 64};

const char* kPipeline = R"({
  "pipeline": "transmission_test",
  "resources": {
    "scene_color": {"format": "rgba16f", "size": [256, 256], "mips": "full"},
    "scene_depth": {"format": "depth32f", "size": [256, 256]},
    "hdr": {"format": "rgba32f", "size": "screen"}
  },
  "passes": [
    {"name": "opaque", "type": "PBRForward", "repeat": "transmissive_scene",
     "outputs": {"color": "scene_color.mip[0]", "depth": "scene_depth"},
     "params": {"draws": "opaque", "ambient": 0, "clear_color": [0, 0, 0]}},
    {"name": "scene_mips", "type": "GenerateMips", "repeat": "transmissive_scene",
     "inputs": {"src": "scene_color.mip[0]"}, "outputs": {"dst": "scene_color.mip[1..8]"}},
    {"name": "forward", "type": "PBRForward",
     "inputs": {"scene_color": "scene_color"},
     "outputs": {"color": "hdr", "depth": "depth"},
     "params": {"ambient": 0, "clear_color": [0, 0, 0]}}
  ],
  "output": "hdr"
})";

Material unlit(glm::vec3 c) {
    Material m;
    m.name = "background";
    m.shading = ShadingModel::Unlit;
    m.base_color_factor = glm::vec4(c, 1.0f);
    return m;
}

struct Slab {
    Material material;
    float tilt_deg = 0.0f;  // about +Y
    float scale = 1.0f;     // uniform node scale
};

// Background: left half `left`, right half `right` (an edge at x = 0), 2 units behind the slab.
Image render(const Slab& slab, glm::vec3 left = {1.0f, 0.2f, 0.1f},
             glm::vec3 right = {0.1f, 0.3f, 1.0f},
             const std::vector<DirectionalLight>& lights = {}) {
    Scene s;
    test::add_object(s, test::make_quad(4.0f, 8.0f), unlit(left),
                     glm::translate(glm::mat4(1.0f), {-2.0f, 0.0f, -2.0f}));
    test::add_object(s, test::make_quad(4.0f, 8.0f), unlit(right),
                     glm::translate(glm::mat4(1.0f), {2.0f, 0.0f, -2.0f}));
    const glm::mat4 t = glm::rotate(glm::mat4(1.0f), glm::radians(slab.tilt_deg), {0, 1, 0}) *
                        glm::scale(glm::mat4(1.0f), glm::vec3(slab.scale));
    test::add_object(s, test::make_quad(2.4f / slab.scale, 2.4f / slab.scale), slab.material, t);
    s.lights = lights;

    std::vector<graph::Diagnostic> diags;
    auto desc = graph::parse_pipeline(kPipeline, "transmission_test.json", diags);
    REQUIRE_MESSAGE(desc, graph::format_all(diags));
    graph::CompileOptions opt;
    opt.screen = kSize;
    opt.repeat_sets = passes::builtin_registry().set_sizes(&s);
    auto result = graph::compile(*desc, passes::builtin_registry(), opt);
    REQUIRE_MESSAGE(result.ok(), graph::format_all(result.diagnostics));
    const graph::CompiledGraph g = std::move(*result.graph);
    auto tf = test::make_frame(std::move(s),
                               test::look_camera({0, 0, 4}, {0, 0, 0}, 0.5f, 20.0f, 40.0f), kSize);
    graph::Executor ex;
    ex.set_plan(g, &tf->scene);
    ex.execute(tf->frame);
    return ex.read_back(g.output);
}

// Pixel (x right, y down).
glm::vec3 px(const Image& img, int x, int y) {
    const std::size_t i =
        (std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * std::size_t(img.channels);
    return {img.f32[i], img.f32[i + 1], img.f32[i + 2]};
}

Material glass(glm::vec3 base, float roughness = 0.0f) {
    Material m = test::flat_material(base, 0.0f, roughness);
    m.name = "glass";
    m.transmission_factor = 1.0f;
    return m;
}

// Karis's analytic split-sum fit, as common/transmission.glsl uses it without IBL.
glm::vec2 env_brdf_approx(float ndotv, float roughness) {
    const glm::vec4 c0(-1.0f, -0.0275f, -0.572f, 0.022f), c1(1.0f, 0.0425f, 1.04f, -0.04f);
    const glm::vec4 r = roughness * c0 + c1;
    const float a004 = std::min(r.x * r.x, std::exp2(-9.28f * ndotv)) * r.x + r.y;
    return glm::vec2(-1.04f, 1.04f) * a004 + glm::vec2(r.z, r.w);
}

// The red channel's 10-90 % transition along row y: pixels strictly between the two levels.
int edge_width(const Image& img, int y) {
    float lo = 1e9f, hi = -1e9f;
    for (int x = 20; x < 44; ++x) {
        lo = std::min(lo, px(img, x, y).r);
        hi = std::max(hi, px(img, x, y).r);
    }
    int n = 0;
    for (int x = 20; x < 44; ++x) {
        const float f = (px(img, x, y).r - lo) / std::max(hi - lo, 1e-6f);
        n += f > 0.1f && f < 0.9f;
    }
    return n;
}

// First x (left to right) where the red channel falls below the middle of its range on row y.
float edge_position(const Image& img, int y) {
    float lo = 1e9f, hi = -1e9f;
    for (int x = 8; x < 56; ++x) {
        lo = std::min(lo, px(img, x, y).r);
        hi = std::max(hi, px(img, x, y).r);
    }
    const float mid = 0.5f * (lo + hi);
    for (int x = 9; x < 56; ++x) {
        const float a = px(img, x - 1, y).r, b = px(img, x, y).r;
        if (a >= mid && b < mid) return float(x - 1) + (a - mid) / std::max(a - b, 1e-6f);
    }
    return -1.0f;
}

}  // namespace

TEST_CASE("transmission: a thin slab shows the background behind it, tinted by its base colour") {
    test::GlErrorGuard guard;
    const glm::vec3 base(0.8f, 0.9f, 0.5f), left(1.0f, 0.2f, 0.1f), right(0.1f, 0.3f, 1.0f);
    const Image img = render({glass(base)}, left, right);
    // Normal incidence (the view's centre): (1 − F)² with F = 0.04 A + B.
    const glm::vec2 ab = env_brdf_approx(1.0f, 0.0f);
    const float through = (1.0f - (0.04f * ab.x + ab.y)) * (1.0f - (0.04f * ab.x + ab.y));
    for (const auto& [x, bg] : {std::pair{26, left}, std::pair{37, right}}) {
        CAPTURE(x);
        const glm::vec3 got = px(img, x, 32);
        for (int c = 0; c < 3; ++c)
            CHECK(got[c] == doctest::Approx(bg[c] * base[c] * through).epsilon(0.01));
    }
    // The same slab without transmission is black here (no light, no ambient): it was the light
    // from behind.
    Material opaque = glass(base);
    opaque.transmission_factor = 0.0f;
    const Image dark = render({opaque}, left, right);
    CHECK(px(dark, 26, 32) == glm::vec3(0.0f));
    // Half transmission, half the light.
    Material half = glass(base);
    half.transmission_factor = 0.5f;
    const Image halved = render({half}, left, right);
    CHECK(px(halved, 26, 32).r == doctest::Approx(0.5f * px(img, 26, 32).r).epsilon(0.01));
}

TEST_CASE("transmission: roughness blurs the background (the level rises), ior 1 does not") {
    test::GlErrorGuard guard;
    const int sharp = edge_width(render({glass(glm::vec3(1.0f), 0.0f)}), 32);
    const int rough = edge_width(render({glass(glm::vec3(1.0f), 0.6f)}), 32);
    Material ior1 = glass(glm::vec3(1.0f), 0.6f);
    ior1.ior = 1.0f;
    const int rough_ior1 = edge_width(render({ior1}), 32);
    MESSAGE("edge width in pixels: smooth " << sharp << ", roughness 0.6 " << rough << ", ior 1 "
                                            << rough_ior1);
    CHECK(sharp <= 2);
    CHECK(rough >= sharp + 3);
    CHECK(rough_ior1 <= 2);
}

TEST_CASE("transmission: attenuation darkens as attenuationColor^(t / d) per channel, t × the "
          "node's scale") {
    test::GlErrorGuard guard;
    const glm::vec3 color(0.8f, 0.5f, 0.2f);
    const float d = 0.5f;
    Material thin = glass(glm::vec3(1.0f));
    thin.attenuation_color = color;
    thin.attenuation_distance = d;
    const glm::vec3 ref = px(render({thin}, glm::vec3(1.0f), glm::vec3(1.0f)), 32, 32);
    for (float scale : {1.0f, 2.0f})
        for (float t : {0.25f, 0.5f, 1.0f}) {
            CAPTURE(scale);
            CAPTURE(t);
            Material m = thin;
            m.thickness_factor = t;
            const glm::vec3 got =
                px(render({m, 0.0f, scale}, glm::vec3(1.0f), glm::vec3(1.0f)), 32, 32);
            for (int c = 0; c < 3; ++c) {
                const float expect = std::exp(std::log(color[c]) * t * scale / d);  // = c^(t s / d)
                CHECK(got[c] / ref[c] == doctest::Approx(expect).epsilon(0.01));
            }
        }
}

TEST_CASE("transmission: ior 1 shifts nothing through a thick tilted slab, ior 1.5 refracts") {
    test::GlErrorGuard guard;
    Material thin = glass(glm::vec3(1.0f));
    const float direct = edge_position(render({thin, 35.0f}), 32);
    Material thick = thin;
    thick.thickness_factor = 1.0f;
    thick.ior = 1.0f;
    const float ior1 = edge_position(render({thick, 35.0f}), 32);
    thick.ior = 1.5f;
    const float ior15 = edge_position(render({thick, 35.0f}), 32);
    MESSAGE("edge at x: thin " << direct << ", thick ior 1 " << ior1 << ", thick ior 1.5 "
                               << ior15);
    REQUIRE(direct > 0.0f);
    CHECK(std::abs(ior1 - direct) < 0.25f);
    CHECK(std::abs(ior15 - direct) > 2.0f);
}

TEST_CASE("transmission: furnace (a white background stays ≤ 1 + 2 %), zero thickness, no NaN") {
    test::GlErrorGuard guard;
    DirectionalLight front;
    front.direction = glm::normalize(glm::vec3(0.2f, -0.3f, -1.0f));
    front.intensity = 2.0f;
    front.casts_shadow = false;
    DirectionalLight behind = front;
    behind.direction = glm::vec3(0.0f, 0.0f, 1.0f);  // from behind the slab, towards the camera
    float worst = 0.0f;
    int nonfinite = 0;
    for (float roughness : {0.0f, 0.5f, 1.0f})
        for (float ior : {1.0f, 1.5f, 3.0f})
            for (float thickness : {0.0f, 1.0f})
                for (float metallic : {0.0f, 1.0f})
                    for (float tilt : {0.0f, 85.0f}) {
                        Material m = glass(glm::vec3(1.0f), roughness);
                        m.ior = ior;
                        m.thickness_factor = thickness;
                        m.metallic_factor = metallic;
                        const Image furnace = render({m, tilt}, glm::vec3(1.0f), glm::vec3(1.0f));
                        const Image lit =
                            render({m, tilt}, glm::vec3(1.0f), glm::vec3(1.0f), {front, behind});
                        for (std::size_t i = 0; i < furnace.f32.size(); ++i) {
                            worst = std::max(worst, furnace.f32[i]);
                            nonfinite +=
                                !std::isfinite(furnace.f32[i]) + !std::isfinite(lit.f32[i]);
                        }
                    }
    MESSAGE("furnace: brightest channel " << worst);
    CHECK(worst <= 1.02f);
    CHECK(nonfinite == 0);
}

TEST_CASE("transmission: without a transmissive material the shipped pipelines cull the opaque "
          "passes and their memory") {
    for (const char* file : {"forward.json", "forward_ibl.json", "forward_noshadow.json"}) {
        CAPTURE(file);
        std::vector<graph::Diagnostic> diags;
        auto desc =
            graph::load_pipeline(std::string(FACET_SOURCE_ROOT) + "/pipelines/" + file, diags);
        REQUIRE(desc);
        for (int transmissive : {0, 1}) {
            CAPTURE(transmissive);
            graph::CompileOptions opt;
            opt.screen = {320, 240};
            opt.with_set("shadow_lights", 1)
                .with_set("point_shadow_lights", 0)
                .with_set("transmissive_scene", transmissive)
                .with_set("sheen_scene", 0);
            auto result = graph::compile(*desc, passes::builtin_registry(), opt);
            REQUIRE_MESSAGE(result.ok(), graph::format_all(result.diagnostics));
            const graph::CompiledGraph& g = *result.graph;
            bool opaque_runs = false, scene_color = false;
            for (const auto& p : g.passes)
                opaque_runs = opaque_runs || p.name.rfind("opaque", 0) == 0 ||
                              p.name.rfind("scene_mips", 0) == 0;
            for (const auto& r : g.resources)
                scene_color = scene_color || r.name.rfind("scene_", 0) == 0;
            CHECK(opaque_runs == (transmissive == 1));
            CHECK(scene_color == (transmissive == 1));
        }
    }
}
