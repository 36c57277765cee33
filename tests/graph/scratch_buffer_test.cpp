// Scratch buffers declared by a pass type (ScratchDecl::buffer): fixed bytes + bytes per element
// × the plan's count of a registered set (at least min_elements), a buffer of their own per
// pass instance (never aliased), in bytes_buffers and the exports; declarations that could give
// an empty buffer or name no set are refused at registration.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

const char* kTwoTallies = R"({
  "passes": [
    {"name": "g1", "type": "Tally", "outputs": {"out": "a"}},
    {"name": "g2", "type": "Tally", "outputs": {"out": "b"}},
    {"name": "blend", "type": "Blend", "inputs": {"a": "a", "b": "b"}, "outputs": {"out": "ldr"}}
  ],
  "output": "ldr"
})";

// "Tally": a fixed block and records sized by the "items" set (at least 2). Its own registry
// (with the test registry's Blend): the shared one's docs and type lists stay as they are.
PassType tally_type() {
    PassType t;
    t.name = "Tally";
    t.help = "fills a block and a record per item, then draws";
    t.slots.push_back(out_slot("out", SlotKind::Color, OutputInit::Clear,
                               [](const ParamSet&) { return desc_of(Format::RGBA8); }));
    ScratchDecl block;
    block.name = "block";
    block.buffer = true;
    block.bytes = 64;
    t.scratch.push_back(block);
    ScratchDecl records;
    records.name = "records";
    records.buffer = true;
    records.bytes = 16;
    records.bytes_per_element = 32;
    records.per_element_of = "items";
    records.min_elements = 2;
    t.scratch.push_back(records);
    return t;
}

const PassRegistry& tally_registry() {
    static const PassRegistry r = [] {
        PassRegistry reg;
        reg.add_set({"items", "things a scratch buffer holds a record of", nullptr});
        reg.add(tally_type());
        reg.add(*test_registry().find("Blend"));
        return reg;
    }();
    return r;
}

CompiledGraph compile_tally(const std::string& json, int items) {
    std::vector<Diagnostic> d;
    auto desc = parse_pipeline(json, "tally.json", d);
    INFO(format_all(d));
    REQUIRE(desc.has_value());
    CompileOptions o = options_with(2);
    if (items >= 0) o.with_set("items", items);
    auto r = compile(*desc, tally_registry(), o);
    INFO(format_all(r.diagnostics));
    REQUIRE(r.graph.has_value());
    return std::move(*r.graph);
}

PassType tally_with(void (*edit)(ScratchDecl&)) {
    PassType t = tally_type();
    edit(t.scratch[1]);
    return t;
}

}  // namespace

TEST_CASE("scratch buffers: sized by the plan's count of their set, one buffer each, in "
          "bytes_buffers") {
    const CompiledGraph g = compile_tally(kTwoTallies, 5);
    const CompiledResource& block = res(g, "g1/block");
    const CompiledResource& records = res(g, "g1/records");
    CHECK(block.scratch);
    CHECK(block.desc.buffer);
    CHECK(block.desc.bytes() == 64);
    CHECK(records.desc.buffer);
    CHECK(records.desc.bytes() == 16 + 32 * 5);
    CHECK(records.first == g.find_pass("g1"));
    CHECK(records.last == g.find_pass("g1"));
    // Disjoint lifetimes and one description, yet a buffer each: buffers are never aliased.
    const CompiledResource& records2 = res(g, "g2/records");
    CHECK(records2.desc == records.desc);
    REQUIRE(records.physical >= 0);
    CHECK(records.physical != records2.physical);
    CHECK(g.physical[std::size_t(records.physical)].desc.buffer);
    CHECK(g.bytes_buffers == 2 * (64 + 16 + 32 * 5));
    // No texture memory for them.
    std::uint64_t textures = 0;
    for (const auto& t : g.physical)
        if (!t.desc.buffer && !t.persistent) textures += t.desc.bytes();
    CHECK(textures == g.bytes_aliased);
    const CompiledPass& g1 = pass(g, "g1");
    REQUIRE(g1.scratch.size() == 2);
    CHECK(g1.scratch[1].slot == "records");
    CHECK(g1.scratch[1].load == LoadOp::DontCare);
}

TEST_CASE("scratch buffers: a set the plan has fewer (or no) elements of gives min_elements") {
    CHECK(res(compile_tally(kTwoTallies, 1), "g1/records").desc.bytes() == 16 + 32 * 2);
    CHECK(res(compile_tally(kTwoTallies, -1), "g1/records").desc.bytes() == 16 + 32 * 2);
    CHECK(res(compile_tally(kTwoTallies, 100), "g1/records").desc.bytes() == 16 + 32 * 100);
}

TEST_CASE("scratch buffers in the exports: text, dot and JSON") {
    const CompiledGraph g = compile_tally(kTwoTallies, 3);
    const std::string text = plan_to_text(g);
    CHECK(text.find("scratch records: g1/records  (buffer)") != std::string::npos);
    CHECK(text.find("buffer 112 B") != std::string::npos);
    CHECK(text.find("4 buffers 352 bytes") != std::string::npos);
    CHECK(plan_to_dot(g).find("\"r:g2/records\" [shape=note") != std::string::npos);
    const auto j = nlohmann::json::parse(plan_to_json(g));
    bool found = false;
    for (const auto& r : j["resources"])
        if (r["name"] == "g2/records")
            found = r["scratch"] == true && r["kind"] == "buffer" && r["bytes"] == 112;
    CHECK(found);
    CHECK(j["memory"]["bytes_buffers"] == 352);
}

TEST_CASE("scratch buffer declarations: an empty size or a missing set is refused") {
    CHECK(declaration_problem(tally_type()) == "");
    CHECK(declaration_problem(tally_with([](ScratchDecl& s) {
              s.bytes = 0;
              s.min_elements = 0;
          })) == "pass type Tally: scratch buffer 'records' can be empty (bytes, and "
                 "bytes_per_element × min_elements, are 0)");
    CHECK(declaration_problem(tally_with([](ScratchDecl& s) { s.per_element_of = ""; })) ==
          "pass type Tally: scratch buffer 'records' has bytes_per_element but no "
          "per_element_of set");
    CHECK(declaration_problem(tally_with([](ScratchDecl& s) { s.bytes_per_element = 0; })) ==
          "pass type Tally: scratch buffer 'records' is sized by the set 'items' with "
          "bytes_per_element 0");
    CHECK(declaration_problem(tally_with([](ScratchDecl& s) { s.bytes = kMaxBufferBytes; })) ==
          "pass type Tally: scratch buffer 'records' holds 67108928 bytes at least, more than "
          "67108864");
    // The set must be registered before the type that sizes by it.
    PassRegistry r;
    const PassType t = tally_type();
    try {
        r.add(t);
        FAIL("registered a scratch buffer sized by an unknown set");
    } catch (const std::logic_error& e) {
        CHECK(std::string(e.what()) ==
              "pass type Tally: scratch buffer 'records' is sized by the set 'items', which is "
              "not registered (add_set before add)");
    }
    r.add_set({"items", "things", nullptr});
    CHECK_NOTHROW(r.add(t));
}
