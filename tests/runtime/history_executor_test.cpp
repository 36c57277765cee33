// History resources on real GL: what a pass wrote in frame N is what it reads as "x.prev" in
// frame N+1; the first frame, a resize and a recompile give black and history_valid() false;
// the two history textures are the plan's.
#include <doctest/doctest.h>

#include <stdexcept>

#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::graph;

namespace {

struct StepSeen {
    std::vector<bool> valid;     // history_valid("prev") per frame
    std::vector<float> read;     // prev's first texel (red) per frame
    bool threw_unknown = false;  // history_valid of an undeclared slot
};
StepSeen& step_seen() {
    static StepSeen s;
    return s;
}

// "Step": out = prev + 1 where the history is valid, else 1 (its fallback: start over). Reads
// and writes with plain GL calls, so the test checks the executor, not a shader.
class StepPass final : public Pass {
public:
    void execute(PassContext& ctx) override {
        const bool valid = ctx.history_valid("prev");
        float texel[4] = {-1, -1, -1, -1};
        if (const TextureView* prev = ctx.input("prev"))
            glGetTextureSubImage(prev->texture, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_FLOAT,
                                 sizeof texel, texel);
        step_seen().valid.push_back(valid);
        step_seen().read.push_back(texel[0]);
        try {
            (void)ctx.history_valid("prevv");
        } catch (const std::logic_error&) {
            step_seen().threw_unknown = true;
        }
        const float next = valid ? texel[0] + 1.0f : 1.0f;
        const float value[4] = {next, 0.0f, 0.0f, 1.0f};
        glClearNamedFramebufferfv(ctx.framebuffer(), GL_COLOR, 0, value);
    }
};

const PassRegistry& history_registry() {
    static const PassRegistry r = [] {
        PassRegistry reg;
        PassType t;
        t.name = "Step";
        t.help = "counts frames through a history";
        SlotDecl prev;
        prev.name = "prev";
        prev.required = false;
        prev.fallback = "start over at 1";
        t.slots.push_back(prev);
        SlotDecl out;
        out.name = "out";
        out.dir = SlotDir::Output;
        out.access = SlotAccess::Attachment;
        out.init = OutputInit::Overwrite;
        out.default_desc = [](const ParamSet&) {
            ResourceDesc d;
            d.format = Format::RGBA32F;
            return d;
        };
        t.slots.push_back(out);
        t.create = [] { return std::make_unique<StepPass>(); };
        reg.add(t);
        return reg;
    }();
    return r;
}

CompiledGraph compile_at(Extent screen) {
    std::vector<Diagnostic> d;
    auto desc = parse_pipeline(R"({
  "resources": {"count": {"history": true}},
  "passes": [{"name": "step", "type": "Step", "inputs": {"prev": "count.prev"},
              "outputs": {"out": "count"}}],
  "output": "count"
})",
                               "history.json", d);
    REQUIRE(desc.has_value());
    CompileOptions o;
    o.screen = screen;
    auto r = compile(*desc, history_registry(), o);
    INFO(format_all(r.diagnostics));
    REQUIRE(r.graph.has_value());
    return std::move(*r.graph);
}

}  // namespace

TEST_CASE("history: frame N's value is read in frame N+1; first frame, resize and recompile "
          "give the fallback") {
    test::GlErrorGuard guard;
    step_seen() = {};
    Executor ex;
    const CompiledGraph g = compile_at({4, 2});
    ex.set_plan(g, nullptr);
    // Both history textures are the plan's: two persistent textures of 4x2 rgba32f.
    CHECK(ex.realize_stats().textures_created == int(g.physical.size()));
    CHECK(g.physical.size() == 2);
    CHECK(g.bytes_history == 2ull * 4 * 2 * 16);
    FrameData frame;
    for (int k = 0; k < 4; ++k)
        ex.execute(frame);
    // The output after four frames is 4: each frame added one to the last.
    CHECK(ex.read_back(g.output).f32[(1 * 4 + 3) * 4] == 4.0f);
    CHECK(step_seen().valid == std::vector<bool>{false, true, true, true});
    CHECK(step_seen().read == std::vector<float>{0.0f, 1.0f, 2.0f, 3.0f});  // black first
    CHECK(step_seen().threw_unknown);

    // A resize: a new plan, new textures; the history starts over.
    ex.set_plan(compile_at({6, 3}), nullptr);
    ex.execute(frame);
    ex.execute(frame);
    CHECK(step_seen().valid.size() == 6);
    CHECK(step_seen().valid[4] == false);
    CHECK(step_seen().read[4] == 0.0f);
    CHECK(step_seen().valid[5] == true);
    CHECK(step_seen().read[5] == 1.0f);

    // A recompile at the same size keeps the textures (the pool reuses them) but not the
    // history: what the texture holds belongs to the old plan.
    ex.set_plan(compile_at({6, 3}), nullptr);
    CHECK(ex.realize_stats().textures_created == 0);
    ex.execute(frame);
    CHECK(step_seen().valid[6] == false);
    CHECK(step_seen().read[6] == 0.0f);
    CHECK(ex.read_back(ex.plan().output).f32[0] == 1.0f);
}
