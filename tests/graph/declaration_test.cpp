// Pass type declarations are checked once, at registration: slot, scratch and param names a
// pass looks up by string are then known to exist and to mean one thing.
#include <doctest/doctest.h>

#include "tests/graph/test_registry.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

PassType base_type() {
    PassType t;
    t.name = "Probe";
    t.help = "test";
    t.slots = {in_slot("src", SlotKind::Color, SampleReq::Single, true),
               out_slot("dst", SlotKind::Color, OutputInit::Clear)};
    t.params = {param("strength", ParamType::Float, 0.5f, 0.0, 1.0)};
    return t;
}

std::string problem_after(void (*edit)(PassType&)) {
    PassType t = base_type();
    edit(t);
    return declaration_problem(t);
}

}  // namespace

TEST_CASE("a well-formed declaration registers") {
    CHECK(declaration_problem(base_type()) == "");
    PassRegistry r;
    CHECK_NOTHROW(r.add(base_type()));
    CHECK(r.find("Probe") != nullptr);
}

TEST_CASE("registration refuses a declaration a pass could not look up unambiguously") {
    CHECK(problem_after([](PassType& t) {
              t.slots.push_back(in_slot("src", SlotKind::Color, SampleReq::Single, false));
          }) == "pass type Probe: input 'src' declared twice");
    CHECK(problem_after([](PassType& t) { t.slots[0].name = "Src"; }) ==
          "pass type Probe: input 'Src' is not a lower-case identifier");
    CHECK(problem_after([](PassType& t) { t.slots[1].name = "dst-2"; }) ==
          "pass type Probe: output 'dst-2' is not a lower-case identifier");
    CHECK(problem_after([](PassType& t) {
              t.params.push_back(param("strength", ParamType::Int, 1));
          }) == "pass type Probe: param 'strength' declared twice");
    CHECK(problem_after([](PassType& t) {
              ScratchDecl s;
              s.name = "tmp";
              t.scratch.push_back(s);
              t.scratch.push_back(s);
          }) == "pass type Probe: scratch 'tmp' declared twice");
    CHECK(problem_after([](PassType& t) {
              ScratchDecl s;
              s.name = "chain";
              s.relative_to = "hdr";
              t.scratch.push_back(s);
          }) == "pass type Probe: scratch 'chain' is sized relative to 'hdr', which is not a slot");
    CHECK(problem_after([](PassType& t) {
              ScratchDecl s;
              s.name = "depth";
              s.unless_bound = "src";
              t.scratch.push_back(s);
          }) == "pass type Probe: scratch 'depth' names 'src' as its output, which is not an "
                "output slot");
    CHECK(problem_after([](PassType& t) {
              ScratchDecl s;
              s.name = "height";
              s.size_param = "strength";  // a float
              t.scratch.push_back(s);
          }) == "pass type Probe: scratch 'height' is sized by 'strength', which is not an int "
                "param");
    // An input and an output, or a scratch and the output it stands in for (DebugView's depth),
    // may share a name: the lookups (input, output, scratch) say which one they mean.
    CHECK(problem_after([](PassType& t) {
              t.slots.push_back(out_slot("src", SlotKind::Color, OutputInit::Clear));
              ScratchDecl s;
              s.name = "dst";
              s.unless_bound = "dst";
              t.scratch.push_back(s);
          }) == "");
}

TEST_CASE("registration refuses a param default outside its type, range or choices") {
    CHECK(problem_after([](PassType& t) { t.params[0].default_value = 1.5f; }) ==
          "pass type Probe: param 'strength' (float): default 1.5 is outside its type, range or "
          "choices");
    CHECK(problem_after([](PassType& t) { t.params[0].default_value = 1; }) ==
          "pass type Probe: param 'strength' (float): default 1 is outside its type, range or "
          "choices");
    CHECK(problem_after([](PassType& t) {
              t.params.push_back(
                  param("mode", ParamType::Enum, std::string("fast"), {}, {}, {"exact", "pcf"}));
          }) == "pass type Probe: param 'mode' (enum): default fast is outside its type, range or "
                "choices");
    CHECK(problem_after([](PassType& t) {
              t.params.push_back(
                  param("tint", ParamType::Color, glm::vec3(0.5f, 2.0f, 0.0f), 0.0, 1.0));
          }) != "");
    PassRegistry r;
    PassType t = base_type();
    t.params[0].default_value = -1.0f;
    CHECK_THROWS_WITH_AS(r.add(t),
                         "pass type Probe: param 'strength' (float): default -1 is outside its "
                         "type, range or choices",
                         std::logic_error);
    CHECK(r.find("Probe") == nullptr);
}

TEST_CASE("a lookup of an undeclared slot names the pass, the slot and what is declared") {
    const PassType t = base_type();
    CHECK(&t.declared_slot("src", SlotDir::Input, "blur") == &t.slots[0]);
    CHECK_THROWS_WITH_AS((void)t.declared_slot("scr", SlotDir::Input, "blur"),
                         "pass 'blur' (Probe) asked for input slot 'scr', which Probe does not "
                         "declare (its inputs: src)",
                         std::logic_error);
    CHECK_THROWS_WITH_AS((void)t.declared_slot("src", SlotDir::Output, "blur"),
                         "pass 'blur' (Probe) asked for output slot 'src', which Probe does not "
                         "declare (its outputs: dst)",
                         std::logic_error);
}
