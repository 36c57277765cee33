// --set PASS.PARAM=VALUE, --disable PASS and value parsing by declared type.
#include <doctest/doctest.h>

#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

PipelineDesc example() {
    std::vector<Diagnostic> d;
    auto desc = parse_pipeline(kExamplePipeline, "forward.json", d);
    REQUIRE(desc.has_value());
    return std::move(*desc);
}

std::string one(const std::vector<Diagnostic>& d) {
    INFO(format_all(d));
    REQUIRE(d.size() == 1);
    return d[0].format();
}

}  // namespace

TEST_CASE("--set changes a param by its declared type; every instance of a repeat gets it") {
    PipelineDesc desc = example();
    CHECK(apply_set(desc, test_registry(), "tonemap.exposure=2.5").empty());
    CHECK(apply_set(desc, test_registry(), "tonemap.operator=aces").empty());
    CHECK(apply_set(desc, test_registry(), "shadow.resolution=1024").empty());
    CHECK(apply_set(desc, test_registry(), "forward.clear_color=1, 0.5,0").empty());
    CHECK(apply_set(desc, test_registry(), "forward.pcf_radius=3").empty());
    const CompileResult r = compile(desc, test_registry(), options_with(2));
    INFO(format_all(r.diagnostics));
    REQUIRE(r.ok());
    const CompiledGraph& g = *r.graph;
    CHECK(pass(g, "tonemap").params.get_float("exposure") == 2.5f);
    CHECK(pass(g, "tonemap").params.get_enum("operator") == "aces");
    CHECK(pass(g, "shadow[0]").params.get_int("resolution") == 1024);
    CHECK(pass(g, "shadow[1]").params.get_int("resolution") == 1024);
    CHECK(res(g, "shadow_map[1]").desc.width == 1024);
    CHECK(pass(g, "forward").params.get_vec3("clear_color") == glm::vec3(1.0f, 0.5f, 0.0f));
    CHECK(pass(g, "forward").output("color")->clear_color == glm::vec4(1.0f, 0.5f, 0.0f, 1.0f));
    CHECK(desc.passes[3].params.at("exposure").loc.pointer == "/passes/3/params/exposure");
    CHECK(desc.passes[3].params.at("exposure").value == 2.5);
}

TEST_CASE("--set errors: E030 for syntax, params and values, E031 for passes") {
    PipelineDesc desc = example();
    CHECK(one(apply_set(desc, test_registry(), "tonemap.exposure")) ==
          "forward.json: error E030 bad-override: --set expects PASS.PARAM=VALUE, not "
          "'tonemap.exposure'");
    CHECK(
        one(apply_set(desc, test_registry(), "exposure=1")) ==
        "forward.json: error E030 bad-override: --set expects PASS.PARAM=VALUE, not 'exposure=1'");
    CHECK(one(apply_set(desc, test_registry(), "tonemapp.exposure=1")) ==
          "forward.json: error E031 unknown-pass: no pass named 'tonemapp' (did you mean "
          "'tonemap'?)");
    CHECK(one(apply_set(desc, test_registry(), "tonemap.exposur=1")) ==
          "forward.json: error E030 bad-override: --set tonemap.exposur=1: pass 'tonemap' "
          "(Tonemap) has no param "
          "'exposur'; its params: operator, exposure (did you mean 'exposure'?)");
    CHECK(one(apply_set(desc, test_registry(), "tonemap.exposure=abc")) ==
          "forward.json: error E030 bad-override: --set tonemap.exposure=abc: param 'exposure': "
          "'abc' is not a number");
    CHECK(one(apply_set(desc, test_registry(), "tonemap.exposure=99")) ==
          "forward.json: error E030 bad-override: --set tonemap.exposure=99: param 'exposure': "
          "'99' is out of range, "
          "expected 0..16");
    CHECK(one(apply_set(desc, test_registry(), "tonemap.operator=reinhart")) ==
          "forward.json: error E030 bad-override: --set tonemap.operator=reinhart: param "
          "'operator': 'reinhart' is "
          "not one of aces, reinhard, khronos_neutral (did you mean 'reinhard'?)");
    // Nothing changed by the failures.
    CHECK(desc.passes[3].params.at("exposure").value == 1.0);
    CHECK(desc.passes[3].params.count("operator") == 1);
    CHECK(desc.passes[3].params.at("operator").value == "reinhard");
}

