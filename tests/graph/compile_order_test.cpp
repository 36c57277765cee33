// Ordering, versions and repeat expansion.
#include <doctest/doctest.h>

#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

TEST_CASE("the issue's example compiles: order, instances, params with defaults") {
    const CompiledGraph g = compile_ok(kExamplePipeline);
    CHECK(pass_order(g) ==
          std::vector<std::string>{"shadow[0]", "shadow[1]", "forward", "resolve", "tonemap"});
    REQUIRE(g.culled.size() == 1);
    CHECK(g.culled[0].name == "debug");
    CHECK(g.culled[0].reason == "disabled");
    const auto& s1 = pass(g, "shadow[1]");
    CHECK(s1.base_name == "shadow");
    CHECK(s1.instance == 1);
    CHECK(s1.repeat == "shadow_lights");
    CHECK(s1.file_index == 0);
    CHECK(s1.pointer == "/passes/0");
    CHECK(s1.params.get_int("resolution") == 2048);
    CHECK(s1.params.get_float("bias") == 0.5f);  // default filled in
    const auto& fwd = pass(g, "forward");
    CHECK(fwd.repeat.empty());
    CHECK(fwd.instance == -1);
    CHECK(fwd.params.get_int("pcf_radius") == 1);
    CHECK(fwd.params.get_enum("shadow_filter") == "pcf");
    const SlotBinding* maps = fwd.input("shadow_maps");
    REQUIRE(maps);
    REQUIRE(maps->resources.size() == 2);
    CHECK(g.resources[std::size_t(maps->resources[0])].name == "shadow_map[0]");
    CHECK(g.resources[std::size_t(maps->resources[1])].name == "shadow_map[1]");
    CHECK_FALSE(maps->fallback);
    const SlotBinding* env = fwd.input("environment");
    REQUIRE(env);
    CHECK(env->fallback);
    CHECK(env->resources.empty());
    CHECK(pass(g, "tonemap").params.get_enum("operator") == "reinhard");
    CHECK(res(g, "shadow_map[0]").desc == ResolvedDesc{Format::Depth32F, 2048, 2048, 1, 1});
    CHECK(res(g, "hdr_ms").desc == ResolvedDesc{Format::RGBA16F, 1280, 720, 4, 1});
    CHECK(res(g, "hdr").desc == ResolvedDesc{Format::RGBA16F, 1280, 720, 1, 1});
    CHECK(res(g, "ldr").desc == ResolvedDesc{Format::RGBA8, 1280, 720, 1, 1});
    CHECK(g.output == g.find_resource("ldr"));
}

TEST_CASE("repeat: one instance per shadow light, for 0, 1 and 3 lights") {
    for (const int lights : {0, 1, 3}) {
        CAPTURE(lights);
        const CompiledGraph g = compile_ok(kExamplePipeline, options_with(lights));
        std::vector<std::string> expected;
        for (int i = 0; i < lights; ++i)
            expected.push_back("shadow[" + std::to_string(i) + "]");
        for (const char* n : {"forward", "resolve", "tonemap"})
            expected.push_back(n);
        CHECK(pass_order(g) == expected);
        for (int i = 0; i < lights; ++i) {
            const auto& p = g.passes[std::size_t(i)];
            CHECK(p.instance == i);
            CHECK(p.repeat == "shadow_lights");
            REQUIRE(p.outputs.size() == 1);
            REQUIRE(p.outputs[0].resources.size() == 1);
            CHECK(g.resources[std::size_t(p.outputs[0].resources[0])].name ==
                  "shadow_map[" + std::to_string(i) + "]");
        }
        const SlotBinding* maps = pass(g, "forward").input("shadow_maps");
        REQUIRE(maps);
        CHECK(int(maps->resources.size()) == lights);
        CHECK(maps->fallback == (lights == 0));
        for (int i = 0; i < lights; ++i)
            CHECK(g.resources[std::size_t(maps->resources[std::size_t(i)])].name ==
                  "shadow_map[" + std::to_string(i) + "]");
        if (lights == 0) {
            REQUIRE(g.culled.size() == 2);
            CHECK(g.culled[0].name == "shadow");
            CHECK(g.culled[0].reason == "repeat \"shadow_lights\": the set is empty");
            CHECK(g.find_resource("shadow_map[0]") == -1);
        }
    }
}

