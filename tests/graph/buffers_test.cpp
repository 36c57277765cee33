// Buffer resources: a slot of kind Buffer writes or reads a buffer (its bytes from the writing
// slot or the file's "bytes"); buffers have lifetimes like textures, each its own GL buffer
// (never aliased, with textures or each other), counted in the memory report and listed in
// the text, dot and JSON exports. Errors: a buffer bound to a texture slot and the reverse
// (E034), a buffer read nobody writes (E017), a bad size (E026), levels of a buffer (E032).
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

// `rec[]` written by a repeated Record, read whole by UseRecord; `extra` passes follow.
std::string records(const std::string& resources = "", const std::string& record_params = "",
                    const std::string& use_inputs = R"("recs": "rec[]")") {
    return R"({
  "resources": {)" +
           resources + R"(},
  "passes": [
    {"name": "record", "type": "Record", "repeat": "shadow_lights", "outputs": {"rec": "rec[]"})" +
           (record_params.empty() ? "" : ", \"params\": {" + record_params + "}") + R"(},
    {"name": "use", "type": "UseRecord", "inputs": {)" +
           use_inputs + R"(}, "outputs": {"out": "ldr"}}
  ],
  "output": "ldr"
})";
}

std::string first_error(const std::string& json, const CompileOptions& o = options_with(2)) {
    const Outcome out = compile_text(json, o);
    CHECK_FALSE(out.graph.has_value());
    REQUIRE_FALSE(out.diagnostics.empty());
    INFO(out.errors());
    return out.diagnostics.front().format();
}

}  // namespace

TEST_CASE("buffers: a repeated pass writes one buffer per instance, each its own physical buffer") {
    const CompiledGraph g = compile_ok(records(), options_with(3));
    CHECK(pass_order(g) == std::vector<std::string>{"record[0]", "record[1]", "record[2]", "use"});
    std::vector<int> physical;
    for (int k = 0; k < 3; ++k) {
        const CompiledResource& r = res(g, "rec[" + std::to_string(k) + "]");
        CHECK(r.desc.buffer);
        CHECK(r.desc.buffer_bytes == 64);
        CHECK(r.desc.bytes() == 64);
        CHECK(r.layer == -1);  // not a layer of an array texture
        CHECK(r.first == k);
        CHECK(r.last == 3);
        REQUIRE(r.physical >= 0);
        CHECK(g.physical[std::size_t(r.physical)].desc.buffer);
        CHECK(g.physical[std::size_t(r.physical)].resources ==
              std::vector<int>{g.find_resource("rec[" + std::to_string(k) + "]")});
        physical.push_back(r.physical);
    }
    CHECK(physical[0] != physical[1]);
    CHECK(physical[1] != physical[2]);
    // The buffers' bytes are their own line of the report: not in the texture totals.
    CHECK(g.bytes_buffers == 3 * 64);
    const std::uint64_t ldr = res(g, "ldr").desc.bytes();
    CHECK(g.bytes_aliased == ldr);
    CHECK(g.bytes_unaliased == ldr);
    const SlotBinding* in = g.passes[3].input("recs");
    REQUIRE(in);
    CHECK(in->resources.size() == 3);
    CHECK_FALSE(in->fallback);
}

TEST_CASE("buffers: never aliased, even with disjoint lifetimes and equal sizes") {
    const CompiledGraph g = compile_ok(R"({
  "passes": [
    {"name": "a", "type": "Record", "outputs": {"rec": "ra"}},
    {"name": "ua", "type": "UseRecord", "inputs": {"rec": "ra"}, "outputs": {"out": "x"}},
    {"name": "b", "type": "Record", "outputs": {"rec": "rb"}},
    {"name": "ub", "type": "UseRecord", "inputs": {"rec": "rb", "tex": "x"}, "outputs": {"out": "ldr"}}
  ],
  "output": "ldr"
})");
    CHECK(res(g, "ra").last < res(g, "rb").first);
    CHECK(res(g, "ra").physical != res(g, "rb").physical);
    CHECK(g.bytes_buffers == 128);
}

TEST_CASE("buffers: the file may give \"bytes\", which must agree with the writing slot") {
    CHECK(res(compile_ok(records(R"("rec[]": {"bytes": 64})")), "rec[0]").desc.buffer_bytes == 64);
    CHECK(first_error(records(R"("rec[]": {"bytes": 32})")) ==
          "test.json:2:17: /resources/rec[]: error E021 desc-conflict: resource 'rec[]' is "
          "described with bytes 32, but slot 'rec' of pass 'record' (Record) produces 64");
}

TEST_CASE("buffers: a bad size is E026 with its pointer") {
    CHECK(first_error(records(R"("rec[]": {"bytes": 0})")) ==
          "test.json:2:27: /resources/rec[]/bytes: error E026 bad-resource: buffer 'rec[]' has 0 "
          "bytes, expected a whole number in 1..67108864");
    CHECK(first_error(records(R"("rec[]": {"bytes": 1e12})"))
              .find("/resources/rec[]/bytes: error E026 bad-resource: buffer 'rec[]' has ") !=
          std::string::npos);
    CHECK(first_error(records(R"("rec[]": {"bytes": 2.5})"))
              .find("/resources/rec[]/bytes: error E026") != std::string::npos);
    // A pass type whose record size follows a param: its zero is reported at the binding.
    CHECK(first_error(records("", R"("bytes": 0)")) ==
          "test.json:4:81: /passes/0/outputs/rec: error E026 bad-resource: buffer 'rec[]' has 0 "
          "bytes, expected a whole number in 1..67108864");
}

