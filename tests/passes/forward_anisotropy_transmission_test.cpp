// KHR_materials_anisotropy over KHR_materials_transmission (FACET_ANISOTROPY with
// FACET_TRANSMISSION): a glass sphere in front of a grey unlit wall, drawn through the shipped
// pipelines' transmission chain (opaque pass into scene_color, mips, then the transmissive draw).
// A sun from the camera puts a highlight at the sphere's centre; the highlight is the lit image
// minus the unlit one (what is seen through the glass cancels). The reflection lobe stretches along
// the anisotropy direction as on the opaque path (tests/passes/forward_anisotropy_test.cpp: the uv
// sphere's tangent runs along the equator, screen x at the centre), a rotation of 90° swaps the
// axes, a white background through white glass stays ≤ 1 + 2 % (furnace), and roughness 0 / 1 at
// strength 1 give no NaN.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "passes/registry.h"
#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

constexpr int kSize = 96;

const char* kPipeline = R"({
  "pipeline": "anisotropic_transmission_test",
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

DirectionalLight sun(glm::vec3 travel, float lux) {
    DirectionalLight l;
    l.direction = glm::normalize(travel);
    l.intensity = lux;
    l.casts_shadow = false;
    return l;
}

Material wall(float grey) {
    Material m;
    m.name = "wall";
    m.shading = ShadingModel::Unlit;
    m.base_color_factor = glm::vec4(glm::vec3(grey), 1.0f);
    return m;
}

Material brushed_glass(float strength, float rotation, float roughness) {
    Material m = test::flat_material(glm::vec3(1.0f), 0.0f, roughness);
    m.name = "brushed glass";
    m.transmission_factor = 1.0f;
    m.anisotropy_strength = strength;
    m.anisotropy_rotation = rotation;
    return m;
}

struct Shot {
    std::vector<glm::vec3> rgb;  // kSize × kSize, row 0 at the bottom (GL)
    bool finite = true;
};

Shot render(const Material& glass, float wall_grey, const std::vector<DirectionalLight>& lights) {
    Scene s;
    s.source = "<anisotropic glass sphere>";
    test::add_object(s, test::make_quad(12.0f, 12.0f), wall(wall_grey),
                     glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -3.0f}));
    test::add_object(s, make_uv_sphere(1.0f, 192, 96), glass, glm::mat4(1.0f));
    s.lights = lights;
    std::vector<graph::Diagnostic> diags;
    auto desc = graph::parse_pipeline(kPipeline, "anisotropic_transmission_test.json", diags);
    REQUIRE_MESSAGE(desc, graph::format_all(diags));
    graph::CompileOptions opt;
    opt.screen = {kSize, kSize};
    opt.repeat_sets = passes::builtin_registry().set_sizes(&s);
    REQUIRE(opt.repeat_sets.at("transmissive_scene") == 1);
    auto result = graph::compile(*desc, passes::builtin_registry(), opt);
    REQUIRE_MESSAGE(result.ok(), graph::format_all(result.diagnostics));
    const graph::CompiledGraph g = std::move(*result.graph);
    auto tf = test::make_frame(
        std::move(s), test::look_camera({0, 0, 4}, {0, 0, 0}, 0.5f, 20.0f, 40.0f), {kSize, kSize});
    graph::Executor ex;
    ex.set_plan(g, &tf->scene);
    ex.execute(tf->frame);
    const Image img = ex.read_back(g.output);
    Shot shot;
    for (std::size_t i = 0; i + 3 < img.f32.size(); i += std::size_t(img.channels)) {
        const glm::vec3 c(img.f32[i], img.f32[i + 1], img.f32[i + 2]);
        shot.finite = shot.finite && std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
        shot.rgb.push_back(c);
    }
    return shot;
}

// The highlight's extent (pixels) along x and y: the bounding box of the pixels (inside()) where
// the sun adds more than halfway from the median addition there (the broad glow of the
// transmission lobe) to the brightest.
struct Extent {
    int x = 0, y = 0;
    float peak = 0.0f, floor = 0.0f;
};
// Within 28 px of the image centre: the sphere (radius ~36 px) without its rim, where the
// grazing Fresnel and the transmission lobe light a bright ring.
bool inside(int x, int y) {
    const float dx = float(x) + 0.5f - 0.5f * kSize, dy = float(y) + 0.5f - 0.5f * kSize;
    return dx * dx + dy * dy < 28.0f * 28.0f;
}

