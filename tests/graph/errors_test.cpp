// Every compiler error code with its exact message, place and hint; collection of all errors;
// the catalogue itself.
#include <doctest/doctest.h>

#include <set>

#include "graph/errors.h"
#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

std::vector<std::string> errors_of(const std::string& json,
                                   const CompileOptions& o = options_with(2)) {
    const Outcome out = compile_text(json, o);
    CHECK_FALSE(out.graph.has_value());
    std::vector<std::string> lines;
    for (const auto& d : out.diagnostics)
        lines.push_back(d.format());
    return lines;
}

std::string error_of(const std::string& json, const CompileOptions& o = options_with(2)) {
    const auto e = errors_of(json, o);
    INFO(format_all(compile_text(json, o).diagnostics));
    REQUIRE(e.size() == 1);
    return e[0];
}

// A valid tail: tonemap of `hdr` into the output.
const std::string kTail = R"(,
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hdr"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})";

}  // namespace

TEST_CASE("E010 unknown pass type, with did-you-mean") {
    CHECK(error_of(R"({"passes": [
    {"name": "h", "type": "Blnd", "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:2:19: /passes/0/type: error E010 unknown-pass-type: "
                             "unknown pass type 'Blnd' (did you mean 'Blend'?)");
    CHECK(error_of(R"({"passes": [
    {"name": "h", "type": "Zzzzzz", "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:2:19: /passes/0/type: error E010 unknown-pass-type: "
                             "unknown pass type 'Zzzzzz' (known types: "
                             "Blend, Blur, DebugView, Downsample, EnvBake, MSAAResolve, "
                             "Overlay, PBRForward, Pyramid, Readback, Record, ShadowDepth, ...)");
}

TEST_CASE("E011 duplicate pass name") {
    CHECK(error_of(R"({"passes": [
    {"name": "tonemap", "type": "Blend", "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:3:6: /passes/1/name: error E011 duplicate-pass-name: "
                             "duplicate pass name 'tonemap' (first used at /passes/0)");
}

TEST_CASE("E012 unknown slot, with did-you-mean or the other direction") {
    CHECK(error_of(R"({"passes": [
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}, "inputs": {"aa": "x"}})" +
                   kTail) == "test.json:2:74: /passes/0/inputs/aa: error E012 unknown-slot: pass "
                             "'h' (Blend) has no input slot 'aa'; "
                             "its input slots: a, b, c (did you mean 'a'?)");
    CHECK(error_of(R"({"passes": [
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}, "inputs": {"out": "x"}})" +
                   kTail) ==
          "test.json:2:74: /passes/0/inputs/out: error E012 unknown-slot: pass 'h' (Blend) has no "
          "input slot 'out'; "
          "its input slots: a, b, c ('out' is an output slot of Blend: move it to \"outputs\")");
}

TEST_CASE("E013 unknown param") {
    CHECK(error_of(R"({"passes": [
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}, "params": {"wieght": 1}})" +
                   kTail) ==
          "test.json:2:74: /passes/0/params/wieght: error E013 unknown-param: pass 'h' (Blend) has "
          "no param 'wieght'; "
          "its params: format, half, weight, label, offset (did you mean 'weight'?)");
}

TEST_CASE("E014 param of the wrong type") {
    const std::string head = R"({"passes": [
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}, "params": )";
    CHECK(error_of(head + R"({"weight": "high"}})" + kTail) ==
          "test.json:2:74: /passes/0/params/weight: error E014 param-type: param 'weight' of pass "
          "'h' (Blend) must be "
          "a number, not a string \"high\"");
    CHECK(error_of(head + R"({"half": 1}})" + kTail) ==
          "test.json:2:74: /passes/0/params/half: error E014 param-type: param 'half' of pass 'h' "
          "(Blend) must be "
          "true or false, not 1");
    CHECK(error_of(head + R"({"offset": [1, 2]}})" + kTail) ==
          "test.json:2:74: /passes/0/params/offset: error E014 param-type: param 'offset' of pass "
          "'h' (Blend) must be "
          "three numbers [x, y, z], not an array [1,2]");
    CHECK(error_of(R"({"passes": [
    {"name": "s", "type": "ShadowDepth", "outputs": {"depth": "d"}, "params": {"resolution": 1.5}},
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:2:80: /passes/0/params/resolution: error E014 param-type: "
                             "param 'resolution' of pass 's' "
                             "(ShadowDepth) must be an int, not 1.5");
}

