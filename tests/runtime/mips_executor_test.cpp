// Mip levels on real GL: a compiled downsample chain (Gradient into level 0, Halve level by
// level) renders each level at its size into one texture with the whole chain, inputs read
// exactly the levels they name, and read_back returns one level.
#include <doctest/doctest.h>

#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "tests/runtime/runtime_support.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::graph;
using namespace facet::test::rt;

namespace {

const PassRegistry& chain_registry() {
    static const PassRegistry r = [] {
        PassRegistry reg;
        reg.add(gradient_type());
        reg.add(halve_type());
        reg.add(add_type());
        return reg;
    }();
    return r;
}

CompiledGraph compile_chain(const std::string& json) {
    std::vector<Diagnostic> d;
    auto desc = parse_pipeline(json, "chain.json", d);
    INFO(format_all(d));
    REQUIRE(desc.has_value());
    CompileOptions o;
    o.screen = {16, 8};
    auto r = compile(*desc, chain_registry(), o);
    INFO(format_all(r.diagnostics));
    REQUIRE(r.graph.has_value());
    return std::move(*r.graph);
}

// The Gradient at 16x8 is ((x+0.5)/16, (y+0.5)/8, 0.25, 1); level k averages 2^k x 2^k blocks of
// it: ((x+0.5)·2^k/16, (y+0.5)·2^k/8), exact in float. Rows of a read-back run top to bottom.
void check_level(const Image& img, int k) {
    REQUIRE(img.width == std::max(1, 16 >> k));
    REQUIRE(img.height == std::max(1, 8 >> k));
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float* p = &img.f32[(std::size_t(img.height - 1 - y) * std::size_t(img.width) +
                                       std::size_t(x)) *
                                      4];
            INFO("level " << k << " texel " << x << "," << y);
            CHECK(p[0] == (float(x) + 0.5f) * float(1 << k) / 16.0f);
            CHECK(p[1] == (float(y) + 0.5f) * float(1 << k) / 8.0f);
            CHECK(p[2] == 0.25f);
        }
}

}  // namespace

TEST_CASE("a downsample chain renders every level into one texture with the whole chain") {
    test::GlErrorGuard guard;
    const CompiledGraph g = compile_chain(R"({
  "resources": {"pyr": {"format": "rgba32f", "size": "screen", "mips": "full"},
                "res": {"format": "rgba32f", "size": [4, 2]}},
  "passes": [
    {"name": "g",  "type": "Gradient", "outputs": {"out": "pyr.mip[0]"}},
    {"name": "h1", "type": "Halve", "inputs": {"src": "pyr.mip[0]"}, "outputs": {"dst": "pyr.mip[1]"}},
    {"name": "h2", "type": "Halve", "inputs": {"src": "pyr.mip[1]"}, "outputs": {"dst": "pyr.mip[2]"}},
    {"name": "copy", "type": "Add", "inputs": {"a": "pyr.mip[2]"}, "outputs": {"out": "res"}}
  ],
  "output": "res"
})");
    Executor ex;
    ex.set_plan(g, nullptr);
    FrameData frame;
    ex.execute(frame);

    // One texture holds the chain: 16x8 .. 1x1 is 5 levels.
    const TextureView v0 = ex.view(g.find_resource("pyr.mip[0]"));
    const TextureView v2 = ex.view(g.find_resource("pyr.mip[2]"));
    CHECK(v0.texture == v2.texture);
    CHECK(v2.level == 2);
    CHECK(v2.desc.width == 4);
    GLint levels = 0;
    glGetTextureParameteriv(v0.texture, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    CHECK(levels == 5);
    CHECK(g.physical.size() == 2);

    // Levels 3 and 4 exist in the texture, but no pass uses them.
    CHECK(g.find_resource("pyr.mip[3]") == -1);
    for (int k = 0; k <= 2; ++k)
        check_level(ex.read_back(g.find_resource("pyr.mip[" + std::to_string(k) + "]")), k);
    // An input of one level reads that level (texelFetch at lod 0 of its view).
    const Image res = ex.read_back(g.find_resource("res"));
    check_level(res, 2);
    // A second frame gives the same (views are made with the plan, not per frame).
    ex.execute(frame);
    check_level(ex.read_back(g.find_resource("pyr.mip[1]")), 1);
}

TEST_CASE("poisoned transients poison every level, and the chain still computes") {
    test::GlErrorGuard guard;
    CompiledGraph g = compile_chain(R"({
  "resources": {"pyr": {"format": "rgba32f", "size": "screen", "mips": 2},
                "res": {"format": "rgba32f", "size": [8, 4]}},
  "passes": [
    {"name": "g",  "type": "Gradient", "outputs": {"out": "pyr.mip[0]"}},
    {"name": "h1", "type": "Halve", "inputs": {"src": "pyr.mip[0]"}, "outputs": {"dst": "pyr.mip[1]"}},
    {"name": "copy", "type": "Add", "inputs": {"a": "pyr.mip[1]"}, "outputs": {"out": "res"}}
  ],
  "output": "res"
})");
    Executor ex;
    ex.set_plan(g, nullptr);
    ex.set_poison_transients(true);
    FrameData frame;
    ex.execute(frame);
    check_level(ex.read_back(g.find_resource("pyr.mip[1]")), 1);
}