Extent highlight(const Shot& lit, const Shot& dark) {
    Extent e;
    std::vector<float> add(lit.rgb.size()), on;
    for (std::size_t i = 0; i < add.size(); ++i) {
        add[i] = lit.rgb[i].g - dark.rgb[i].g;
        if (!inside(int(i % kSize), int(i / kSize))) continue;
        e.peak = std::max(e.peak, add[i]);
        if (add[i] > 1e-4f) on.push_back(add[i]);
    }
    if (!on.empty()) {
        std::nth_element(on.begin(), on.begin() + std::ptrdiff_t(on.size() / 2), on.end());
        e.floor = on[on.size() / 2];
    }
    const float level = e.floor + 0.5f * (e.peak - e.floor);
    int x0 = kSize, x1 = -1, y0 = kSize, y1 = -1;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            if (add[std::size_t(y * kSize + x)] > level && inside(x, y)) {
                x0 = std::min(x0, x);
                x1 = std::max(x1, x);
                y0 = std::min(y0, y);
                y1 = std::max(y1, y);
            }
    e.x = x1 - x0 + 1;
    e.y = y1 - y0 + 1;
    return e;
}

const std::vector<DirectionalLight> kHeadOn = {sun({0.0f, 0.0f, -1.0f}, 3.0f)};

}  // namespace

TEST_CASE("Anisotropy over transmission: the reflection highlight stretches along the direction; "
          "90° swaps the axes") {
    test::GlErrorGuard guard;
    auto extent = [](float strength, float rotation) {
        const Material m = brushed_glass(strength, rotation, 0.3f);
        const Shot lit = render(m, 0.2f, kHeadOn);
        const Shot dark = render(m, 0.2f, {});
        CHECK(lit.finite);
        return highlight(lit, dark);
    };
    const Extent iso = extent(0.0f, 0.0f);
    const Extent along = extent(0.8f, 0.0f);
    const Extent turned = extent(0.8f, 1.5707963f);
    std::printf("anisotropic glass highlight extent (px, x by y): isotropic %d x %d (peak %.3f, "
                "floor %.3f), strength 0.8 %d x %d (peak %.3f, floor %.3f), rotated 90 deg %d x "
                "%d\n",
                iso.x, iso.y, iso.peak, iso.floor, along.x, along.y, along.peak, along.floor,
                turned.x, turned.y);
    // The sun adds a real highlight (F0 0.04 × a GGX peak × 3 lux).
    CHECK(iso.peak > 0.05f);
    CHECK(std::abs(iso.x - iso.y) <= 1);
    // The same relations as the opaque path's test.
    CHECK(along.x >= 2 * along.y);
    CHECK(along.x > iso.x + 4);
    CHECK(turned.y >= 2 * turned.x);
    CHECK(std::abs(turned.y - along.x) <= 2);
    CHECK(std::abs(turned.x - along.y) <= 2);
}

TEST_CASE("Anisotropy over transmission: a white wall through white brushed glass stays <= 1 + 2 "
          "%; roughness 0 and 1 at strength 1 stay finite") {
    test::GlErrorGuard guard;
    for (const float r : {0.0f, 0.5f, 1.0f}) {
        CAPTURE(r);
        const Shot furnace = render(brushed_glass(1.0f, 0.4f, r), 1.0f, {});
        CHECK(furnace.finite);
        float top = 0.0f;
        for (const glm::vec3& c : furnace.rgb)
            top = std::max({top, c.r, c.g, c.b});
        std::printf("anisotropic glass furnace roughness %.1f: max %.4f\n", r, top);
        CHECK(top <= 1.02f);
        CHECK(top >= 0.9f);  // the wall itself (1) fills the corners
    }
    const std::vector<DirectionalLight> suns = {sun({0.0f, 0.0f, -1.0f}, 3.0f),
                                                sun({0.9f, -0.1f, 0.2f}, 3.0f)};
    for (const float r : {0.0f, 1.0f}) {
        CAPTURE(r);
        CHECK(render(brushed_glass(1.0f, 0.0f, r), 0.2f, suns).finite);
    }
}