TEST_CASE("--disable: a pass by name, E031 for an unknown one") {
    PipelineDesc desc = example();
    CHECK(apply_disable(desc, "forward").empty());
    CHECK_FALSE(desc.passes[1].enabled);
    CHECK(
        one(apply_disable(desc, "shadows")) ==
        "forward.json: error E031 unknown-pass: no pass named 'shadows' (did you mean 'shadow'?)");
}

TEST_CASE("parse_param_value: every declared type") {
    std::string err;
    const ParamDecl b = param("b", ParamType::Bool, false);
    CHECK(parse_param_value(b, "true", err) == ParamValue{true});
    CHECK(parse_param_value(b, "0", err) == ParamValue{false});
    CHECK_FALSE(parse_param_value(b, "maybe", err));
    CHECK(err == "'maybe' is not true or false");
    const ParamDecl i = param("i", ParamType::Int, 1, 0, 10);
    CHECK(parse_param_value(i, " 7 ", err) == ParamValue{7});
    CHECK_FALSE(parse_param_value(i, "7.5", err));
    CHECK(err == "'7.5' is not an int");
    CHECK_FALSE(parse_param_value(i, "11", err));
    CHECK(err == "'11' is out of range, expected 0..10");
    CHECK_FALSE(parse_param_value(i, "99999999999999999999", err));
    const ParamDecl f = param("f", ParamType::Float, 1.0f);
    CHECK(parse_param_value(f, "-1e3", err) == ParamValue{-1000.0f});
    CHECK(parse_param_value(f, "+2", err) == ParamValue{2.0f});
    CHECK_FALSE(parse_param_value(f, "nan", err));
    CHECK_FALSE(parse_param_value(f, "1e999", err));
    CHECK_FALSE(parse_param_value(f, "", err));
    const ParamDecl e = param("e", ParamType::Enum, std::string("a"), {}, {}, {"alpha", "beta"});
    CHECK(parse_param_value(e, "beta", err) == ParamValue{std::string("beta")});
    CHECK_FALSE(parse_param_value(e, "alpa", err));
    CHECK(err == "'alpa' is not one of alpha, beta (did you mean 'alpha'?)");
    const ParamDecl c = param("c", ParamType::Color, glm::vec3(0.0f), 0.0, 1.0);
    CHECK(parse_param_value(c, "0,0.5,1", err) == ParamValue{glm::vec3(0.0f, 0.5f, 1.0f)});
    CHECK_FALSE(parse_param_value(c, "0,0.5", err));
    CHECK(err == "'0,0.5' is not three numbers [r, g, b]");
    CHECK_FALSE(parse_param_value(c, "0,0.5,2", err));
    CHECK(err == "'0,0.5,2' is out of range, expected 0..1 per component");
    const ParamDecl s = param("s", ParamType::String, std::string());
    CHECK(parse_param_value(s, "any text", err) == ParamValue{std::string("any text")});
}

TEST_CASE("format_value and param_type_name") {
    CHECK(format_value(ParamValue{1.5f}) == "1.5");
    CHECK(format_value(ParamValue{0.1f}) == "0.1");
    CHECK(format_value(ParamValue{3}) == "3");
    CHECK(format_value(ParamValue{true}) == "true");
    CHECK(format_value(ParamValue{std::string("pcf")}) == "pcf");
    CHECK(format_value(ParamValue{glm::vec3(0.0f)}) == "0,0,0");
    CHECK(param_type_name(ParamType::Color) == "color");
    ParamSet p;
    p.set("x", 1);
    CHECK(p.get_int("x") == 1);
    CHECK_THROWS_AS(p.get("y"), std::out_of_range);
}

TEST_CASE("ParamSet: sorted storage with a map view that follows changes") {
    ParamSet p;
    p.set("b", 2);
    p.set("a", 1);
    const auto& m = p.values();
    REQUIRE(m.size() == 2);
    CHECK(m.begin()->first == "a");
    p.set("c", 3);
    p.set("a", 5);
    CHECK(&p.values() == &m);
    CHECK(m.size() == 3);
    CHECK(m.at("a") == ParamValue{5});
    CHECK(p.get_int("a") == 5);
    ParamSet q = p;
    CHECK(q == p);
    CHECK(q.values() == m);
    q.set("a", 6);
    CHECK_FALSE(q == p);
    p = q;
    CHECK(m.at("a") == ParamValue{6});  // a map handed out stays valid and follows assignment
    ParamSet moved = std::move(q);
    CHECK(moved.get_int("a") == 6);
    const ParamSet r = ParamSet::from_sorted({{"z", 1}, {"y", 2}});
    CHECK(r.values().begin()->first == "y");
    CHECK(r.get_int("z") == 1);
    CHECK(r.size() == 2);
}