TEST_CASE("E015 param out of range or not one of the choices") {
    const std::string head = R"({"passes": [
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}, "params": )";
    CHECK(error_of(head + R"({"weight": 2}})" + kTail) ==
          "test.json:2:74: /passes/0/params/weight: error E015 param-range: param 'weight' of pass "
          "'h' (Blend) is 2, "
          "expected 0..1");
    CHECK(error_of(head + R"({"format": "rgba61f"}})" + kTail) ==
          "test.json:2:74: /passes/0/params/format: error E015 param-range: param 'format' of pass "
          "'h' (Blend) is "
          "'rgba61f', expected one of rgba8, rgba16f (did you mean 'rgba16f'?)");
    CHECK(error_of(R"({"passes": [
    {"name": "s", "type": "ShadowDepth", "outputs": {"depth": "d"}, "params": {"resolution": 1e12}},
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:2:80: /passes/0/params/resolution: error E015 param-range: "
                             "param 'resolution' of pass 's' "
                             "(ShadowDepth) is 1000000000000.0, expected 16..16384");
}

TEST_CASE("E016 missing required input") {
    CHECK(error_of(R"({"passes": [
    {"name": "tonemap", "type": "Tonemap", "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})") == "test.json:2:5: /passes/0: error E016 missing-input: pass 'tonemap' (Tonemap) has no input "
        "for its required slot 'hdr'");
}

TEST_CASE("E017 read but never written, with did-you-mean") {
    CHECK(error_of(R"({"passes": [
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hrd"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})") == "test.json:3:55: /passes/1/inputs/hdr: error E017 never-written: resource 'hrd' is read by "
        "pass 'tonemap' "
        "but no pass writes it (did you mean 'hdr'?)");
    // Optional inputs are checked too: a typo must not silently become a fallback.
    CHECK(error_of(R"({"passes": [
    {"name": "h", "type": "Blend", "inputs": {"b": "nothing"}, "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:2:47: /passes/0/inputs/b: error E017 never-written: "
                             "resource 'nothing' is read by pass 'h' but "
                             "no pass writes it");
    // A pass that reads and writes a resource needs an earlier writer.
    CHECK(error_of(R"({"passes": [
    {"name": "h", "type": "Blend", "inputs": {"a": "hdr"}, "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:2:47: /passes/0/inputs/a: error E017 never-written: "
                             "resource 'hdr' is read and written by pass "
                             "'h', but no pass before it writes it");
}

TEST_CASE("E018 cycle, printed a -> b -> a") {
    CHECK(error_of(R"({"passes": [
    {"name": "a", "type": "Blend", "inputs": {"a": "y"}, "outputs": {"out": "x"}},
    {"name": "b", "type": "Blend", "inputs": {"a": "x"}, "outputs": {"out": "y"}},
    {"name": "h", "type": "Blend", "inputs": {"a": "y"}, "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:2:5: /passes/0: error E018 cycle: cycle: a -> b -> a (each "
                             "pass in it needs something the next "
                             "one writes)");
    CHECK(error_of(R"({"passes": [
    {"name": "h", "type": "Blend", "inputs": {"a": "z"}, "outputs": {"out": "hdr"}},
    {"name": "a", "type": "Blend", "inputs": {"a": "y"}, "outputs": {"out": "x"}},
    {"name": "b", "type": "Blend", "inputs": {"a": "x"}, "outputs": {"out": "w"}},
    {"name": "c", "type": "Blend", "inputs": {"a": "w"}, "outputs": {"out": "y"}},
    {"name": "d", "type": "Blend", "inputs": {"a": "y"}, "outputs": {"out": "z"}})" +
                   kTail) == "test.json:3:5: /passes/1: error E018 cycle: cycle: a -> b -> c -> a "
                             "(each pass in it needs something the "
                             "next one writes)");
}

TEST_CASE("E019 wrong kind: depth where colour is needed and the reverse") {
    CHECK(error_of(R"({"passes": [
    {"name": "s", "type": "ShadowDepth", "outputs": {"depth": "d"}},
    {"name": "h", "type": "Blend", "inputs": {"a": "d"}, "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:3:47: /passes/1/inputs/a: error E019 wrong-kind: slot 'a' "
                             "of pass 'h' (Blend) takes a colour "
                             "resource, but 'd' is depth32f (depth)");
    CHECK(error_of(R"({"resources": {"shadow_map[]": {"format": "rgba16f"}},
  "passes": [
    {"name": "s", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "shadow_map[]"}},
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:3:81: /passes/0/outputs/depth: error E019 wrong-kind: slot "
                             "'depth' of pass 's' (ShadowDepth) "
                             "takes a depth resource, but 'shadow_map[]' is rgba16f (colour)");
}

TEST_CASE("E020 sample mismatch, with the MSAAResolve hint") {
    const std::string ms =
        R"({"resources": {"hdr_ms": {"format": "rgba16f", "samples": 4}, "d": {"format": "depth32f", "samples": 4}},
  "passes": [
    {"name": "f", "type": "PBRForward", "outputs": {"color": "hdr_ms", "depth": "d"}},)";
    CHECK(error_of(ms + R"(
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hdr_ms"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})") == "test.json:4:55: /passes/1/inputs/hdr: error E020 sample-mismatch: slot 'hdr' of pass "
        "'tonemap' (Tonemap) "
        "needs a single-sampled resource, but 'hdr_ms' has 4 samples (insert an MSAAResolve pass)");
    CHECK(error_of(R"({"passes": [
    {"name": "h", "type": "Blend", "outputs": {"out": "x"}},
    {"name": "r", "type": "MSAAResolve", "inputs": {"src": "x"}, "outputs": {"dst": "hdr"}})" +
                   kTail) == "test.json:3:53: /passes/1/inputs/src: error E020 sample-mismatch: "
                             "slot 'src' of pass 'r' (MSAAResolve) "
                             "needs a multisampled resource, but 'x' has 1 sample");
    CHECK(error_of(R"({"resources": {"hdr_ms": {"format": "rgba16f", "samples": 4}},
  "passes": [
    {"name": "f", "type": "PBRForward", "outputs": {"color": "hdr_ms", "depth": "d"}},
    {"name": "r", "type": "MSAAResolve", "inputs": {"src": "hdr_ms"}, "outputs": {"dst": "hdr"}})" +
                   kTail) == "test.json:3:5: /passes/0: error E020 sample-mismatch: the "
                             "attachments of pass 'f' (PBRForward) differ in "
                             "samples: color x4, depth x1");
}

TEST_CASE("E021 an explicit description contradicts the slot") {
    CHECK(error_of(R"({"resources": {"shadow_map[]": {"size": [1024, 1024]}},
  "passes": [
    {"name": "s", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "shadow_map[]"},
     "params": {"resolution": 2048}},
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}})" +
                   kTail) ==
          "test.json:1:16: /resources/shadow_map[]: error E021 desc-conflict: resource "
          "'shadow_map[]' is described "
          "with size 1024x1024, but slot 'depth' of pass 's' (ShadowDepth) produces 2048x2048");
    // Two writers whose slots describe the resource differently.
    CHECK(error_of(R"({"passes": [
    {"name": "a", "type": "Blend", "outputs": {"out": "hdr"}},
    {"name": "b", "type": "Blend", "outputs": {"out": "hdr"}, "params": {"half": true}})" +
                   kTail) ==
          "test.json:3:48: /passes/1/outputs/out: error E021 desc-conflict: resource 'hdr' gets "
          "size 640x360 from slot "
          "'out' of pass 'b' (Blend), but 1280x720 from slot 'out' of pass 'a' (Blend)");
    // Samples are the file's choice where the slot takes any count.
    CHECK(compile_text(R"({"resources": {"hdr": {"samples": 2}}, "passes": [
    {"name": "a", "type": "Blend", "outputs": {"out": "hdr"}},
    {"name": "r", "type": "MSAAResolve", "inputs": {"src": "hdr"}, "outputs": {"dst": "out"}}], "output": "out"})")
              .graph.has_value());
}

TEST_CASE("E022 missing output, E023 unknown output") {
    CHECK(error_of(R"({"passes": [{"name": "h", "type": "Blend", "outputs": {"out": "hdr"}}]})") ==
          "test.json:1:1: error E022 missing-output: the pipeline has no \"output\" (add "
          "\"output\": \"<resource>\" "
          "naming the resource to present)");
    CHECK(
        error_of(
            R"({"passes": [{"name": "h", "type": "Blend", "outputs": {"out": "hdr"}}], "output": "hdrr"})") ==
        "test.json:1:73: /output: error E023 unknown-output: output 'hdrr' is not written by any "
        "pass (did you mean 'hdr'?)");
    CHECK(error_of(R"({"passes": [{"name": "s", "type": "ShadowDepth", "repeat": "shadow_lights",
  "outputs": {"depth": "m[]"}}], "output": "m[]"})") ==
          "test.json:2:34: /output: error E023 unknown-output: output 'm[]' names an array; the "
          "output is one resource");
}