TEST_CASE("buffers: a buffer has no texture fields, each one named") {
    const Outcome out =
        compile_text(records(R"("rec[]": {"bytes": 64, "format": "rgba8", "mips": 2})"));
    CHECK_FALSE(out.graph.has_value());
    INFO(out.errors());
    REQUIRE(out.diagnostics.size() >= 2);
    CHECK(out.errors().find("/resources/rec[]/format: error E026 bad-resource: resource 'rec[]' "
                            "is a buffer (\"bytes\") and cannot have 'format'") !=
          std::string::npos);
    CHECK(out.errors().find("/resources/rec[]/mips: error E026 bad-resource: resource 'rec[]' "
                            "is a buffer (\"bytes\") and cannot have 'mips'") != std::string::npos);
}

TEST_CASE("buffers: a buffer bound to a texture slot, and a texture to a buffer slot, are E034") {
    CHECK(first_error(R"({
  "passes": [
    {"name": "a", "type": "Record", "outputs": {"rec": "r"}},
    {"name": "use", "type": "UseRecord", "inputs": {"tex": "r"}, "outputs": {"out": "ldr"}}
  ],
  "output": "ldr"
})") == "test.json:4:53: /passes/1/inputs/tex: error E034 buffer-mismatch: slot 'tex' of pass "
        "'use' (UseRecord) takes a texture, but 'r' is a buffer (64 bytes) (a buffer is read "
        "with PassContext::input_buffer)");
    CHECK(first_error(R"({
  "passes": [
    {"name": "fill", "type": "UseRecord", "outputs": {"out": "img"}},
    {"name": "use", "type": "UseRecord", "inputs": {"rec": "img"}, "outputs": {"out": "ldr"}}
  ],
  "output": "ldr"
})") == "test.json:4:53: /passes/1/inputs/rec: error E034 buffer-mismatch: slot 'rec' of pass "
        "'use' (UseRecord) takes a buffer, but 'img' is a texture (rgba8 (colour))");
    // A file-described buffer written through a texture slot.
    CHECK(first_error(R"({
  "resources": {"img": {"bytes": 16}},
  "passes": [
    {"name": "fill", "type": "UseRecord", "outputs": {"out": "img"}},
    {"name": "use", "type": "UseRecord", "inputs": {"rec": "img"}, "outputs": {"out": "ldr"}}
  ],
  "output": "ldr"
})") == "test.json:4:55: /passes/0/outputs/out: error E034 buffer-mismatch: slot 'out' of pass "
        "'fill' (UseRecord) takes a texture, but 'img' is a buffer (16 bytes) (a buffer is read "
        "with PassContext::input_buffer)");
}

TEST_CASE("buffers: a buffer read nobody writes is E017, a level past its one is E032") {
    CHECK(first_error(records("", "", R"("rec": "nowhere")")) ==
          "test.json:5:53: /passes/1/inputs/rec: error E017 never-written: resource 'nowhere' is "
          "read by pass 'use' but no pass writes it");
    // A buffer has one "level": anything past it does not exist.
    CHECK(first_error(R"({
  "passes": [
    {"name": "a", "type": "Record", "outputs": {"rec": "r"}},
    {"name": "use", "type": "UseRecord", "inputs": {"rec": "r.mip[1]"}, "outputs": {"out": "ldr"}}
  ],
  "output": "ldr"
})")
              .find("error E032 bad-level: ") != std::string::npos);
}

TEST_CASE("buffers: the text, dot and JSON exports list them with their bytes") {
    const CompiledGraph g = compile_ok(records(), options_with(2));
    const std::string text = plan_to_text(g);
    INFO(text);
    CHECK(text.find("        out rec: rec[0]  (buffer)\n") != std::string::npos);
    CHECK(text.find("        in  recs: rec[0], rec[1]\n") != std::string::npos);
    CHECK(text.find("buffer 64 B") != std::string::npos);
    CHECK(text.find("; 2 buffers 128 bytes\n") != std::string::npos);

    const std::string dot = plan_to_dot(g);
    CHECK(dot.find(R"("r:rec[1]" [shape=note)") != std::string::npos);
    CHECK(dot.find(R"(rec[1]\nbuffer 64 B\n[1, 2] #)") != std::string::npos);

    const auto j = nlohmann::json::parse(plan_to_json(g));
    CHECK(j["memory"]["bytes_buffers"] == 128);
    bool found = false;
    for (const auto& r : j["resources"])
        if (r["name"] == "rec[0]") {
            found = true;
            CHECK(r["kind"] == "buffer");
            CHECK(r["bytes"] == 64);
            CHECK_FALSE(r.contains("format"));
        }
    CHECK(found);
}

TEST_CASE("buffers: \"bytes\" round-trips through to_json") {
    std::vector<Diagnostic> d;
    const auto desc = parse_pipeline(records(R"("rec[]": {"bytes": 64})"), "t.json", d);
    REQUIRE(desc);
    REQUIRE(desc->resources.size() == 1);
    CHECK(desc->resources[0].bytes == std::uint64_t(64));
    CHECK(to_json(*desc)["resources"]["rec[]"]["bytes"] == 64);
}
