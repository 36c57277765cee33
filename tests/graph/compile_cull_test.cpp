// Disabled passes and fallbacks, culling, side effects and the lifetimes they extend.
#include <doctest/doctest.h>

#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

PipelineDesc parsed(const std::string& json) {
    std::vector<Diagnostic> d;
    auto desc = parse_pipeline(json, "test.json", d);
    INFO(format_all(d));
    REQUIRE(desc.has_value());
    return std::move(*desc);
}

}  // namespace

TEST_CASE("disable: an optional input falls back when its only producer is disabled") {
    PipelineDesc desc = parsed(kExamplePipeline);
    CHECK(apply_disable(desc, "shadow").empty());
    const CompileResult r = compile(desc, test_registry(), options_with(2));
    INFO(format_all(r.diagnostics));
    REQUIRE(r.ok());
    const CompiledGraph& g = *r.graph;
    CHECK(pass_order(g) == std::vector<std::string>{"forward", "resolve", "tonemap"});
    const SlotBinding* maps = pass(g, "forward").input("shadow_maps");
    REQUIRE(maps);
    CHECK(maps->fallback);
    CHECK(maps->resources.empty());
    REQUIRE(g.culled.size() == 2);
    CHECK(g.culled[0].name == "shadow");
    CHECK(g.culled[0].reason == "disabled");
    CHECK(g.culled[0].type_name == "ShadowDepth");
    CHECK(g.culled[0].writes == std::vector<std::string>{"shadow_map[]"});
    CHECK(g.culled[1].name == "debug");
}

TEST_CASE("disable: a required input whose only producer is disabled fails, naming both passes") {
    PipelineDesc desc = parsed(kExamplePipeline);
    CHECK(apply_disable(desc, "resolve").empty());
    const CompileResult r = compile(desc, test_registry(), options_with(2));
    REQUIRE_FALSE(r.ok());
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].format() == "test.json:15:55: /passes/3/inputs/hdr: error E024 "
                                       "disabled-producer: pass 'tonemap' (Tonemap) reads "
                                       "'hdr' through its required slot 'hdr', but the only pass "
                                       "writing it, 'resolve', is disabled "
                                       "(enable 'resolve' or bind 'hdr' to another resource)");
}

TEST_CASE("disable: another writer of the same resource still provides it") {
    PipelineDesc desc = parsed(R"({
  "passes": [
    {"name": "a", "type": "Blend", "outputs": {"out": "x"}},
    {"name": "b", "type": "Blend", "params": {"weight": 0.5}, "outputs": {"out": "x"}},
    {"name": "t", "type": "Blend", "inputs": {"a": "x"}, "outputs": {"out": "out"}}
  ],
  "output": "out"
})");
    CHECK(apply_disable(desc, "b").empty());
    const CompileResult r = compile(desc, test_registry(), options_with(0));
    REQUIRE(r.ok());
    CHECK(pass_order(*r.graph) == std::vector<std::string>{"a", "t"});
    CHECK_FALSE(pass(*r.graph, "t").input("a")->fallback);
}

TEST_CASE("cull: passes that do not reach the output are culled with a reason") {
    const CompiledGraph g = compile_ok(R"({
  "passes": [
    {"name": "unused", "type": "Blend", "outputs": {"out": "junk"}},
    {"name": "src", "type": "Blend", "outputs": {"out": "x"}},
    {"name": "chain", "type": "Blend", "inputs": {"a": "junk"}, "outputs": {"out": "junk2"}},
    {"name": "nothing", "type": "Blend"},
    {"name": "final", "type": "Blend", "inputs": {"a": "x"}, "outputs": {"out": "out"}}
  ],
  "output": "out"
})");
    CHECK(pass_order(g) == std::vector<std::string>{"src", "final"});
    REQUIRE(g.culled.size() == 3);
    CHECK(g.culled[0].name == "unused");
    CHECK(g.culled[0].reason == "nothing it writes (junk) reaches the output 'out'");
    CHECK(g.culled[0].writes == std::vector<std::string>{"junk"});
    CHECK(g.culled[1].name == "chain");
    CHECK(g.culled[1].reads == std::vector<std::string>{"junk"});
    CHECK(g.culled[2].name == "nothing");
    CHECK(g.culled[2].reason == "writes nothing and is not a side effect");
    // Culled passes take their resources with them.
    CHECK(g.find_resource("junk") == -1);
    CHECK(g.find_resource("junk2") == -1);
}