TEST_CASE("E024 the output only written by a disabled pass") {
    CHECK(
        error_of(
            R"({"passes": [{"name": "h", "type": "Blend", "enabled": false, "outputs": {"out": "hdr"}}],
  "output": "hdr"})") == "test.json:2:3: /output: error E024 disabled-producer: output 'hdr' is "
                         "only written by the disabled pass 'h'");
}

TEST_CASE("E025 bad repeat") {
    CHECK(error_of(R"({"passes": [
    {"name": "s", "type": "ShadowDepth", "repeat": "shadow_light", "outputs": {"depth": "d[]"}},
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:2:42: /passes/0/repeat: error E025 bad-repeat: unknown "
                             "repeat 'shadow_light'; the host's sets are "
                             "\"shadow_lights\" (did you mean 'shadow_lights'?)");
}

TEST_CASE("E026 bad resources: no description, sizes, attachments") {
    CHECK(error_of(R"({"passes": [
    {"name": "o", "type": "Overlay", "outputs": {"dst": "hdr"}})" +
                   kTail) ==
          "test.json:2:50: /passes/0/outputs/dst: error E026 bad-resource: resource 'hdr' has no "
          "format: describe it "
          "under \"resources\" (slot 'dst' of pass 'o' (Overlay) does not describe it)");
    CHECK(
        error_of(R"({"resources": {"hdr": {"format": "rgba16f", "size": {"scale": 16}}}, "passes": [
    {"name": "o", "type": "Overlay", "outputs": {"dst": "hdr"}})" +
                     kTail,
                 options_with(0, {2000, 100})) ==
        "test.json:1:16: /resources/hdr: error E026 bad-resource: resource 'hdr' would be "
        "32000x1600, expected "
        "1..16384 pixels on each side");
    CHECK(error_of(R"({"resources": {"d": {"format": "depth32f", "size": [64, 64]}}, "passes": [
    {"name": "f", "type": "PBRForward", "outputs": {"color": "hdr", "depth": "d"}})" +
                   kTail) == "test.json:2:5: /passes/0: error E026 bad-resource: the attachments "
                             "of pass 'f' (PBRForward) differ in size: "
                             "color 1280x720, depth 64x64");
    const auto twice = errors_of(R"({"resources": {"x": {"format": "rgba8"}}, "passes": [
    {"name": "f", "type": "PBRForward", "outputs": {"color": "x", "depth": "x"}},
    {"name": "h", "type": "Blend", "inputs": {"a": "x"}, "outputs": {"out": "hdr"}})" +
                                 kTail);
    REQUIRE(twice.size() == 2);
    CHECK(twice[0] == "test.json:2:5: /passes/0: error E026 bad-resource: pass 'f' (PBRForward) "
                      "writes 'x' through "
                      "two slots, 'color' and 'depth'");
    CHECK(
        twice[1] ==
        "test.json:2:67: /passes/0/outputs/depth: error E019 wrong-kind: slot 'depth' of pass 'f' "
        "(PBRForward) takes a depth resource, but 'x' is rgba8 (colour)");
}

