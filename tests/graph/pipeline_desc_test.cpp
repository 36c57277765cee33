// JSON → PipelineDesc: fields, pointers and line:column, shape errors, hostile input, round trip.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "graph/json_scan.h"
#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

std::vector<Diagnostic> parse_errors(const std::string& json) {
    std::vector<Diagnostic> d;
    const auto desc = parse_pipeline(json, "p.json", d);
    CHECK_FALSE(desc.has_value());
    return d;
}

std::string only_error(const std::string& json) {
    const auto d = parse_errors(json);
    INFO(format_all(d));
    REQUIRE(d.size() == 1);
    return d[0].format();
}

}  // namespace

TEST_CASE("parse: fields of the issue's example, with pointers and line:column") {
    std::vector<Diagnostic> diags;
    const auto desc = parse_pipeline(kExamplePipeline, "forward.json", diags);
    INFO(format_all(diags));
    REQUIRE(desc.has_value());
    CHECK(desc->file == "forward.json");
    CHECK(desc->name == "forward");
    CHECK(desc->output == "ldr");
    CHECK(desc->output_loc.pointer == "/output");
    CHECK(desc->output_loc.line == 21);
    CHECK(desc->output_loc.column == 3);
    REQUIRE(desc->resources.size() == 2);
    CHECK(desc->resources[0].name == "hdr_ms");  // file order is kept
    CHECK(desc->resources[0].format == Format::RGBA16F);
    CHECK(desc->resources[0].size == SizeSpec{});
    CHECK(desc->resources[0].samples == 4);
    CHECK_FALSE(desc->resources[0].layers.has_value());
    CHECK(desc->resources[1].loc.pointer == "/resources/depth_ms");
    CHECK(desc->resources[1].loc.line == 5);
    CHECK(desc->resources[1].loc.column == 5);
    REQUIRE(desc->passes.size() == 5);
    const PassDesc& shadow = desc->passes[0];
    CHECK(shadow.name == "shadow");
    CHECK(shadow.repeat == "shadow_lights");
    CHECK(shadow.loc.pointer == "/passes/0");
    CHECK(shadow.loc.line == 8);
    CHECK(shadow.loc.column == 5);
    const SlotRef& out = shadow.outputs.at("depth");
    CHECK(out.resource == "shadow_map");
    CHECK(out.array);
    CHECK(out.loc.pointer == "/passes/0/outputs/depth");
    CHECK(out.loc.line == 9);
    CHECK(out.loc.column == 18);
    CHECK(shadow.params.at("resolution").value == 2048);
    CHECK(shadow.params.at("resolution").loc.pointer == "/passes/0/params/resolution");
    const PassDesc& debug = desc->passes[4];
    CHECK_FALSE(debug.enabled);
    CHECK(debug.type_loc.pointer == "/passes/4/type");
    CHECK(debug.type_loc.line == 17);
    CHECK(debug.type_loc.column == 25);
    CHECK(debug.inputs.at("hdr").resource == "hdr");
    CHECK_FALSE(debug.inputs.at("hdr").array);
}

TEST_CASE("parse: malformed JSON reports line:column") {
    CHECK(only_error("{\n  \"passes\": [\n    {\"name\": \"a\",, }\n  ]\n}") ==
          "p.json:3:18: error E001 malformed-json: malformed JSON: syntax error while parsing "
          "object key - "
          "unexpected ','; expected string literal");
    CHECK(
        only_error("[1, 2") ==
        "p.json:1:6: error E001 malformed-json: malformed JSON: syntax error while parsing array - "
        "unexpected end of input; expected ']'");
    CHECK(
        only_error("") ==
        "p.json:1:1: error E001 malformed-json: malformed JSON: syntax error while parsing value - "
        "unexpected end of input; expected '[', '{', or a literal");
    // A number too large for a double has a place too.
    CHECK(only_error("{\"passes\": [],\n \"x\": 1e999}") ==
          "p.json:2:7: error E001 malformed-json: malformed JSON: number overflow parsing '1e999'");
    // NaN is not JSON.
    CHECK(only_error("{\"passes\": [NaN]}").find("E001 malformed-json") != std::string::npos);
}

