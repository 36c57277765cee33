// Buffer history on real GL: a pass writes the frame index into a buffer declared "history",
// another reads "x.prev": frame 0 sees the fallback (zeros, history_valid false), frame k sees
// k - 1; a recompile starts over. Both buffers are the plan's.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::graph;

namespace {

struct FrameRecord {
    std::uint64_t frame = 0;
    std::uint64_t marker = 0;  // 0 in the fallback, 1 once written
};

struct PrevSeen {
    std::vector<bool> valid;
    std::vector<FrameRecord> read;
};
PrevSeen& prev_seen() {
    static PrevSeen s;
    return s;
}

class WriteFrame final : public Pass {
public:
    void execute(PassContext& ctx) override {
        if (FrameRecord* r = ctx.output_buffer("rec")->as<FrameRecord>())
            *r = {ctx.frame().frame_index, 1};
    }
};

class ReadPrev final : public Pass {
public:
    void execute(PassContext& ctx) override {
        prev_seen().valid.push_back(ctx.history_valid("prev"));
        const BufferView* prev = ctx.input_buffer("prev");
        const FrameRecord* r = prev ? prev->as<FrameRecord>() : nullptr;
        prev_seen().read.push_back(r ? *r : FrameRecord{~0ull, ~0ull});
        const float clear[4] = {0, 0, 0, 1};
        glClearNamedFramebufferfv(ctx.framebuffer(), GL_COLOR, 0, clear);
    }
};

const PassRegistry& registry() {
    static const PassRegistry r = [] {
        PassRegistry reg;
        PassType w;
        w.name = "WriteFrame";
        w.help = "stores frame_index";
        SlotDecl rec;
        rec.name = "rec";
        rec.dir = SlotDir::Output;
        rec.kind = SlotKind::Buffer;
        rec.access = SlotAccess::Written;
        rec.default_desc = [](const ParamSet&) { return buffer_desc(sizeof(FrameRecord)); };
        w.slots.push_back(rec);
        w.create = [] { return std::make_unique<WriteFrame>(); };
        reg.add(w);
        PassType rd;
        rd.name = "ReadPrev";
        rd.help = "reads last frame's record";
        SlotDecl prev;
        prev.name = "prev";
        prev.kind = SlotKind::Buffer;
        prev.required = false;
        prev.fallback = "zeros";
        rd.slots.push_back(prev);
        SlotDecl out;
        out.name = "out";
        out.dir = SlotDir::Output;
        out.access = SlotAccess::Attachment;
        out.default_desc = [](const ParamSet&) { return ResourceDesc{}; };
        rd.slots.push_back(out);
        rd.create = [] { return std::make_unique<ReadPrev>(); };
        reg.add(rd);
        return reg;
    }();
    return r;
}

CompiledGraph compile_counter() {
    std::vector<Diagnostic> d;
    // The reader runs first (it reads last frame's value), the writer after it.
    auto desc = parse_pipeline(R"({
  "resources": {"counter": {"history": true}},
  "passes": [
    {"name": "read", "type": "ReadPrev", "inputs": {"prev": "counter.prev"}, "outputs": {"out": "ldr"}},
    {"name": "write", "type": "WriteFrame", "outputs": {"rec": "counter"}}
  ],
  "output": "ldr"
})",
                               "history_buffer.json", d);
    INFO(format_all(d));
    REQUIRE(desc.has_value());
    CompileOptions o;
    o.screen = {4, 2};
    auto r = compile(*desc, registry(), o);
    INFO(format_all(r.diagnostics));
    REQUIRE(r.graph.has_value());
    return std::move(*r.graph);
}

}  // namespace

TEST_CASE("buffer history: frame 0 reads the fallback (zeros), frame k reads k - 1") {
    test::GlErrorGuard guard;
    prev_seen() = {};
    const CompiledGraph g = compile_counter();
    REQUIRE(g.find_pass("write") >= 0);  // a history's writer is never culled
    Executor ex;
    ex.set_plan(g, nullptr);
    CHECK(ex.gl_objects().buffers == 2);
    FrameData frame;
    for (std::uint64_t k = 0; k < 4; ++k) {
        frame.frame_index = k;
        ex.execute(frame);
    }
    REQUIRE(prev_seen().read.size() == 4);
    CHECK(prev_seen().valid == std::vector<bool>{false, true, true, true});
    CHECK(prev_seen().read[0].marker == 0);
    CHECK(prev_seen().read[0].frame == 0);
    for (std::size_t k = 1; k < 4; ++k) {
        CAPTURE(k);
        CHECK(prev_seen().read[k].marker == 1);
        CHECK(prev_seen().read[k].frame == k - 1);
    }
    // A recompile: the same buffers may be kept, but the history starts over (zeros).
    ex.set_plan(compile_counter(), nullptr);
    frame.frame_index = 10;
    ex.execute(frame);
    CHECK(prev_seen().valid[4] == false);
    CHECK(prev_seen().read[4].marker == 0);
    frame.frame_index = 11;
    ex.execute(frame);
    CHECK(prev_seen().valid[5] == true);
    CHECK(prev_seen().read[5].frame == 10);
}
