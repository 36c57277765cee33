// Scratch textures declared by a pass type: one transient per pass instance, alive during that
// pass only, sized after a slot, aliased like any transient, in the memory report and the
// exports; an `unless_bound` scratch only while its output is unbound.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {
const char* kTwoBlurs = R"({
  "passes": [
    {"name": "scene", "type": "Blend", "params": {"format": "rgba16f"}, "outputs": {"out": "hdr"}},
    {"name": "b1", "type": "Blur", "inputs": {"src": "hdr"}, "outputs": {"dst": "soft"}},
    {"name": "b2", "type": "Blur", "inputs": {"src": "soft"}, "outputs": {"dst": "softer", "depth": "d"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "softer"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})";
}  // namespace

TEST_CASE("scratch: a transient per pass, sized after its slot, living during that pass") {
    const CompiledGraph g = compile_ok(kTwoBlurs);
    const CompiledResource& t1 = res(g, "b1/tmp");
    const CompiledResource& t2 = res(g, "b2/tmp");
    CHECK(t1.scratch);
    CHECK(t1.desc.width == 640);  // half of dst (the screen, 1280x720)
    CHECK(t1.desc.height == 360);
    CHECK(t1.desc.format == Format::RGBA16F);
    CHECK(t1.first == g.find_pass("b1"));
    CHECK(t1.last == g.find_pass("b1"));
    CHECK(t2.first == g.find_pass("b2"));
    // Disjoint lifetimes, one description: one texture for both.
    CHECK(t1.physical == t2.physical);
    // b1's depth output is unbound: it gets its own depth scratch; b2 binds "d" and does not.
    CHECK(res(g, "b1/own_depth").desc.format == Format::Depth32F);
    CHECK(g.find_resource("b2/own_depth") == -1);
    const CompiledPass& b1 = pass(g, "b1");
    REQUIRE(b1.scratch.size() == 2);
    CHECK(b1.scratch[0].slot == "tmp");
    CHECK(b1.scratch[1].load == LoadOp::Clear);  // attached: cleared
    CHECK(pass(g, "b2").scratch.size() == 1);
    // The memory report counts them like any transient.
    std::uint64_t created = 0;
    for (const auto& t : g.physical)
        if (!t.persistent) created += t.desc.bytes();
    CHECK(created == g.bytes_aliased);
    std::uint64_t each = 0;
    for (const auto& r : g.resources)
        if (!r.persistent && !r.imported && r.physical >= 0) each += r.desc.bytes();
    CHECK(each == g.bytes_unaliased);
    CHECK(g.bytes_unaliased - g.bytes_aliased >= t2.desc.bytes());
}

TEST_CASE("scratch in the exports: text, dot and JSON") {
    const CompiledGraph g = compile_ok(kTwoBlurs);
    const std::string text = plan_to_text(g);
    CHECK(text.find("scratch tmp: b1/tmp") != std::string::npos);
    CHECK(text.find("scratch own_depth: b1/own_depth") != std::string::npos);
    CHECK(plan_to_dot(g).find("label=\"scratch tmp\"") != std::string::npos);
    const auto j = nlohmann::json::parse(plan_to_json(g));
    bool pass_seen = false, res_seen = false;
    for (const auto& p : j["passes"])
        if (p["name"] == "b2") pass_seen = p["scratch"][0]["resources"][0] == "b2/tmp";
    for (const auto& r : j["resources"])
        if (r["name"] == "b2/tmp") res_seen = r["scratch"] == true;
    CHECK(pass_seen);
    CHECK(res_seen);
}
