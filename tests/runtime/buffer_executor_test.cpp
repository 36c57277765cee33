// Buffer resources on real GL: the executor creates one mapped GL buffer per buffer resource
// (zero-filled, labelled with its name, as large as the plan says), a writer's record reaches
// the passes that read it in the same frame, a buffer input takes no texture unit, and the
// plan's memory report accounts for exactly the buffers the executor created.
#include <doctest/doctest.h>

#include <array>
#include <cstring>

#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "tests/runtime/runtime_support.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::graph;
using namespace facet::test::rt;

namespace {

using Record = std::array<float, 4>;

// "Emit": repeated; writes (element, instance, 7, frame index) into its buffer output "rec".
class EmitPass final : public Pass {
public:
    void execute(PassContext& ctx) override {
        const BufferView* b = ctx.output_buffer("rec");
        REQUIRE(b);
        Record* r = b->as<Record>();
        REQUIRE(r);
        *r = {float(ctx.element()), float(ctx.pass().instance), 7.0f,
              float(ctx.frame().frame_index)};
        // What it stored, as data on the resource (an IBL bake tags its output with its recipe).
        ctx.set_content_tag("rec", "emit#" + std::to_string(ctx.pass().instance) + "@" +
                                       std::to_string(ctx.frame().frame_index));
        CHECK_THROWS_AS(ctx.set_content_tag("nope", "x"), std::logic_error);
    }
};

// "Show": texel k of its 8x1 output "out" is record k of its array input "recs" (written with
// glClearTexSubImage); records it saw no buffer for stay black. Notes its units.
class ShowPass final : public Pass {
public:
    static inline int recs_unit = -2, tex_unit = -2;
    static inline std::string tag;
    void execute(PassContext& ctx) override {
        tag = ctx.content_tag("recs");
        recs_unit = ctx.input_unit("recs");
        tex_unit = ctx.input_unit("tex");
        const TextureView* out = ctx.output("out");
        REQUIRE(out);
        const std::vector<BufferView> recs = ctx.input_buffers("recs");
        for (std::size_t k = 0; k < recs.size(); ++k) {
            Record r{};
            std::memcpy(r.data(), recs[k].data, sizeof r);
            glClearTexSubImage(out->texture, 0, int(k), 0, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, r.data());
        }
    }
};

const PassRegistry& buffer_registry() {
    static const PassRegistry r = [] {
        PassRegistry reg;
        PassType emit;
        emit.name = "Emit";
        emit.help = "test";
        SlotDecl rec;
        rec.name = "rec";
        rec.dir = SlotDir::Output;
        rec.kind = SlotKind::Buffer;
        rec.access = SlotAccess::Written;
        rec.init = OutputInit::Overwrite;
        rec.default_desc = [](const ParamSet&) { return buffer_desc(sizeof(Record)); };
        emit.slots.push_back(rec);
        emit.create = [] { return std::make_unique<EmitPass>(); };
        reg.add(emit);

        PassType show;
        show.name = "Show";
        show.help = "test";
        SlotDecl tex;  // declared first: a buffer input after it must not shift its unit
        tex.name = "tex";
        tex.dir = SlotDir::Input;
        tex.required = false;
        tex.fallback = "black";
        show.slots.push_back(tex);
        SlotDecl recs;
        recs.name = "recs";
        recs.dir = SlotDir::Input;
        recs.kind = SlotKind::Buffer;
        recs.array = true;
        recs.required = false;
        recs.fallback = "none";
        show.slots.push_back(recs);
        SlotDecl out;
        out.name = "out";
        out.dir = SlotDir::Output;
        out.access = SlotAccess::Written;
        out.init = OutputInit::Overwrite;
        out.default_desc = [](const ParamSet&) {
            ResourceDesc d;
            d.format = Format::RGBA32F;
            d.size = {SizeSpec::Kind::Fixed, 8, 1};
            return d;
        };
        show.slots.push_back(out);
        show.create = [] { return std::make_unique<ShowPass>(); };
        reg.add(show);
        return reg;
    }();
    return r;
}

CompiledGraph compile_records(int count) {
    std::vector<Diagnostic> d;
    auto desc = parse_pipeline(R"({
  "passes": [
    {"name": "emit", "type": "Emit", "repeat": "items", "outputs": {"rec": "rec[]"}},
    {"name": "show", "type": "Show", "inputs": {"recs": "rec[]"}, "outputs": {"out": "img"}}
  ],
  "output": "img"
})",
                               "records.json", d);
    INFO(format_all(d));
    REQUIRE(desc.has_value());
    CompileOptions o;
    o.screen = {8, 4};
    o.with_set("items", count);
    auto r = compile(*desc, buffer_registry(), o);
    INFO(format_all(r.diagnostics));
    REQUIRE(r.graph.has_value());
    return std::move(*r.graph);
}

}  // namespace

