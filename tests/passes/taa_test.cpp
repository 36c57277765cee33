// TAA: the first frame (history invalid) is the current input exactly; a still, unjittered
// constant input stays exactly constant however long it accumulates; and a still camera's
// jittered frames converge to the 16x supersampled image (rendered at 4x4 the size and box-
// filtered, as pipelines/reference.json does), far below the error of one 1x frame.
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "graph/runtime/jitter.h"
#include "passes/registry.h"
#include "tests/passes/pass_harness.h"
#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

constexpr int kW = 24, kH = 16;

std::vector<float> random_rgba(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 4.0f);  // HDR values
    std::vector<float> v(std::size_t(kW) * kH * 4);
    for (std::size_t i = 0; i < v.size(); ++i)
        v[i] = (i % 4 == 3) ? 1.0f : u(rng);
    return v;
}

test::TestTexture depth_texture(float d) {
    test::TestTexture t = test::make_texture({graph::Format::Depth32F, kW, kH, 1, 1}, "test/depth");
    glClearTexImage(t.texture.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
    return t;
}

// A still camera's frame data (no jitter).
graph::FrameData still_frame() {
    graph::FrameData f;
    f.screen = {kW, kH};
    f.view = glm::lookAt(glm::vec3(0, 0, 3), glm::vec3(0), glm::vec3(0, 1, 0));
    f.projection = glm::perspective(glm::radians(45.0f), float(kW) / float(kH), 0.1f, 10.0f);
    graph::apply_jitter(f, false);
    return f;
}

// Values as stored in an RGBA16F texture (what the pass reads back from its history).
std::vector<float> as_half(const std::vector<float>& v) {
    test::TestTexture t = test::make_float_texture(kW, kH, v, graph::Format::RGBA16F);
    return test::read_rgba(t.view);
}

}  // namespace

TEST_CASE("TAA: the first frame (history invalid or missing) is the current input exactly") {
    test::GlErrorGuard guard;
    const auto input = as_half(random_rgba(1));
    auto color = test::make_float_texture(kW, kH, input, graph::Format::RGBA16F);
    auto history = test::make_float_texture(kW, kH, random_rgba(2), graph::Format::RGBA16F);
    auto depth = depth_texture(0.5f);
    for (const bool bound : {false, true}) {
        CAPTURE(bound);
        test::PassHarness p("TAA");
        p.input("color", color.view);
        p.input("depth", depth.view);
        if (bound) p.input("history", history.view);  // bound but invalid: ignored
        const auto& out = p.output("color", {graph::Format::RGBA16F, kW, kH, 1, 1});
        graph::FrameData frame = still_frame();
        p.run(frame);
        CHECK(test::read_rgba(out) == input);
    }
}

TEST_CASE("TAA: a still, unjittered constant input stays exactly constant") {
    test::GlErrorGuard guard;
    const auto input = as_half(random_rgba(3));  // constant in time, not in space
    auto color = test::make_float_texture(kW, kH, input, graph::Format::RGBA16F);
    auto depth = depth_texture(0.7f);
    test::TestTexture ping = test::make_float_texture(kW, kH, input, graph::Format::RGBA16F);
    for (const bool clamp : {true, false}) {
        CAPTURE(clamp);
        test::PassHarness p("TAA");
        p.set("clamp", clamp);
        p.input("color", color.view);
        p.input("depth", depth.view);
        graph::FrameData frame = still_frame();
        // Frame 0 fills the history; frames 1..40 read last frame's output (a copy, as the
        // executor makes it) with history_valid() true: the running mean, then the feedback floor.
        const auto& out = p.output("color", {graph::Format::RGBA16F, kW, kH, 1, 1});
        p.input("history", ping.view);
        p.run(frame);
        p.set_history_valid(true);
        for (int k = 1; k <= 40; ++k) {
            glCopyImageSubData(out.texture, GL_TEXTURE_2D, 0, 0, 0, 0, ping.texture.id(),
                               GL_TEXTURE_2D, 0, 0, 0, 0, kW, kH, 1);
            p.run(frame);
        }
        CHECK(test::read_rgba(out) == input);
    }
}

