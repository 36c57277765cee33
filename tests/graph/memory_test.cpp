// The memory plan (aliasing rules, bytes) and attachment load/store actions.
#include <doctest/doctest.h>

#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

// a -> b -> c -> d -> e, each writing a new texture; params per pass.
std::string chain(const std::vector<std::string>& params, const std::string& resources = "") {
    std::string json = "{" + resources + "\"passes\": [";
    for (std::size_t i = 0; i < params.size(); ++i) {
        if (i) json += ",";
        json += "{\"name\": \"p" + std::to_string(i) + "\", \"type\": \"Blend\"";
        if (i) json += ", \"inputs\": {\"a\": \"t" + std::to_string(i - 1) + "\"}";
        json += ", \"outputs\": {\"out\": \"t" + std::to_string(i) + "\"}";
        if (!params[i].empty()) json += ", \"params\": {" + params[i] + "}";
        json += "}";
    }
    json += "], \"output\": \"t" + std::to_string(params.size() - 1) + "\"}";
    return json;
}

}  // namespace

TEST_CASE("alias: disjoint lifetimes with identical descriptions share a texture") {
    const CompiledGraph g = compile_ok(chain({"", "", "", "", ""}));
    // t0 [0,1], t1 [1,2], t2 [2,3], t3 [3,4], t4 [4,4]: two textures suffice.
    CHECK(res(g, "t0").first == 0);
    CHECK(res(g, "t0").last == 1);
    CHECK(res(g, "t0").physical == res(g, "t2").physical);
    CHECK(res(g, "t1").physical == res(g, "t3").physical);
    CHECK(res(g, "t0").physical != res(g, "t1").physical);
    CHECK(res(g, "t4").physical == res(g, "t0").physical);
    CHECK(g.physical.size() == 2);
    const std::uint64_t one = 1280ull * 720 * 4;
    CHECK(g.bytes_unaliased == 5 * one);
    CHECK(g.bytes_aliased == 2 * one);
    CHECK(g.bytes_persistent == 0);
    for (const auto& t : g.physical) {
        // Sharers never overlap.
        for (std::size_t i = 0; i < t.resources.size(); ++i)
            for (std::size_t j = i + 1; j < t.resources.size(); ++j) {
                const auto& a = g.resources[std::size_t(t.resources[i])];
                const auto& b = g.resources[std::size_t(t.resources[j])];
                CHECK((a.last < b.first || b.last < a.first));
            }
    }
}

TEST_CASE("alias: different descriptions never share") {
    const CompiledGraph g = compile_ok(chain({"", "\"format\": \"rgba16f\"", "\"half\": true",
                                              "\"format\": \"rgba16f\"", "\"half\": true"}));
    // t0 rgba8 full, t1/t3 rgba16f full, t2/t4 rgba8 half.
    CHECK(res(g, "t1").physical == res(g, "t3").physical);
    CHECK(res(g, "t2").physical == res(g, "t4").physical);
    CHECK(res(g, "t0").physical != res(g, "t2").physical);
    CHECK(res(g, "t0").physical != res(g, "t1").physical);
    CHECK(res(g, "t2").desc == ResolvedDesc{Format::RGBA8, 640, 360, 1, 1});
    CHECK(g.physical.size() == 3);
}

TEST_CASE("alias: multisampled and single-sampled textures never share") {
    // PBRForward writes hdr_ms (x4) and later a Blend writes plain rgba16f after hdr_ms died;
    // the same format and size, but samples differ.
    const CompiledGraph g = compile_ok(R"({
  "resources": {"hdr_ms": {"format": "rgba16f", "samples": 4}, "depth_ms": {"format": "depth32f", "samples": 4},
                "msaa2": {"format": "rgba16f", "samples": 4}},
  "passes": [
    {"name": "forward", "type": "PBRForward", "outputs": {"color": "hdr_ms", "depth": "depth_ms"}},
    {"name": "resolve", "type": "MSAAResolve", "inputs": {"src": "hdr_ms"}, "outputs": {"dst": "hdr"}},
    {"name": "a", "type": "Blend", "inputs": {"a": "hdr"}, "outputs": {"out": "x"}, "params": {"format": "rgba16f"}},
    {"name": "b", "type": "Blend", "inputs": {"a": "x"}, "outputs": {"out": "y"}, "params": {"format": "rgba16f"}},
    {"name": "c", "type": "Blend", "inputs": {"a": "y"}, "outputs": {"out": "msaa2"}, "params": {"format": "rgba16f"}},
    {"name": "r2", "type": "MSAAResolve", "inputs": {"src": "msaa2"}, "outputs": {"dst": "out"}}
  ],
  "output": "out"
})");
    const auto& hdr_ms = res(g, "hdr_ms");
    CHECK(hdr_ms.last == 1);
    // y starts after hdr_ms ended, same format and size: only the sample count differs.
    CHECK(res(g, "y").first > hdr_ms.last);
    CHECK(res(g, "y").physical != hdr_ms.physical);
    // ... while msaa2 (x4, disjoint) does reuse hdr_ms's texture.
    CHECK(res(g, "msaa2").physical == hdr_ms.physical);
    // x [2,3] and out [5,5]: both single-sample rgba16f full size, disjoint.
    CHECK(res(g, "x").physical == res(g, "out").physical);
    for (const auto& t : g.physical)
        for (const int r : t.resources)
            CHECK(g.resources[std::size_t(r)].desc == t.desc);
}