TEST_CASE("executor: records written into buffers by one pass are read by the next") {
    test::GlErrorGuard guard;
    const CompiledGraph g = compile_records(3);
    Executor ex;
    ex.set_plan(g, nullptr);
    FrameData frame;
    frame.frame_index = 5;
    ex.execute(frame);
    const Image img = ex.read_back(g.find_resource("img"));
    REQUIRE(img.width == 8);
    for (int k = 0; k < 8; ++k) {
        INFO("texel " << k);
        const float* p = &img.f32[std::size_t(k) * 4];
        if (k >= 3) continue;     // no record there
        CHECK(p[0] == float(k));  // the element (a set the registry does not describe: k)
        CHECK(p[1] == float(k));
        CHECK(p[2] == 7.0f);
        CHECK(p[3] == 5.0f);
    }
    // The buffer input took no unit; the texture input before it keeps the first one.
    CHECK(ShowPass::recs_unit == -1);
    CHECK(ShowPass::tex_unit == int(PassContext::kFirstInputUnit));

    // The reader sees the tag its input's writer set this frame (the first element's).
    CHECK(ShowPass::tag == "emit#0@5");

    // The next frame's records replace the last ones.
    frame.frame_index = 6;
    ex.execute(frame);
    CHECK(ex.read_back(g.find_resource("img")).f32[3] == 6.0f);
    CHECK(ShowPass::tag == "emit#0@6");
}

TEST_CASE("executor: the memory report counts every GL buffer it creates, labelled by resource") {
    test::GlErrorGuard guard;
    const CompiledGraph g = compile_records(4);
    Executor ex;
    ex.set_plan(g, nullptr);
    std::uint64_t created = 0;
    int buffers = 0;
    for (int r = 0; r < int(g.resources.size()); ++r) {
        if (!g.resources[std::size_t(r)].desc.buffer) {
            CHECK_THROWS_AS(ex.buffer(r), std::out_of_range);
            continue;
        }
        const BufferView b = ex.buffer(r);
        REQUIRE(b.buffer != 0);
        REQUIRE(b.data != nullptr);
        GLint64 size = 0;
        glGetNamedBufferParameteri64v(b.buffer, GL_BUFFER_SIZE, &size);
        CHECK(std::uint64_t(size) == b.bytes);
        created += std::uint64_t(size);
        ++buffers;
        char label[64] = {};
        glGetObjectLabel(GL_BUFFER, b.buffer, sizeof label, nullptr, label);
        CHECK(std::string(label) == g.resources[std::size_t(r)].name);
        // Created zero-filled.
        for (std::uint64_t i = 0; i < b.bytes; ++i)
            CHECK(b.data[i] == std::byte{0});
    }
    CHECK(buffers == 4);
    CHECK(created == 4 * sizeof(Record));
    CHECK(g.bytes_buffers == created);
    CHECK(plan_to_text(g).find("; 4 buffers 64 bytes") != std::string::npos);

    // A recompile with the same buffers keeps them (and their contents).
    const std::uint64_t kept = ex.realize_stats().textures_created;
    ex.set_plan(compile_records(4), nullptr);
    CHECK(ex.realize_stats().textures_created == 0);
    CHECK(kept == 5);  // 4 buffers and the image
}