TEST_CASE("a repeated pass's size follows its resolution param") {
    std::string json = kExamplePipeline;
    json.replace(json.find("2048"), 4, "512");
    const CompiledGraph g = compile_ok(json, options_with(3));
    CHECK(res(g, "shadow_map[2]").desc == ResolvedDesc{Format::Depth32F, 512, 512, 1, 1});
}

TEST_CASE("order: topological when the file lists readers before writers") {
    const CompiledGraph g = compile_ok(R"({
  "passes": [
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hdr"}, "outputs": {"ldr": "ldr"}},
    {"name": "b", "type": "Blend", "inputs": {"a": "a"}, "outputs": {"out": "b"}, "params": {"format": "rgba16f"}},
    {"name": "c", "type": "Blend", "inputs": {"a": "b"}, "outputs": {"out": "hdr"}, "params": {"format": "rgba16f"}},
    {"name": "a", "type": "Blend", "outputs": {"out": "a"}}
  ],
  "output": "ldr"
})");
    CHECK(pass_order(g) == std::vector<std::string>{"a", "b", "c", "tonemap"});
}

TEST_CASE("order: independent passes keep file order, so reordering the file reorders only them") {
    auto pipeline = [](bool swapped) {
        const std::string x = R"({"name": "x", "type": "Blend", "outputs": {"out": "x"}})";
        const std::string y = R"({"name": "y", "type": "Blend", "outputs": {"out": "y"}})";
        return R"({"passes": [)" + (swapped ? y + "," + x : x + "," + y) + R"(,
    {"name": "z", "type": "Blend", "inputs": {"a": "x", "b": "y"}, "outputs": {"out": "z"}},
    {"name": "w", "type": "Blend", "outputs": {"out": "w"}},
    {"name": "final", "type": "Blend", "inputs": {"a": "z", "b": "w"}, "outputs": {"out": "out"}}
  ], "output": "out"})";
    };
    CHECK(pass_order(compile_ok(pipeline(false))) ==
          std::vector<std::string>{"x", "y", "z", "w", "final"});
    CHECK(pass_order(compile_ok(pipeline(true))) ==
          std::vector<std::string>{"y", "x", "z", "w", "final"});
}