TEST_CASE("alias: persistent and imported resources are never aliased") {
    const CompiledGraph g = compile_ok(R"({
  "resources": {"backbuffer": {"format": "rgba8", "imported": true}, "keep": {"format": "rgba8", "persistent": true}},
  "passes": [
    {"name": "bake", "type": "EnvBake", "outputs": {"env": "env"}},
    {"name": "a", "type": "Blend", "inputs": {"a": "env"}, "outputs": {"out": "keep"}},
    {"name": "b", "type": "Blend", "inputs": {"a": "keep"}, "outputs": {"out": "t"}},
    {"name": "c", "type": "Blend", "inputs": {"a": "t"}, "outputs": {"out": "u"}},
    {"name": "d", "type": "Blend", "inputs": {"a": "u", "b": "backbuffer"}, "outputs": {"out": "backbuffer"}}
  ],
  "output": "backbuffer"
})");
    const auto& env = res(g, "env");
    CHECK(env.persistent);  // the slot says so
    const auto& keep = res(g, "keep");
    CHECK(keep.persistent);  // the file says so
    CHECK(g.physical[std::size_t(env.physical)].persistent);
    CHECK(g.physical[std::size_t(keep.physical)].resources ==
          std::vector<int>{g.find_resource("keep")});
    CHECK(g.physical[std::size_t(env.physical)].resources.size() == 1);
    // t [2,3] and u [3,4]... keep died at 2 but is persistent: u does not take its texture.
    CHECK(res(g, "u").physical != keep.physical);
    CHECK(g.bytes_persistent == 64ull * 64 * 8 + 1280ull * 720 * 4);
    // The imported output: no texture of its own. "d" samples the host's contents and renders
    // a new version of it (no feedback loop).
    const int bb = g.find_resource("backbuffer@2");
    REQUIRE(bb >= 0);
    CHECK(g.output == bb);
    CHECK(g.resources[std::size_t(bb)].imported);
    CHECK(g.resources[std::size_t(bb)].physical == -1);
    CHECK(res(g, "backbuffer").physical == -1);
    CHECK(pass(g, "bake").output("env")->store == StoreOp::Store);
}

TEST_CASE("alias off gives every transient its own texture") {
    CompileOptions o = options_with(2);
    o.alias = false;
    const CompiledGraph g = compile_ok(chain({"", "", "", "", ""}), o);
    CHECK(g.physical.size() == 5);
    CHECK(g.bytes_aliased == g.bytes_unaliased);
    CHECK_FALSE(g.options.alias);
}

TEST_CASE("alias: the issue's example, bytes with and without aliasing") {
    const CompiledGraph g = compile_ok(kExamplePipeline);
    // Nothing in the example can share: every texture has its own description or overlaps.
    const std::uint64_t expected = 2 * 2048ull * 2048 * 4 + 1280ull * 720 * 8 * 4 +
                                   1280ull * 720 * 4 * 4 + 1280ull * 720 * 8 + 1280ull * 720 * 4;
    CHECK(g.bytes_unaliased == expected);
    CHECK(g.bytes_aliased == expected);
    // Two screen-sized resolves in a row do alias.
    CompileOptions o = options_with(0);
    const CompiledGraph h = compile_ok(
        chain({"\"format\": \"rgba16f\"", "\"format\": \"rgba16f\"", "\"format\": \"rgba16f\""}),
        o);
    CHECK(h.bytes_aliased == 2 * 1280ull * 720 * 8);
    CHECK(h.bytes_unaliased == 3 * 1280ull * 720 * 8);
}