TEST_CASE("parse: wrong JSON types are E002 with their pointer") {
    CHECK(
        only_error(
            R"({"passes": [{"name": "a", "type": "Tonemap", "enabled": "yes"}], "output": "x"})") ==
        "p.json:1:46: /passes/0/enabled: error E002 bad-field: 'enabled' must be true or false, "
        "not a string");
    CHECK(only_error(R"({"passes": {}})") ==
          "p.json:1:2: /passes: error E002 bad-field: 'passes' must be an array, not an object");
    CHECK(only_error(R"([])") ==
          "p.json:1:1: error E002 bad-field: the pipeline must be an object, not an array");
    CHECK(only_error(R"({"passes": [{"name": "a", "type": "T", "inputs": {"x": 3}}]})") ==
          "p.json:1:51: /passes/0/inputs/x: error E002 bad-field: slot 'x' must be a resource "
          "name, not a number");
    CHECK(
        only_error(R"({"passes": [{"name": "a"}]})") ==
        "p.json:1:13: /passes/0: error E002 bad-field: missing required field 'type' in pass 'a'");
    CHECK(only_error(R"({"output": "x"})") ==
          "p.json:1:1: error E002 bad-field: missing required field 'passes' in the pipeline");
    CHECK(only_error(R"({"passes": [{"name": "a", "type": "T", "ouputs": {}}]})") ==
          "p.json:1:40: /passes/0/ouputs: error E002 bad-field: unknown field 'ouputs' in pass; "
          "expected one of "
          "name, type, enabled, side_effect, repeat, inputs, outputs, params (did you mean "
          "'outputs'?)");
    CHECK(only_error(R"({"passes": [{"name": "my pass", "type": "T"}]})") ==
          "p.json:1:14: /passes/0/name: error E002 bad-field: invalid pass name 'my pass': use "
          "letters, "
          "digits, '_' and '-'");
    CHECK(only_error(R"({"passes": [{"name": "a", "type": "T", "outputs": {"x": "a.b"}}]})") ==
          "p.json:1:52: /passes/0/outputs/x: error E002 bad-field: invalid resource name 'a.b': "
          "use letters, "
          "digits, '_' and '-'");
    // Keys starting with '_' are comments; "description" is free text.
    std::vector<Diagnostic> d;
    const auto desc = parse_pipeline(
        R"({"_note": 1, "description": "hi", "passes": [{"_c": "x", "name": "a", "type": "T"}]})",
        "p.json", d);
    REQUIRE(desc.has_value());
    CHECK(desc->description == "hi");
}

TEST_CASE("parse: duplicate keys are reported, not silently resolved") {
    CHECK(only_error("{\"passes\": [],\n \"passes\": []}") ==
          "p.json:2:2: /passes: error E002 bad-field: duplicate key 'passes'");
}

TEST_CASE("parse: all shape errors of a file are collected") {
    const auto d = parse_errors(R"({
  "resources": {"a": {"format": "rgba16", "samples": 3}, "b": {"size": [0, 5]}, "c": {"size": {"scale": -1}}},
  "passes": [{"type": 5}, {"name": "x", "type": "T", "enabled": 1}]
})");
    REQUIRE(d.size() == 7);
    CHECK(d[0].format() ==
          "p.json:2:23: /resources/a/format: error E026 bad-resource: unknown format 'rgba16'; "
          "expected one of rgba8, srgba8, rgba16f, rgba32f, rg16f, r32f, r8, depth32f, depth24 "
          "(did you mean 'rgba16f'?)");
    CHECK(d[1].format() == "p.json:2:43: /resources/a/samples: error E026 bad-resource: samples "
                           "must be 1, 2, 4 or 8, not 3");
    CHECK(
        d[2].format() ==
        "p.json:2:73: /resources/b/size/0: error E026 bad-resource: width is 0, expected 1..16384");
    CHECK(
        d[3].format() ==
        "p.json:2:96: /resources/c/size/scale: error E026 bad-resource: scale must be a number in "
        "(0, 16], not -1");
    CHECK(d[4].format() ==
          "p.json:3:14: /passes/0: error E002 bad-field: missing required field 'name' in pass");
    CHECK(
        d[5].format() ==
        "p.json:3:15: /passes/0/type: error E002 bad-field: 'type' must be a string, not a number");
    CHECK(d[6].format() == "p.json:3:54: /passes/1/enabled: error E002 bad-field: 'enabled' must "
                           "be true or false, not a number");
}

