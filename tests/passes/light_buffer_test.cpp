// The receivers' light buffers are the plan's (scratch buffers sized by the "light_records"
// set): a plan compiled for the scene's records holds them all; a plan compiled for fewer keeps
// the first ones it holds (never writing past its buffer: a GL error) and renders what a scene
// of only those lights renders.
#include <cstring>
#include <filesystem>

#include <doctest/doctest.h>

#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "passes/light_block.h"
#include "passes/registry.h"
#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

constexpr graph::Extent kSize{32, 24};

// Twelve unshadowed point lights around the box: each adds light somewhere on the plane.
Scene lit_scene(int lights) {
    Scene s = test::plane_and_box_scene({});
    s.lights.clear();
    for (int i = 0; i < lights; ++i) {
        Light l;
        l.type = LightType::Point;
        const float a = float(i) * 0.5236f;  // 30 degrees apart
        l.position = glm::vec3(3.0f * std::cos(a), 1.5f + 0.1f * float(i), 3.0f * std::sin(a));
        l.color = glm::vec3(1.0f, 0.5f + 0.04f * float(i), 0.25f);
        l.intensity = 4.0f;
        s.lights.push_back(l);
    }
    return s;
}

graph::CompiledGraph compile_forward(int records) {
    std::vector<graph::Diagnostic> diags;
    const auto desc = graph::load_pipeline(
        (std::filesystem::path(FACET_SOURCE_ROOT) / "pipelines/forward_noshadow.json").string(),
        diags);
    REQUIRE_MESSAGE(desc, graph::format_all(diags));
    graph::CompileOptions opt;
    opt.screen = kSize;
    opt.with_set("shadow_lights", 0)
        .with_set("point_shadow_lights", 0)
        .with_set("transmissive_scene", 0)
        .with_set("sheen_scene", 0)
        .with_set(passes::kLightRecordsSet, records);
    auto r = graph::compile(*desc, passes::builtin_registry(), opt);
    REQUIRE_MESSAGE(r.ok(), graph::format_all(r.diagnostics));
    return std::move(*r.graph);
}

Image render_hdr(const graph::CompiledGraph& g, Scene scene) {
    const Camera cam = test::look_camera({0.0f, 4.0f, 7.0f}, {0.0f, 0.5f, 0.0f});
    auto tf = test::make_frame(std::move(scene), cam, kSize);
    graph::Executor ex;
    ex.set_plan(g, &tf->scene);
    ex.execute(tf->frame);
    return ex.read_back(g.find_resource("hdr"));
}

bool same_pixels(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.f32.size() == b.f32.size() &&
           std::memcmp(a.f32.data(), b.f32.data(), a.f32.size() * sizeof(float)) == 0;
}

}  // namespace

TEST_CASE("light buffers: sized by the scene's light records, and a plan for fewer keeps the "
          "first lights it holds") {
    test::GlErrorGuard guard;
    const Scene twelve = lit_scene(12);
    REQUIRE(passes::light_records(&twelve).size() == 12);
    const graph::CompiledGraph fitting = compile_forward(12);
    const int lights = fitting.find_resource("forward/lights");
    REQUIRE(lights >= 0);
    CHECK(fitting.resources[std::size_t(lights)].desc.bytes() == 12 * 176);
    CHECK(
        fitting.resources[std::size_t(fitting.find_resource("forward/light_block"))].desc.bytes() ==
        64);

    // Compiled for no records: the buffer holds kMinLightRecords (8) of the twelve.
    const graph::CompiledGraph small = compile_forward(0);
    CHECK(small.resources[std::size_t(small.find_resource("forward/lights"))].desc.bytes() ==
          std::uint64_t(passes::kMinLightRecords) * 176);
    const Image first_eight = render_hdr(small, lit_scene(8));
    const Image truncated = render_hdr(small, lit_scene(12));
    CHECK(same_pixels(truncated, first_eight));
    // With a buffer for all twelve, the other four add light.
    const Image all = render_hdr(fitting, lit_scene(12));
    CHECK_FALSE(same_pixels(all, first_eight));
    double sum_all = 0.0, sum_eight = 0.0;
    for (std::size_t i = 0; i < all.f32.size(); i += 4) {
        sum_all += all.f32[i];
        sum_eight += first_eight.f32[i];
    }
    CHECK(sum_all > sum_eight);
}