TEST_CASE("load/store: clear colours, depth clears and discards") {
    const CompiledGraph g = compile_ok(kExamplePipeline);
    const auto& color = *pass(g, "forward").output("color");
    CHECK(color.load == LoadOp::Clear);
    CHECK(color.clear_color == glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));  // clear_color param, alpha 1
    CHECK(color.store == StoreOp::Store);                             // resolve reads it
    const auto& depth = *pass(g, "forward").output("depth");
    CHECK(depth.load == LoadOp::Clear);
    CHECK(depth.clear_depth == 1.0f);
    CHECK(depth.store == StoreOp::DontCare);  // nobody reads depth_ms later
    const auto& dst = *pass(g, "resolve").output("dst");
    CHECK(dst.load == LoadOp::DontCare);  // Overwrite: every pixel written
    CHECK(dst.store == StoreOp::Store);
    const auto& ldr = *pass(g, "tonemap").output("ldr");
    CHECK(ldr.store == StoreOp::Store);  // the output
    const auto& shadow = *pass(g, "shadow[0]").output("depth");
    CHECK(shadow.load == LoadOp::Clear);
    CHECK(shadow.store == StoreOp::Store);

    // A set clear colour; a Blend without... Blend has no clear_color param: black, alpha 0.
    std::string json = kExamplePipeline;
    json.replace(json.find("\"pcf_radius\": 1"), 15,
                 "\"pcf_radius\": 1, \"clear_color\": [1, 0, 0.5]");
    CHECK(pass(compile_ok(json), "forward").output("color")->clear_color ==
          glm::vec4(1.0f, 0.0f, 0.5f, 1.0f));
    const CompiledGraph b = compile_ok(chain({""}));
    CHECK(pass(b, "p0").output("out")->clear_color == glm::vec4(0.0f));
}

TEST_CASE("load/store: a preserving writer without an earlier write clears") {
    const CompiledGraph g = compile_ok(R"({
  "resources": {"x": {"format": "rgba8"}},
  "passes": [{"name": "o", "type": "Overlay", "outputs": {"dst": "x"}}],
  "output": "x"
})");
    CHECK(pass(g, "o").output("dst")->load == LoadOp::Clear);
    CHECK(pass(g, "o").output("dst")->store == StoreOp::Store);
}

TEST_CASE(
    "arrays: a repeated pass's x[] elements are the layers of one texture, in instance order") {
    const CompiledGraph g = compile_ok(kExamplePipeline, options_with(3));
    const CompiledResource& m0 = res(g, "shadow_map[0]");
    const CompiledResource& m2 = res(g, "shadow_map[2]");
    REQUIRE(m0.physical >= 0);
    CHECK(m0.physical == res(g, "shadow_map[1]").physical);
    CHECK(m0.physical == m2.physical);
    CHECK(m0.layer == 0);
    CHECK(res(g, "shadow_map[1]").layer == 1);
    CHECK(m2.layer == 2);
    const PhysicalTexture& t = g.physical[std::size_t(m0.physical)];
    CHECK(t.desc.layers == 3);
    CHECK(t.desc.array);
    CHECK(t.desc.width == 2048);
    CHECK(t.resources == std::vector<int>{g.find_resource("shadow_map[0]"),
                                          g.find_resource("shadow_map[1]"),
                                          g.find_resource("shadow_map[2]")});
    CHECK(describe(t.desc) == "2048x2048 depth32f [3 layers]");
    // One light still gets an array texture (the shader's sampler type does not follow the count).
    const CompiledGraph one = compile_ok(kExamplePipeline, options_with(1));
    const PhysicalTexture& t1 = one.physical[std::size_t(res(one, "shadow_map[0]").physical)];
    CHECK(t1.desc.layers == 1);
    CHECK(t1.desc.array);
    // The bytes count the array once.
    const std::uint64_t maps = 3 * 2048ull * 2048 * 4;
    const CompiledGraph none = compile_ok(kExamplePipeline, options_with(0));
    CHECK(g.bytes_aliased - none.bytes_aliased == maps);
}

TEST_CASE("repeat sets: names and counts come from the host; an unknown one lists them") {
    CompileOptions o = options_with(2);
    o.with_set("cascades", 4);
    const std::string json = R"({"passes": [
    {"name": "s", "type": "ShadowDepth", "repeat": "cascades", "outputs": {"depth": "m[]"}},
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}}], "output": "hdr"})";
    const Outcome out = compile_text(json, o);
    REQUIRE_MESSAGE(out.graph.has_value(), out.errors());
    // Culled (nothing reads m), but expanded over the set's 4 elements first.
    CHECK(out.graph->culled.size() == 4);
    const Outcome bad = compile_text(R"({"passes": [
    {"name": "s", "type": "ShadowDepth", "repeat": "cascade", "outputs": {"depth": "m[]"}},
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}}], "output": "hdr"})",
                                     o);
    REQUIRE_FALSE(bad.graph.has_value());
    CHECK(bad.errors().find(
              "unknown repeat 'cascade'; the host's sets are \"cascades\", \"shadow_lights\" "
              "(did you mean 'cascades'?)") != std::string::npos);
}