TEST_CASE("cull: side effects are kept (type flag and file flag), and so is what they read") {
    const CompiledGraph g = compile_ok(R"({
  "passes": [
    {"name": "probe_src", "type": "Blend", "outputs": {"out": "probe"}},
    {"name": "dump", "type": "Readback", "inputs": {"src": "probe"}},
    {"name": "marked", "type": "Blend", "side_effect": true, "outputs": {"out": "side"}},
    {"name": "final", "type": "Blend", "outputs": {"out": "out"}}
  ],
  "output": "out"
})");
    CHECK(pass_order(g) == std::vector<std::string>{"probe_src", "dump", "marked", "final"});
    CHECK(g.culled.empty());
    CHECK(pass(g, "dump").side_effect);
    CHECK(pass(g, "marked").side_effect);
    CHECK_FALSE(pass(g, "final").side_effect);
    // Nobody reads `side`: its contents are discarded after the pass.
    CHECK(pass(g, "marked").output("out")->store == StoreOp::DontCare);
}

TEST_CASE("cull off keeps every enabled pass; the poison switch is passed through") {
    CompileOptions o = options_with(2);
    o.cull = false;
    o.poison_transients = true;
    const CompiledGraph g = compile_ok(R"({
  "passes": [
    {"name": "unused", "type": "Blend", "outputs": {"out": "junk"}},
    {"name": "final", "type": "Blend", "outputs": {"out": "out"}},
    {"name": "off", "type": "Blend", "enabled": false, "outputs": {"out": "junk3"}}
  ],
  "output": "out"
})",
                                       o);
    CHECK(pass_order(g) == std::vector<std::string>{"unused", "final"});
    REQUIRE(g.culled.size() == 1);
    CHECK(g.culled[0].reason == "disabled");
    CHECK(g.options.poison_transients);
    CHECK_FALSE(g.options.cull);
}

TEST_CASE("lifetimes: a side-effect pass extends the lifetime of what it reads") {
    // t1 is read by b early and by a readback at the very end. Without the readback t1 would
    // die at b and could share a texture with t3; with it, it must live to the end.
    const std::string json = R"({
  "passes": [
    {"name": "a", "type": "Blend", "outputs": {"out": "t1"}},
    {"name": "b", "type": "Blend", "inputs": {"a": "t1"}, "outputs": {"out": "t2"}},
    {"name": "c", "type": "Blend", "inputs": {"a": "t2"}, "outputs": {"out": "t3"}},
    {"name": "d", "type": "Blend", "inputs": {"a": "t3"}, "outputs": {"out": "out"}},
    {"name": "dump", "type": "Readback", "inputs": {"src": "t1"}}
  ],
  "output": "out"
})";
    const CompiledGraph g = compile_ok(json);
    CHECK(pass_order(g) == std::vector<std::string>{"a", "b", "c", "d", "dump"});
    const auto& t1 = res(g, "t1");
    CHECK(t1.first == 0);
    CHECK(t1.last == 4);
    CHECK(t1.readers == std::vector<int>{1, 4});
    CHECK(t1.physical != res(g, "t3").physical);
    CHECK(t1.physical != res(g, "out").physical);
    CHECK(pass(g, "a").output("out")->store == StoreOp::Store);

    // Control: without the readback t1 ends at b and t3 reuses its texture.
    std::string without = json;
    without.erase(
        without.find(",\n    {\"name\": \"dump\""),
        std::string(
            ",\n    {\"name\": \"dump\", \"type\": \"Readback\", \"inputs\": {\"src\": \"t1\"}}")
            .size());
    const CompiledGraph h = compile_ok(without);
    CHECK(res(h, "t1").last == 1);
    CHECK(res(h, "t1").physical == res(h, "t3").physical);
}

TEST_CASE("lifetimes: the output lives to the end of the frame") {
    const CompiledGraph g = compile_ok(R"({
  "passes": [
    {"name": "a", "type": "Blend", "outputs": {"out": "out"}},
    {"name": "b", "type": "Blend", "side_effect": true, "outputs": {"out": "x"}},
    {"name": "c", "type": "Blend", "side_effect": true, "inputs": {"a": "x"}, "outputs": {"out": "y"}}
  ],
  "output": "out"
})");
    CHECK(res(g, "out").first == 0);
    CHECK(res(g, "out").last == 2);
    CHECK(res(g, "out").physical != res(g, "y").physical);
    CHECK(pass(g, "a").output("out")->store == StoreOp::Store);
}