TEST_CASE("E027 a described resource no pass uses") {
    CHECK(error_of(R"({"resources": {"hdr_msx": {"format": "rgba16f"}}, "passes": [
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:1:16: /resources/hdr_msx: error E027 unknown-resource: "
                             "resource 'hdr_msx' is described but no pass "
                             "reads or writes it");
}

TEST_CASE("E028 limits: passes, instances, screen, errors") {
    PipelineDesc desc;
    desc.file = "big.json";
    desc.passes.resize(kMaxPasses + 1);
    auto r = compile(desc, test_registry(), options_with(0));
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].format() ==
          "big.json: /passes: error E028 limit: 10001 passes exceed the limit of 10000");

    CHECK(
        error_of(
            R"({"passes": [{"name": "h", "type": "Blend", "outputs": {"out": "hdr"}}], "output": "hdr"})",
            options_with(0, {0, 720})) ==
        "test.json: error E028 limit: screen size 0x720 is outside 1..16384");
    CHECK(
        error_of(
            R"({"passes": [{"name": "h", "type": "Blend", "outputs": {"out": "hdr"}}], "output": "hdr"})",
            options_with(5000)) ==
        "test.json: error E028 limit: repeat set \"shadow_lights\" has 5000 elements, more than "
        "the limit of 1024");
    std::string many = R"({"passes": [)";
    for (int i = 0; i < 11; ++i) {
        if (i) many += ",";
        many += R"({"name": "s)";
        many += std::to_string(i);
        many += R"(", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "m)";
        many += std::to_string(i);
        many += R"([]"}})";
    }
    many += R"(], "output": "m0[0]"})";
    CHECK(error_of(many, options_with(1000)) ==
          "test.json: error E028 limit: repeat expands the pipeline to 11000 pass instances, more "
          "than the limit of 10000");
    // Hundreds of errors stop at the cap, with a last line saying so.
    std::string bad = R"({"passes": [)";
    for (int i = 0; i < 300; ++i) {
        if (i) bad += ",";
        bad += R"({"name": "p)";
        bad += std::to_string(i);
        bad += R"(", "type": "Nope"})";
    }
    bad += R"(], "output": "x"})";
    const auto e = errors_of(bad);
    REQUIRE(e.size() == DiagnosticSink::kMaxDiagnostics + 1);
    CHECK(e.back() == "test.json: error E028 limit: too many errors; stopping after 100");
}

