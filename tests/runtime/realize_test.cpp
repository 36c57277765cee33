// Realization: aliasing really shares textures and changes nothing in the output; a steady
// frame allocates no GL object; set_plan() rebuilds only what changed.
#include <doctest/doctest.h>

#include "core/gl/objects.h"
#include "graph/runtime/executor.h"
#include "tests/runtime/runtime_support.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
using namespace facet::graph;
using namespace facet::test::rt;

namespace {

// gradient → a; a + fill → b; b + a → c (a dies here); fill → d; c + d → e ... so that a, c
// and later temporaries can share textures when aliasing is on.
PlanBuilder chain(Extent screen = {16, 12}) {
    PlanBuilder b("chain", screen);
    const int a = b.resource("a", Format::RGBA16F);
    const int k = b.resource("k", Format::RGBA16F);
    const int bb = b.resource("b", Format::RGBA16F);
    const int c = b.resource("c", Format::RGBA16F);
    const int d = b.resource("d", Format::RGBA16F);
    const int e = b.resource("e", Format::RGBA16F);
    const int small = b.resource("small", Format::RGBA8, 4, 4);  // fixed size: survives a resize
    const int out = b.resource("out", Format::RGBA16F);

    ParamSet scale;
    scale.set("scale", 3.0f);
    b.output(b.pass("gradient", gradient_type(), scale), "out", {a});
    b.output(b.pass("konst", fill_type(), fill_params({0.5f, 0.25f, 2.0f}, 1)), "out", {k});
    int p = b.pass("add_ak", add_type());
    b.input(p, "a", {a});
    b.input(p, "b", {k});
    b.output(p, "out", {bb});
    p = b.pass("add_ba", add_type());
    b.input(p, "a", {bb});
    b.input(p, "b", {a});
    b.output(p, "out", {c});
    b.output(b.pass("fill_d", fill_type(), fill_params({-1.0f, 0.125f, 0.0f}, 0.5f)), "out", {d});
    p = b.pass("add_cd", add_type());
    b.input(p, "a", {c});
    b.input(p, "b", {d});
    b.output(p, "out", {e});
    b.output(b.pass("small", fill_type(), fill_params({0.2f, 0.2f, 0.2f})), "out", {small});
    p = b.pass("final", add_type());
    b.input(p, "a", {e});
    b.input(p, "b", {e});
    b.output(p, "out", {out});
    b.set_output(out);
    return b;
}

}  // namespace

TEST_CASE(
    "aliasing on and off give bit-identical output, and aliased resources share one texture") {
    test::GlErrorGuard guard;
    const PlanBuilder b = chain();
    const CompiledGraph aliased = b.build(true);
    const CompiledGraph separate = b.build(false);
    REQUIRE(aliased.physical.size() < separate.physical.size());
    REQUIRE(separate.physical.size() == separate.resources.size());

    Image with, without;
    FrameData frame;
    {
        Executor ex;
        ex.set_plan(aliased, nullptr);
        ex.execute(frame);
        ex.execute(frame);  // a second frame: aliased textures hold the last user's data
        with = ex.read_back(aliased.output);
        // Resources sharing a physical texture get the same GL texture.
        for (const auto& ph : aliased.physical)
            for (int r : ph.resources)
                CHECK(ex.view(r).texture == ex.view(ph.resources[0]).texture);
        CHECK(ex.realize_stats().textures_created == int(aliased.physical.size()));
    }
    {
        Executor ex;
        ex.set_plan(separate, nullptr);
        ex.execute(frame);
        ex.execute(frame);
        without = ex.read_back(separate.output);
    }
    CHECK(bit_identical(with, without));
    // And the frame is right: out = 2 * (gradient*3*2 + k + d).
    const float x0 = 0.5f / 16.0f * 3.0f;
    // The chain is RGBA16F and every value in it (3/32, 0.5, −1, ...) is exact in half float:
    // one half ulp at 0.625 (2^-11) allows the gradient's own float rounding. Was epsilon(2e-3),
    // ±3.3e-3 (6 half ulps).
    CHECK_ABS(with.f32[(11 * 16 + 0) * 4 + 0], 2.0f * (2 * x0 + 0.5f - 1.0f), 1.0 / 2048.0);
    CHECK_REL(with.f32[3], 2.0f * (2.0f + 1.0f + 0.5f), 1e-6);
}