TEST_CASE(
    "versions: several writers run in file order; each reader sees the last write before it") {
    // forward renders hdr_ms, a readback looks at it, an overlay draws onto it, resolve reads
    // the result. The readback must run between the two writes, whatever the file's order of
    // independent things.
    const CompiledGraph g = compile_ok(R"({
  "resources": {"hdr_ms": {"format": "rgba16f", "samples": 4}, "depth_ms": {"format": "depth32f", "samples": 4}},
  "passes": [
    {"name": "forward", "type": "PBRForward", "outputs": {"color": "hdr_ms", "depth": "depth_ms"}},
    {"name": "peek", "type": "Readback", "inputs": {"src": "hdr_ms"}},
    {"name": "sky", "type": "Overlay", "outputs": {"dst": "hdr_ms"}},
    {"name": "resolve", "type": "MSAAResolve", "inputs": {"src": "hdr_ms"}, "outputs": {"dst": "hdr"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hdr"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})");
    CHECK(pass_order(g) ==
          std::vector<std::string>{"forward", "peek", "sky", "resolve", "tonemap"});
    const auto& hdr = res(g, "hdr_ms");
    CHECK(hdr.writers == std::vector<int>{0, 2});
    CHECK(hdr.readers == std::vector<int>{1, 3});
    CHECK(hdr.first == 0);
    CHECK(hdr.last == 3);
    // The overlay draws onto forward's picture: it loads it, and forward stores it.
    CHECK(pass(g, "sky").output("dst")->load == LoadOp::Load);
    CHECK(pass(g, "forward").output("color")->store == StoreOp::Store);
}

TEST_CASE("versions: a later write does not reach readers before it in file order") {
    // b reads x between the writes of a1 and a2: it must run before a2 even though a2 is
    // independent of b's own output.
    const CompiledGraph g = compile_ok(R"({
  "passes": [
    {"name": "a1", "type": "Blend", "outputs": {"out": "x"}},
    {"name": "b", "type": "Blend", "inputs": {"a": "x"}, "outputs": {"out": "y"}},
    {"name": "a2", "type": "Blend", "outputs": {"out": "x"}},
    {"name": "c", "type": "Blend", "inputs": {"a": "x", "b": "y"}, "outputs": {"out": "z"}}
  ],
  "output": "z"
})");
    CHECK(pass_order(g) == std::vector<std::string>{"a1", "b", "a2", "c"});
    // a2 clears x: a1's result is dead once b has read it.
    CHECK(pass(g, "a1").output("out")->store == StoreOp::Store);
    CHECK(pass(g, "a2").output("out")->load == LoadOp::Clear);
}

TEST_CASE("versions: a cleared rewrite nobody reads before makes the earlier writer dead") {
    const CompiledGraph g = compile_ok(R"({
  "passes": [
    {"name": "a1", "type": "Blend", "outputs": {"out": "x"}},
    {"name": "a2", "type": "Blend", "outputs": {"out": "x"}},
    {"name": "c", "type": "Blend", "inputs": {"a": "x"}, "outputs": {"out": "z"}}
  ],
  "output": "z"
})");
    CHECK(pass_order(g) == std::vector<std::string>{"a2", "c"});
    REQUIRE(g.culled.size() == 1);
    CHECK(g.culled[0].name == "a1");
    CHECK(g.culled[0].reason == "nothing it writes (x) reaches the output 'z'");
}

TEST_CASE("versions: a pass that reads and writes one resource gets a new version") {
    const CompiledGraph g = compile_ok(R"({
  "passes": [
    {"name": "base", "type": "Blend", "outputs": {"out": "ldr"}},
    {"name": "sharpen", "type": "Blend", "inputs": {"a": "ldr"}, "outputs": {"out": "ldr"}},
    {"name": "peek", "type": "Readback", "inputs": {"src": "ldr"}}
  ],
  "output": "ldr"
})");
    CHECK(pass_order(g) == std::vector<std::string>{"base", "sharpen", "peek"});
    const auto& sharpen = pass(g, "sharpen");
    const int in = sharpen.input("a")->resources.at(0);
    const int out = sharpen.output("out")->resources.at(0);
    CHECK(g.resources[std::size_t(in)].name == "ldr");
    CHECK(g.resources[std::size_t(out)].name == "ldr@2");
    CHECK(in != out);
    CHECK(g.resources[std::size_t(in)].physical != g.resources[std::size_t(out)].physical);
    CHECK(g.output == out);
    CHECK(pass(g, "peek").input("src")->resources.at(0) == out);
}

TEST_CASE("the debug pipeline: DebugView draws onto tonemap's output") {
    std::string json = kExamplePipeline;
    json.replace(json.find("\"enabled\": false,"), 17, "");
    const CompiledGraph g = compile_ok(json);
    CHECK(pass_order(g) == std::vector<std::string>{"shadow[0]", "shadow[1]", "forward", "resolve",
                                                    "tonemap", "debug"});
    CHECK(g.culled.empty());
    const auto& ldr = res(g, "ldr");
    CHECK(ldr.writers == std::vector<int>{4, 5});
    CHECK(pass(g, "debug").output("ldr")->load == LoadOp::Load);
    CHECK(pass(g, "tonemap").output("ldr")->store == StoreOp::Store);
    CHECK(pass(g, "debug").input("shadow_maps")->resources.size() == 2);
    // The shadow maps live until the debug view has read them.
    CHECK(res(g, "shadow_map[0]").last == 5);
}