TEST_CASE("E029 array mismatch") {
    CHECK(error_of(R"({"passes": [
    {"name": "s", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "m[]"}},
    {"name": "f", "type": "PBRForward", "inputs": {"shadow_maps": "m"}, "outputs": {"color": "hdr"}})" +
                   kTail) == "test.json:3:52: /passes/1/inputs/shadow_maps: error E029 "
                             "array-mismatch: slot 'shadow_maps' of pass 'f' "
                             "(PBRForward) takes an array: write 'm[]'");
    CHECK(error_of(R"({"passes": [
    {"name": "s", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "m[]"}},
    {"name": "h", "type": "Blend", "inputs": {"a": "m[]"}, "outputs": {"out": "hdr"}})" +
                   kTail) == "test.json:3:47: /passes/1/inputs/a: error E029 array-mismatch: slot "
                             "'a' of pass 'h' (Blend) takes one "
                             "resource, not the array 'm[]'");
    CHECK(
        error_of(R"({"passes": [
    {"name": "s", "type": "ShadowDepth", "outputs": {"depth": "m[]"}},
    {"name": "h", "type": "Blend", "outputs": {"out": "hdr"}})" +
                 kTail) ==
        "test.json:2:54: /passes/0/outputs/depth: error E029 array-mismatch: pass 's' "
        "(ShadowDepth) writes the array "
        "'m[]' but has no \"repeat\" (an array gets one element per instance of a repeated pass)");
}

