// Persistent scratch of a repeat set: a table a pass fills once per plan (PBRForward's sheen
// albedo table), kept for the plan's life, never aliased, counted as persistent, and allocated
// only when the scene gives the set elements, so a scene without them pays nothing.
#include <stdexcept>
#include <string>

#include <doctest/doctest.h>

#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

PassType tabled_type() {
    PassType t;
    t.name = "Tabled";
    t.help = "reads a table of its own";
    t.slots.push_back(in_slot("src", SlotKind::Color, SampleReq::Single, true));
    t.slots.push_back(out_slot("dst", SlotKind::Color, OutputInit::Overwrite,
                               [](const ParamSet&) { return desc_of(Format::RGBA16F); }));
    ScratchDecl table;
    table.name = "table";
    table.format = Format::R32F;
    table.width = table.height = 32;
    table.persistent = true;
    table.only_with_set = "things";
    t.scratch.push_back(table);
    return t;
}

const PassRegistry& registry() {
    static const PassRegistry r = [] {
        PassRegistry reg = make_test_registry();
        reg.add_set({"things", "elements of a test", nullptr});
        reg.add(tabled_type());
        return reg;
    }();
    return r;
}

const char* kPipeline = R"({
  "passes": [
    {"name": "scene", "type": "Blend", "params": {"format": "rgba16f"}, "outputs": {"out": "hdr"}},
    {"name": "t1", "type": "Tabled", "inputs": {"src": "hdr"}, "outputs": {"dst": "a"}},
    {"name": "t2", "type": "Tabled", "inputs": {"src": "a"}, "outputs": {"dst": "b"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "b"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})";

CompiledGraph compile_with(int things) {
    std::vector<Diagnostic> diags;
    auto desc = parse_pipeline(kPipeline, "test.json", diags);
    REQUIRE(desc);
    CompileOptions o = options_with(0);
    o.with_set("things", things);
    auto r = compile(*desc, registry(), o);
    INFO(format_all(r.diagnostics));
    REQUIRE(r.graph.has_value());
    return std::move(*r.graph);
}

}  // namespace

TEST_CASE("persistent scratch of a set: absent while the set is empty") {
    const CompiledGraph g = compile_with(0);
    CHECK(g.find_resource("t1/table") == -1);
    CHECK(g.find_resource("t2/table") == -1);
    CHECK(pass(g, "t1").scratch.empty());
    CHECK(g.bytes_persistent == 0);
}

TEST_CASE("persistent scratch of a set: one kept texture per pass, counted as persistent") {
    const CompiledGraph g = compile_with(1);
    const CompiledResource& a = res(g, "t1/table");
    const CompiledResource& b = res(g, "t2/table");
    CHECK(a.scratch);
    CHECK(a.persistent);
    CHECK(a.desc.format == Format::R32F);
    CHECK(a.desc.width == 32);
    CHECK(a.desc.height == 32);
    // Disjoint lifetimes and one description, yet two textures: a kept table is never aliased
    // (a transient scratch would share one, tests/graph/scratch_test.cpp).
    REQUIRE(a.physical >= 0);
    REQUIRE(b.physical >= 0);
    CHECK(a.physical != b.physical);
    CHECK(g.physical[std::size_t(a.physical)].persistent);
    CHECK(g.bytes_persistent == 2u * 32u * 32u * 4u);
    // Nothing of it in the transient budget.
    std::uint64_t transient = 0;
    for (const auto& t : g.physical)
        if (!t.persistent && !t.desc.buffer) transient += t.desc.bytes();
    CHECK(transient == g.bytes_aliased);
    const std::string text = plan_to_text(g);
    CHECK(text.find("scratch table: t1/table") != std::string::npos);
}

TEST_CASE("persistent scratch: a set that is not registered is refused at registration") {
    PassRegistry reg = make_test_registry();
    try {
        reg.add(tabled_type());
        FAIL("registered");
    } catch (const std::logic_error& e) {
        CHECK(std::string(e.what()) ==
              "pass type Tabled: scratch 'table' exists only with the set 'things', which is not "
              "registered (add_set before add)");
    }
}

TEST_CASE("persistent scratch: declared attached is refused at registration") {
    PassType t = tabled_type();
    t.scratch.front().attach = true;
    CHECK(declaration_problem(t) ==
          "pass type Tabled: scratch 'table' is persistent and attached (an attached scratch is "
          "cleared before every execute)");
    t = tabled_type();
    t.scratch.front().only_with_set = "Things";
    CHECK(declaration_problem(t) ==
          "pass type Tabled: scratch 'table' names 'Things' as its set, which is not a lower-case "
          "identifier");
}