namespace {

// An emissive quad rotated so its edges cross pixels at every coverage, on black.
std::unique_ptr<test::TestFrame> edge_frame(graph::Extent size) {
    Scene s;
    Material m = test::flat_material(glm::vec3(0.0f), 0.0f, 1.0f);
    m.emissive_factor = glm::vec3(1.0f, 0.6f, 0.2f);
    test::add_object(s, test::make_quad(1.6f, 1.6f), m,
                     glm::rotate(glm::mat4(1.0f), glm::radians(17.0f), glm::vec3(0, 0, 1)));
    return test::make_frame(std::move(s),
                            test::look_camera({0, 0, 3}, {0, 0, 0}, 1.0f, 10.0f, 45.0f), size);
}

constexpr graph::Extent kEdgeSize{48, 48};
const char* kForward = R"({"name": "forward", "type": "PBRForward",
     "outputs": {"color": "hdr", "depth": "depth"},
     "params": {"ambient": 0.0, "clear_color": [0, 0, 0]}})";

graph::CompiledGraph compile_json(const std::string& json) {
    std::vector<graph::Diagnostic> d;
    auto desc = graph::parse_pipeline(json, "taa_test.json", d);
    INFO(graph::format_all(d));
    REQUIRE(desc.has_value());
    graph::CompileOptions o;
    o.screen = kEdgeSize;
    o.with_set("shadow_lights", 0)
        .with_set("point_shadow_lights", 0)
        .with_set("transmissive_scene", 0);
    auto r = graph::compile(*desc, passes::builtin_registry(), o);
    INFO(graph::format_all(r.diagnostics));
    REQUIRE(r.graph.has_value());
    return std::move(*r.graph);
}

// Renders `frames` frames (jittered when the plan asks) and returns the output, linear RGBA.
std::vector<float> render(const graph::CompiledGraph& g, int frames) {
    auto tf = edge_frame(kEdgeSize);
    graph::Executor ex;
    ex.set_plan(g, &tf->scene);
    const glm::mat4 projection = tf->frame.projection;
    for (int k = 0; k < frames; ++k) {
        tf->frame.frame_index = std::uint64_t(k);
        tf->frame.projection = projection;
        graph::apply_jitter(tf->frame, graph::wants_jitter(g));
        ex.execute(tf->frame);
    }
    return ex.read_back(g.output).f32;
}

double rmse(const std::vector<float>& a, const std::vector<float>& b) {
    REQUIRE(a.size() == b.size());
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (i % 4 == 3) continue;
        sum += double(a[i] - b[i]) * double(a[i] - b[i]);
        ++n;
    }
    return std::sqrt(sum / double(n));
}

}  // namespace

TEST_CASE("TAA: a still camera converges to the 16x supersampled image, far below 1x") {
    test::GlErrorGuard guard;
    const auto reference = render(compile_json(std::string(R"({
  "resources": {"hdr": {"format": "rgba16f", "size": {"scale": 4}},
                "depth": {"format": "depth32f", "size": {"scale": 4}}},
  "passes": [)") + kForward + R"(,
    {"name": "down", "type": "Downsample", "inputs": {"src": "hdr"}, "outputs": {"dst": "ss"},
     "params": {"factor": 4}}],
  "output": "ss"})"),
                                  1);
    const auto one = render(compile_json(std::string(R"({
  "resources": {"hdr": {"format": "rgba16f"}},
  "passes": [)") + kForward + R"(], "output": "hdr"})"),
                            1);
    const graph::CompiledGraph taa = compile_json(std::string(R"({
  "resources": {"hdr": {"format": "rgba16f"}, "taa": {"history": true}},
  "passes": [)") + kForward + R"(,
    {"name": "taa", "type": "TAA", "inputs": {"color": "hdr", "depth": "depth", "history": "taa.prev"},
     "outputs": {"color": "taa"}}],
  "output": "taa"})");
    REQUIRE(graph::wants_jitter(taa));
    const double e1 = rmse(one, reference);
    std::vector<double> e;
    for (const int n : {1, 4, 16, 32})
        e.push_back(rmse(render(taa, n), reference));
    MESSAGE("RMSE against 16x: 1x " << e1 << "; TAA after 1, 4, 16, 32 frames " << e[0] << " "
                                    << e[1] << " " << e[2] << " " << e[3]);
    // Measured (llvmpipe): 1x 0.044; TAA 0.049, 0.023, 0.0094, 0.0066 (linear RGB RMSE).
    CHECK(e1 > 0.01);  // the edges alias at 1x
    // Frame 1 has no history: one 1x frame, jittered (worse or better than the centred one).
    CHECK(e[0] > 0.5 * e1);
    CHECK(e[0] < 1.5 * e1);
    CHECK(e[1] < 0.6 * e1);
    CHECK(e[2] < e[1]);
    CHECK(e[3] < e[2]);  // still converging at 32 frames
    CHECK(e[3] < 0.2 * e1);
    CHECK(e[3] < 0.01);  // the stated error after 32 frames
}