TEST_CASE("parse: hostile input neither crashes nor hangs") {
    // Deep nesting is refused before anything recursive sees it.
    const std::string deep =
        "{\"passes\": [], \"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
    CHECK(only_error(deep) == "p.json:1:84: error E028 limit: JSON nested deeper than 64 levels");
    // Nesting inside params within the limit is kept as data.
    std::vector<Diagnostic> d;
    const auto desc = parse_pipeline(
        R"({"passes": [{"name": "a", "type": "T", "params": {"p": [[[[[[[[1]]]]]]]]}}]})", "p.json",
        d);
    CHECK(desc.has_value());
    // Huge, negative and fractional numbers where counts are expected.
    CHECK(
        only_error(
            R"({"resources": {"a": {"format": "rgba8", "size": [99999999999999999999, 1]}}, "passes": []})") ==
        "p.json:1:50: /resources/a/size/0: error E026 bad-resource: width is 1e+20, expected "
        "1..16384");
    CHECK(
        only_error(R"({"resources": {"a": {"format": "rgba8", "size": [-5, 1]}}, "passes": []})") ==
        "p.json:1:50: /resources/a/size/0: error E026 bad-resource: width is -5, expected "
        "1..16384");
    CHECK(only_error(
              R"({"resources": {"a": {"format": "rgba8", "size": [1.5, 1]}}, "passes": []})") ==
          "p.json:1:50: /resources/a/size/0: error E002 bad-field: width must be a whole number, "
          "not a number");
    CHECK(only_error(R"({"resources": {"a": {"layers": 1e300}}, "passes": []})") ==
          "p.json:1:22: /resources/a/layers: error E026 bad-resource: layers must be 1..2048, not "
          "1e+300");
    CHECK(only_error(R"({"resources": {"a": {"size": "scren"}}, "passes": []})") ==
          "p.json:1:22: /resources/a/size: error E026 bad-resource: size must be \"screen\", "
          "[width, height] or "
          "{\"scale\": s}, not \"scren\" (did you mean 'screen'?)");
    // Too large a file.
    CHECK(only_error(std::string(kMaxPipelineBytes + 1, ' ')) ==
          "p.json: error E028 limit: the file has 16777217 bytes, more than the limit of 16777216");
    // Invalid UTF-8 and control characters.
    CHECK(only_error("{\"passes\": [{\"name\": \"\xff\"}]}").find("E001") != std::string::npos);
    // Escaped keys still get their place (pointer escapes ~ and /).
    std::vector<Diagnostic> e;
    CHECK_FALSE(parse_pipeline(R"({"passes": [], "a/b~": 1})", "p.json", e));
    REQUIRE(e.size() == 1);
    CHECK(e[0].pointer == "/a~1b~0");
    CHECK(e[0].column == 16);
}

TEST_CASE("parse: too many passes is a limit, checked before conversion") {
    std::string json = "{\"passes\": [";
    for (std::size_t i = 0; i <= kMaxPasses; ++i)
        json += i ? ",{}" : "{}";
    json += "]}";
    CHECK(only_error(json) ==
          "p.json:1:2: /passes: error E028 limit: 10001 passes exceed the limit of 10000");
}

