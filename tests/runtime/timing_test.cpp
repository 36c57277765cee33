// Per-pass timing: one report entry per executed pass (none for culled ones or passes that
// did not run), GPU times from the query ring, medians, JSON for `facet render --stats`.
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "graph/runtime/executor.h"
#include "graph/runtime/timing.h"
#include "tests/runtime/runtime_support.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
using namespace facet::graph;
using namespace facet::test::rt;

namespace {
CompiledGraph three_passes() {
    PlanBuilder b("timed", {32, 32});
    const int a = b.resource("a", Format::RGBA16F);
    const int c = b.resource("c", Format::RGBA16F);
    const int o = b.resource("o", Format::RGBA8);
    b.output(b.pass("first", gradient_type()), "out", {a});
    b.output(b.pass("bake_once", once_type()), "out", {c});
    const int p = b.pass("third", add_type());
    b.input(p, "a", {a});
    b.fallback(p, "b");
    b.output(p, "out", {o});
    b.culled("unused_blur", "output 'blurred' not read by anything reaching 'o'");
    b.set_output(o);
    return b.build();
}
}  // namespace

TEST_CASE("the timing report has one entry per executed pass and none for culled ones") {
    test::GlErrorGuard guard;
    Executor ex;
    ex.set_timing_window(8);
    ex.set_plan(three_passes(), nullptr);
    FrameData frame;
    for (int i = 0; i < 20; ++i)
        ex.execute(frame);
    ex.flush_timings();
    FrameReport r = ex.report();
    CHECK(r.frames == 8);
    // "bake_once" ran in frame 0 only, outside the 8-frame window.
    REQUIRE(r.passes.size() == 2);
    CHECK(r.passes[0].pass == "first");
    CHECK(r.passes[0].type == "Gradient");
    CHECK(r.passes[1].pass == "third");
    for (const auto& p : r.passes) {
        CHECK(p.cpu_samples == 8);
        CHECK(p.gpu_samples == 8);
        CHECK(p.gpu_ms > 0.0);
        CHECK(p.cpu_ms > 0.0);
    }
    CHECK(r.frame_cpu_ms > 0.0);
    // The frame's GPU time is the sum of its passes' (double rounding only).
    CHECK_REL(r.frame_gpu_ms, r.passes[0].gpu_ms + r.passes[1].gpu_ms, 1e-12);

    const auto j = nlohmann::json::parse(r.to_json());
    CHECK(j["frames"] == 8);
    REQUIRE(j["passes"].size() == 2);
    CHECK(j["passes"][0]["pass"] == "first");
    CHECK(j["passes"][1]["gpu_ms"].get<double>() > 0.0);
    for (const auto& p : j["passes"])
        CHECK(p["pass"] != "unused_blur");

    // A recompile without "third": its entry goes with it.
    PlanBuilder b("smaller", {32, 32});
    b.output(b.pass("first", gradient_type()), "out", {b.resource("a", Format::RGBA16F)});
    ex.set_plan(b.build(), nullptr);
    for (int i = 0; i < 8; ++i)
        ex.execute(frame);
    ex.flush_timings();
    r = ex.report();
    REQUIRE(r.passes.size() == 1);
    CHECK(r.passes[0].pass == "first");
}

TEST_CASE("timer queries are read without stalling: results arrive frames later") {
    test::GlErrorGuard guard;
    Executor ex;
    ex.set_plan(three_passes(), nullptr);
    FrameData frame;
    ex.execute(frame);
    // Right after one frame nothing forces the GPU: the report may have no GPU sample yet,
    // but it has the CPU ones; flush_timings() then collects everything.
    FrameReport r = ex.report();
    REQUIRE(r.passes.size() == 3);
    CHECK(r.passes[0].cpu_samples == 1);
    CHECK(r.passes[0].gpu_samples <= 1);
    ex.flush_timings();
    r = ex.report();
    CHECK(r.passes[0].gpu_samples == 1);
}

TEST_CASE("disabled timing records nothing") {
    test::GlErrorGuard guard;
    Executor ex;
    ex.set_timing_enabled(false);
    ex.set_plan(three_passes(), nullptr);
    FrameData frame;
    for (int i = 0; i < 3; ++i)
        ex.execute(frame);
    ex.flush_timings();
    CHECK(ex.report().passes.empty());
}

TEST_CASE("SampleWindow medians") {
    SampleWindow w;
    w.reset(4);
    CHECK(w.median(0) == 0.0);
    for (int i = 1; i <= 6; ++i)
        w.push(std::uint64_t(i), double(i * 10));  // keeps 30, 40, 50, 60
    int n = 0;
    CHECK(w.median(0, &n) == 45.0);
    CHECK(n == 4);
    CHECK(w.median(5, &n) == 55.0);
    CHECK(n == 2);
    CHECK(w.median(6) == 60.0);
}
