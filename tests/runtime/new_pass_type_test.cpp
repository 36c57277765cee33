// Issue 17's done-when, shown: a pass type with a mip-chained output written level by level and
// a scratch buffer sized by a repeat set needs its source (here: this file, standing for
// passes/<name>.cpp), its shader and one registry line — the compiler sizes the buffer, the
// plan allocates both, the executor hands them over, the memory report counts them. Nothing in
// graph/ knows the type.
#include <doctest/doctest.h>

#include <fstream>
#include <stdexcept>

#include "core/gl/shader.h"
#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::graph;

namespace {

// --- The pass type's source file -------------------------------------------------------------
// "LevelTint": fills level k of its `chain` output (8x8 rgba32f, the full chain: 4 levels) with
// tint (k mod n) of its `tints` scratch buffer, which holds n = the "tints" set's count: a
// header {n} and one vec4 per element, written by the pass through the mapping every frame.
struct Tint {
    glm::vec4 color;
};
struct TintsHeader {
    glm::ivec4 count;
};

std::filesystem::path write_shaders() {
    const std::filesystem::path d = test::temp_dir("level-tint-shaders");
    std::ofstream(d / "fullscreen.vert") << R"(#version 450 core
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";
    std::ofstream(d / "level_tint.frag") << R"(#version 450 core
layout(std430, binding = 0) readonly buffer Tints { ivec4 count; vec4 tint[]; };
uniform int u_level;
layout(location = 0) out vec4 o_color;
void main() { o_color = tint[u_level % max(count.x, 1)]; }
)";
    return d;
}

struct Seen {
    std::uint64_t bytes = 0;
    int levels = 0;
    bool mapped = false, texture_name_refused = false, unknown_refused = false;
};
Seen& seen() {
    static Seen s;
    return s;
}

class LevelTintPass final : public Pass {
public:
    void prepare(const PrepareContext&) override {
        if (program_) return;
        const auto dir = write_shaders();
        program_ = gl::build_program({"LevelTint",
                                      {{GL_VERTEX_SHADER, dir / "fullscreen.vert"},
                                       {GL_FRAGMENT_SHADER, dir / "level_tint.frag"}},
                                      {}});
    }
    void execute(PassContext& ctx) override {
        const BufferView* tints = ctx.scratch_buffer("tints");
        const TextureView* chain = ctx.output("chain");
        if (!tints || !chain) throw std::logic_error("LevelTint: no scratch buffer or output");
        seen().bytes = tints->bytes;
        seen().levels = chain->levels;
        seen().mapped = tints->data != nullptr;
        try {
            ctx.scratch("tints");
        } catch (const std::logic_error&) {
            seen().texture_name_refused = true;
        }
        try {
            ctx.scratch_buffer("tint");
        } catch (const std::logic_error&) {
            seen().unknown_refused = true;
        }
        // As many tints as the buffer the plan sized holds.
        const int n = int((tints->bytes - sizeof(TintsHeader)) / sizeof(Tint));
        auto* header = reinterpret_cast<TintsHeader*>(tints->data);
        header->count = glm::ivec4(n, 0, 0, 0);
        auto* tint = reinterpret_cast<Tint*>(tints->data + sizeof(TintsHeader));
        for (int k = 0; k < n; ++k)
            tint[k].color = glm::vec4(float(k + 1) / 8.0f, 0.5f, float(n), 1.0f);
        glUseProgram(program_.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, tints->buffer);
        for (int level = 0; level < chain->levels; ++level) {
            ctx.target_level(*chain, level);
            glUniform1i(glGetUniformLocation(program_.id(), "u_level"), level);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
        glUseProgram(0);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx.framebuffer());
    }

private:
    gl::Program program_;
};