TEST_CASE("all errors of a file are reported together") {
    const auto e = errors_of(R"({"resources": {"unused": {"format": "rgba8"}},
  "passes": [
    {"name": "a", "type": "Blnd", "outputs": {"out": "x"}},
    {"name": "b", "type": "Blend", "inputs": {"q": "x"}, "outputs": {"out": "y"}, "params": {"weight": 7}},
    {"name": "b", "type": "Tonemap", "inputs": {"hdr": "zz"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})");
    REQUIRE(e.size() == 6);
    CHECK(e[0].find("E010 unknown-pass-type") != std::string::npos);
    CHECK(e[1].find("E012 unknown-slot") != std::string::npos);
    CHECK(e[2].find("E015 param-range") != std::string::npos);
    CHECK(e[3].find("E011 duplicate-pass-name") != std::string::npos);
    CHECK(e[4].find("E017 never-written: resource 'zz'") != std::string::npos);
    CHECK(e[5].find("E027 unknown-resource") != std::string::npos);
    // Reads of what a broken pass writes are not reported again (x from the unknown type).
    for (const auto& line : e)
        CHECK(line.find("'x'") == std::string::npos);
}

TEST_CASE("repeated passes report a problem once, not once per instance") {
    const auto e = errors_of(R"({"passes": [
    {"name": "s", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "m[]"}},
    {"name": "h", "type": "Blend", "inputs": {"a": "m[]"}, "outputs": {"out": "hdr"}},
    {"name": "t", "type": "Blend", "repeat": "shadow_lights", "inputs": {"a": "nope"}, "outputs": {"out": "hdr"}})" +
                                 kTail,
                             options_with(4));
    CHECK(e.size() == 2);
}

TEST_CASE("the catalogue: ids and names are unique; Diagnostic::format") {
    std::set<std::string> ids, names;
    for (const ErrorCode c : all_codes()) {
        CHECK(ids.insert(code_id(c)).second);
        CHECK(names.insert(code_name(c)).second);
        CHECK(std::string(code_summary(c)).size() > 10);
    }
    CHECK(std::string(code_id(ErrorCode::UnknownSlot)) == "E012");
    CHECK(std::string(code_name(ErrorCode::UnknownSlot)) == "unknown-slot");
    Diagnostic d;
    d.code = ErrorCode::UnknownSlot;
    d.file = "pipelines/x.json";
    d.pointer = "/passes/2/inputs/hdr";
    d.line = 12;
    d.column = 5;
    d.message = "m";
    d.hint = "did you mean 'hdr'?";
    CHECK(d.format() == "pipelines/x.json:12:5: /passes/2/inputs/hdr: error E012 unknown-slot: m "
                        "(did you mean 'hdr'?)");
    d.line = 0;
    d.hint.clear();
    CHECK(d.format() == "pipelines/x.json: /passes/2/inputs/hdr: error E012 unknown-slot: m");
    CHECK(format_all({d, d}) == d.format() + "\n" + d.format() + "\n");
}

TEST_CASE("closest_match: edit distance with a threshold") {
    CHECK(closest_match("hdrr", {"hdr", "ldr", "depth"}) == "hdr");
    CHECK(closest_match("HDR", {"hdr", "ldr"}) == "hdr");
    CHECK(closest_match("tonemapper", {"Tonemap", "Blend"}) == "Tonemap");
    CHECK(closest_match("xyz", {"hdr", "ldr"}).empty());
    CHECK(closest_match("", {"a"}).empty());
    CHECK(closest_match(std::string(10000, 'a'), {"a"}).empty());  // bounded work
    CHECK(closest_match("ab", {"ba", "ab"}) == "ab");
}