TEST_CASE("parse: to_json round trip") {
    std::vector<Diagnostic> d;
    const std::string json = R"({
  "pipeline": "rt", "description": "round trip",
  "resources": {"a": {"format": "rgba16f", "size": [640, 480], "samples": 2, "layers": 3, "persistent": true},
                "b": {"size": {"scale": 0.5}, "imported": true}, "shadow_map[]": {"format": "depth32f"}},
  "passes": [
    {"name": "s", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "shadow_map[]"},
     "params": {"resolution": 512, "bias": 0.1}},
    {"name": "x", "type": "Blend", "enabled": false, "side_effect": true, "inputs": {"a": "a", "b": "b"},
     "outputs": {"out": "c"}, "params": {"offset": [1, 2, 3], "label": "hi", "half": true}}
  ],
  "output": "c"
})";
    const auto a = parse_pipeline(json, "rt.json", d);
    REQUIRE(a.has_value());
    const std::string text = to_json_text(*a);
    const auto b = parse_pipeline(text, "rt.json", d);
    INFO(format_all(d));
    REQUIRE(b.has_value());
    CHECK(to_json_text(*b) == text);
    CHECK(to_json(*b) == to_json(*a));
    CHECK(b->description == "round trip");
    REQUIRE(b->resources.size() == 3);
    CHECK(b->resources[0].size == SizeSpec{SizeSpec::Kind::Fixed, 640, 480, 1.0});
    CHECK(b->resources[0].samples == 2);
    CHECK(b->resources[0].layers == 3);
    CHECK(b->resources[0].persistent);
    CHECK(b->resources[1].imported);
    CHECK(b->resources[1].size->kind == SizeSpec::Kind::Scale);
    CHECK(b->resources[1].size->scale == 0.5);
    CHECK(b->resources[2].name == "shadow_map[]");
    REQUIRE(b->passes.size() == 2);
    CHECK(b->passes[0].outputs.at("depth").array);
    CHECK(b->passes[1].side_effect);
    CHECK_FALSE(b->passes[1].enabled);
    CHECK(b->passes[1].params.at("offset").value == nlohmann::json::array({1, 2, 3}));
    // The text keeps the file's order of keys.
    CHECK(text.find("\"pipeline\"") < text.find("\"resources\""));
    CHECK(text.find("\"resources\"") < text.find("\"passes\""));
    CHECK(text.find("\"passes\"") < text.find("\"output\""));
}

TEST_CASE("load_pipeline: unreadable file and a real one") {
    std::vector<Diagnostic> d;
    CHECK_FALSE(load_pipeline("/nonexistent/dir/x.json", d));
    REQUIRE(d.size() == 1);
    CHECK(d[0].code == ErrorCode::MalformedJson);
    CHECK(d[0].format().rfind(
              "/nonexistent/dir/x.json: error E001 malformed-json: cannot read the file: ", 0) ==
          0);
    const auto path = std::filesystem::temp_directory_path() / "facet_graph_load_test.json";
    {
        std::ofstream out(path);
        out << kExamplePipeline;
    }
    d.clear();
    const auto desc = load_pipeline(path.string(), d);
    std::filesystem::remove(path);
    REQUIRE(desc.has_value());
    CHECK(desc->file == path.string());
    CHECK(desc->passes.size() == 5);
}

TEST_CASE("json_scan: line starts, BOM and pointer escapes") {
    JsonPositions pos("{\n  \"a\": [1,\n    {\"b\": 2}]\n}");
    std::vector<std::pair<std::string, std::size_t>> dups;
    pos.index("{\n  \"a\": [1,\n    {\"b\": 2}]\n}", 8, dups);
    CHECK(dups.empty());
    CHECK(pos.find("").line == 1);
    CHECK(pos.find("/a").line == 2);
    CHECK(pos.find("/a").column == 3);
    CHECK(pos.find("/a/1").line == 3);
    CHECK(pos.find("/a/1").column == 5);
    CHECK(pos.find("/a/1/b").column == 6);
    CHECK(pos.find("/nope").line == 0);
    CHECK(pointer_append("/x", "a/b~c") == "/x/a~1b~0c");
    std::vector<Diagnostic> d;
    CHECK(parse_pipeline("\xEF\xBB\xBF{\"passes\": []}", "p.json", d).has_value());
}