PassType declare_LevelTint() {
    PassType t;
    t.name = "LevelTint";
    t.help = "tints each level of a chain from a scratch buffer";
    SlotDecl chain;
    chain.name = "chain";
    chain.dir = SlotDir::Output;
    chain.access = SlotAccess::Written;  // level by level, through target_level()
    chain.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA32F;
        d.size = {SizeSpec::Kind::Fixed, 8, 8};
        d.mips = kFullMipChain;
        return d;
    };
    t.slots.push_back(chain);
    ScratchDecl tints;
    tints.name = "tints";
    tints.buffer = true;
    tints.bytes = sizeof(TintsHeader);
    tints.bytes_per_element = sizeof(Tint);
    tints.per_element_of = "tints";
    tints.min_elements = 1;
    t.scratch.push_back(tints);
    t.create = [] { return std::make_unique<LevelTintPass>(); };
    return t;
}
// --- end of the pass type's source file ------------------------------------------------------

const PassRegistry& registry() {
    static const PassRegistry r = [] {
        PassRegistry reg;
        reg.add_set({"tints", "the tints a LevelTint cycles through", nullptr});
        reg.add(declare_LevelTint());  // the one registry line
        return reg;
    }();
    return r;
}

CompiledGraph compile_tints(int tints) {
    std::vector<Diagnostic> d;
    auto desc = parse_pipeline(R"({
  "passes": [{"name": "tint", "type": "LevelTint", "outputs": {"chain": "chain"}}],
  "output": "chain"
})",
                               "tint.json", d);
    INFO(format_all(d));
    REQUIRE(desc.has_value());
    CompileOptions o;
    o.screen = {16, 8};
    o.with_set("tints", tints);
    auto r = compile(*desc, registry(), o);
    INFO(format_all(r.diagnostics));
    REQUIRE(r.graph.has_value());
    return std::move(*r.graph);
}

std::vector<float> read_level(GLuint texture, int level) {
    const int side = 8 >> level;
    std::vector<float> px(std::size_t(side * side * 4));
    glGetTextureImage(texture, level, GL_RGBA, GL_FLOAT, GLsizei(px.size() * sizeof(float)),
                      px.data());
    return px;
}

}  // namespace

TEST_CASE("a new pass type with a mip chain and a scratch buffer: one source, its shader, one "
          "registry line") {
    test::GlErrorGuard guard;
    for (const int n : {3, 2}) {  // a recompile with another count resizes the buffer
        CAPTURE(n);
        const CompiledGraph g = compile_tints(n);
        const int buf = g.find_resource("tint/tints");
        REQUIRE(buf >= 0);
        CHECK(g.resources[std::size_t(buf)].desc.bytes() == 16 + 16 * std::uint64_t(n));
        CHECK(g.bytes_buffers == 16 + 16 * std::uint64_t(n));
        const int chain = g.find_resource("chain");  // its level 0, "chain.mip[0]"
        REQUIRE(chain >= 0);
        const int physical = g.resources[std::size_t(chain)].physical;
        REQUIRE(physical >= 0);
        CHECK(g.physical[std::size_t(physical)].desc.mips == 4);  // 8x8 .. 1x1

        Executor ex;
        ex.set_plan(g, nullptr);
        seen() = {};
        FrameData frame;
        ex.execute(frame);
        CHECK(seen().bytes == 16 + 16 * std::uint64_t(n));
        CHECK(seen().mapped);
        CHECK(seen().texture_name_refused);
        CHECK(seen().unknown_refused);
        // The plan's objects are the executor's: one texture (the chain), one buffer.
        const GlObjectAccount account = ex.gl_objects();
        CHECK(account.textures == 1);
        CHECK(account.buffers == 1);
        CHECK(seen().levels == 4);  // the output the pass was given: the whole chain
        const TextureView v = ex.view(chain);
        for (int level = 0; level < 4; ++level) {
            CAPTURE(level);
            const std::vector<float> px = read_level(v.texture, level);
            const int k = level % n;
            for (std::size_t i = 0; i < px.size(); i += 4) {
                REQUIRE(px[i] == float(k + 1) / 8.0f);
                REQUIRE(px[i + 1] == 0.5f);
                REQUIRE(px[i + 2] == float(n));
                REQUIRE(px[i + 3] == 1.0f);
            }
        }
    }
}