TEST_CASE("a steady-state frame allocates no GL object (100 frames)") {
    test::GlErrorGuard guard;
    const CompiledGraph g = chain().build(true);
    Executor ex;
    ex.set_plan(g, nullptr);
    FrameData frame;
    for (int i = 0; i < 5; ++i)
        ex.execute(frame);  // warm up the timer ring
    const gl::LiveCounts before = gl::live_counts();
    for (int i = 0; i < 100; ++i) {
        frame.frame_index = std::uint64_t(i);
        ex.execute(frame);
    }
    const gl::LiveCounts after = gl::live_counts();
    CHECK(after.textures == before.textures);
    CHECK(after.framebuffers == before.framebuffers);
    CHECK(after.queries == before.queries);
    CHECK(after.created == before.created);
    CHECK(after == before);
}

TEST_CASE("set_plan() keeps what survives: same plan, resize, recompile") {
    test::GlErrorGuard guard;
    Executor ex;
    counters() = {};
    const CompiledGraph g = chain({16, 12}).build(true);
    ex.set_plan(g, nullptr);
    const int passes = int(g.passes.size());
    CHECK(ex.realize_stats().passes_created == passes);
    CHECK(counters().prepares == passes);
    FrameData frame;
    ex.execute(frame);

    SUBCASE("the same plan again: nothing is created, every pass is prepared again") {
        const gl::LiveCounts before = gl::live_counts();
        ex.set_plan(g, nullptr);
        CHECK(gl::live_counts() == before);
        const RealizeStats s = ex.realize_stats();
        CHECK(s.textures_created == 0);
        CHECK(s.textures_reused == int(g.physical.size()));
        CHECK(s.framebuffers_created == 0);
        CHECK(s.passes_kept == passes);
        CHECK(counters().creates == passes);
        CHECK(counters().prepares == 2 * passes);
    }
    SUBCASE("a resize recreates only the screen-sized textures") {
        int small_index = -1;
        for (std::size_t i = 0; i < g.resources.size(); ++i)
            if (g.resources[i].name == "small") small_index = int(i);
        const GLuint small_tex = ex.view(small_index).texture;
        const CompiledGraph resized = chain({20, 10}).build(true);
        ex.set_plan(resized, nullptr);
        const RealizeStats s = ex.realize_stats();
        CHECK(s.textures_reused == 1);
        CHECK(s.textures_created == int(resized.physical.size()) - 1);
        CHECK(s.passes_kept == passes);
        CHECK(ex.view(small_index).texture == small_tex);
        ex.execute(frame);
        const Image out = ex.read_back(resized.output);
        CHECK(out.width == 20);
        CHECK(out.height == 10);
    }
    SUBCASE("a recompile that drops a pass and adds one keeps the rest") {
        PlanBuilder b("edited", {16, 12});
        const int a = b.resource("a", Format::RGBA16F);
        const int out = b.resource("out", Format::RGBA16F);
        ParamSet scale;
        scale.set("scale", 3.0f);
        b.output(b.pass("gradient", gradient_type(), scale), "out", {a});  // survives
        const int p = b.pass("new_pass", add_type());
        b.input(p, "a", {a});
        b.fallback(p, "b");
        b.output(p, "out", {out});
        b.set_output(out);
        ex.set_plan(b.build(), nullptr);
        const RealizeStats s = ex.realize_stats();
        CHECK(s.passes_kept == 1);
        CHECK(s.passes_created == 1);
        CHECK(s.textures_created == 0);  // two rgba16f screen textures were there already
        ex.execute(frame);
        CHECK(ex.read_back(out).f32[3] == 1.0f);
    }
}
