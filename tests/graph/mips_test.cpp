// Mip levels as sub-resources: "mips" in descriptions, "x.mip[k]" / "x.mip[a..b]" references,
// one version chain per level (a downsample chain orders itself), one texture per chain (aliased
// as a whole), the exports, and the errors for bad levels.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

// base writes level 0 of a half-screen full chain (Pyramid declares it), three Downsample passes
// each read level k-1 and write level k, and the tonemap reads levels 0..3. The file lists the
// chain backwards: the order comes from the levels, not from the file.
const char* kChain = R"({
  "pipeline": "chain",
  "passes": [
    {"name": "d3", "type": "Downsample", "inputs": {"src": "bloom.mip[2]"}, "outputs": {"dst": "bloom.mip[3]"}},
    {"name": "d2", "type": "Downsample", "inputs": {"src": "bloom.mip[1]"}, "outputs": {"dst": "bloom.mip[2]"}},
    {"name": "d1", "type": "Downsample", "inputs": {"src": "bloom.mip[0]"}, "outputs": {"dst": "bloom.mip[1]"}},
    {"name": "base", "type": "Pyramid", "outputs": {"dst": "bloom.mip[0]"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "bloom.mip[0..3]"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})";

// Every diagnostic, one a line.
std::string all_errors(const std::string& json) {
    const Outcome out = compile_text(json);
    CHECK_FALSE(out.graph.has_value());
    return out.errors();
}

std::string first_error(const std::string& json) {
    const Outcome out = compile_text(json);
    CHECK_FALSE(out.graph.has_value());
    REQUIRE_FALSE(out.diagnostics.empty());
    return out.diagnostics.front().format();
}

// A chain of `mips` levels of [256, 256] described in the file, written level by level.
std::string explicit_chain(const std::string& mips, const std::string& reader_levels,
                           const std::string& extra_pass = "") {
    return R"({
  "resources": {"pyr": {"format": "rgba16f", "size": [256, 256], "mips": )" +
           mips + R"(}},
  "passes": [
    {"name": "base", "type": "Overlay", "outputs": {"dst": "pyr.mip[0]"}},
    {"name": "d1", "type": "Downsample", "inputs": {"src": "pyr.mip[0]"}, "outputs": {"dst": "pyr.mip[1]"}},
    {"name": "d2", "type": "Downsample", "inputs": {"src": "pyr.mip[1]"}, "outputs": {"dst": "pyr.mip[2]"}},)" +
           extra_pass + R"(
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": ")" +
           reader_levels + R"("}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})";
}

}  // namespace

TEST_CASE("a downsample chain: each level is its own resource, ordered by the levels") {
    const CompiledGraph g = compile_ok(kChain);
    CHECK(pass_order(g) == std::vector<std::string>{"base", "d1", "d2", "d3", "tonemap"});
    // Half of 1280x720, every level down to 1x1: 10 levels; the passes use 4 of them.
    const int phys = res(g, "bloom.mip[0]").physical;
    REQUIRE(phys >= 0);
    const PhysicalTexture& t = g.physical[std::size_t(phys)];
    CHECK(t.desc.width == 640);
    CHECK(t.desc.height == 360);
    CHECK(t.desc.mips == 10);
    const int sizes[4][2] = {{640, 360}, {320, 180}, {160, 90}, {80, 45}};
    for (int k = 0; k < 4; ++k) {
        const CompiledResource& r = res(g, "bloom.mip[" + std::to_string(k) + "]");
        CHECK(r.level == k);
        CHECK(r.physical == phys);
        CHECK(r.desc.width == sizes[k][0]);
        CHECK(r.desc.height == sizes[k][1]);
        CHECK(r.desc.mips == 1);
        CHECK(r.writers.size() == 1);
    }
    CHECK(res(g, "bloom.mip[3]").readers == std::vector<int>{g.find_pass("tonemap")});
    CHECK(res(g, "bloom.mip[1]").readers ==
          std::vector<int>{g.find_pass("d2"), g.find_pass("tonemap")});
    CHECK(g.find_resource("bloom.mip[4]") == -1);
    // The tonemap's one slot binds the four levels, in order.
    const auto& in = pass(g, "tonemap").inputs.front();
    CHECK(in.resources ==
          std::vector<int>{g.find_resource("bloom.mip[0]"), g.find_resource("bloom.mip[1]"),
                           g.find_resource("bloom.mip[2]"), g.find_resource("bloom.mip[3]")});
    // The memory plan counts the whole chain once: 640x360 .. 1x1 of rgba16f.
    std::uint64_t texels = 0;
    for (int k = 0; k < 10; ++k)
        texels += std::uint64_t(std::max(1, 640 >> k)) * std::uint64_t(std::max(1, 360 >> k));
    CHECK(t.desc.bytes() == texels * 8);
    CHECK(g.bytes_unaliased == texels * 8 + 1280ull * 720 * 4);
}

TEST_CASE("mips in the file: a count or \"full\"; the exports show levels and mips") {
    const CompiledGraph g = compile_ok(explicit_chain("5", "pyr.mip[0..2]"));
    const PhysicalTexture& t = g.physical[std::size_t(res(g, "pyr.mip[2]").physical)];
    CHECK(t.desc.mips == 5);
    CHECK(describe(t.desc) == "256x256 rgba16f 5 mips");
    CHECK(describe(res(g, "pyr.mip[2]").desc) == "64x64 rgba16f");
    const std::string text = plan_to_text(g);
    CHECK(text.find("pyr.mip[2]") != std::string::npos);
    CHECK(text.find("mip 2/5") != std::string::npos);
    CHECK(plan_to_dot(g).find("mip 1/5") != std::string::npos);
    const auto j = nlohmann::json::parse(plan_to_json(g));
    bool level_seen = false, mips_seen = false;
    for (const auto& r : j["resources"])
        if (r["name"] == "pyr.mip[1]") level_seen = r["level"] == 1 && r["width"] == 128;
    for (const auto& p : j["physical"])
        if (p.contains("mips")) mips_seen = p["mips"] == 5;
    CHECK(level_seen);
    CHECK(mips_seen);

    const CompiledGraph full = compile_ok(explicit_chain("\"full\"", "pyr.mip[0..2]"));
    CHECK(full.physical[std::size_t(res(full, "pyr.mip[0]").physical)].desc.mips == 9);
}

TEST_CASE("a reference without levels names the whole chain; every level must be written") {
    // Reading "pyr" reads levels 0..2 of a 3-level chain.
    const CompiledGraph g = compile_ok(explicit_chain("3", "pyr"));
    CHECK(pass(g, "tonemap").inputs.front().resources.size() == 3);
    // With 4 levels, level 3 has no writer.
    const std::string e = first_error(explicit_chain("4", "pyr"));
    CHECK(e.find("error E017 never-written: resource 'pyr.mip[3]' is read by pass 'tonemap'") !=
          std::string::npos);
    CHECK(e.find("no pass writes level 3 of 'pyr'") != std::string::npos);
}

TEST_CASE("a chain as the output presents its level 0; find_resource of a chain gives level 0") {
    const CompiledGraph g = compile_ok(R"({
  "resources": {"pyr": {"format": "rgba8", "size": "screen", "mips": 2}},
  "passes": [
    {"name": "base", "type": "Overlay", "outputs": {"dst": "pyr.mip[0]"}},
    {"name": "d1", "type": "Downsample", "inputs": {"src": "pyr.mip[0]"}, "outputs": {"dst": "pyr.mip[1]"}}
  ],
  "output": "pyr"
})");
    CHECK(g.output == g.find_resource("pyr.mip[0]"));
    CHECK(g.find_resource("pyr") == g.find_resource("pyr.mip[0]"));
    // d1 writes only a level nothing reads: culled.
    CHECK(pass_order(g) == std::vector<std::string>{"base"});
}

TEST_CASE("mip chains with disjoint lifetimes share one texture") {
    const CompiledGraph g = compile_ok(R"({
  "resources": {"a": {"format": "rgba16f", "size": [64, 64], "mips": 3},
                "b": {"format": "rgba16f", "size": [64, 64], "mips": 3}},
  "passes": [
    {"name": "a0", "type": "Overlay", "outputs": {"dst": "a.mip[0]"}},
    {"name": "a1", "type": "Downsample", "inputs": {"src": "a.mip[0]"}, "outputs": {"dst": "a.mip[1..2]"}},
    {"name": "t1", "type": "Blend", "inputs": {"a": "a"}, "outputs": {"out": "x"}},
    {"name": "b0", "type": "Overlay", "inputs": {"src": "x"}, "outputs": {"dst": "b.mip[0]"}},
    {"name": "b1", "type": "Downsample", "inputs": {"src": "b.mip[0]"}, "outputs": {"dst": "b.mip[1..2]"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "b"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})");
    CHECK(res(g, "a.mip[0]").physical == res(g, "b.mip[2]").physical);
    const std::uint64_t chain = g.physical[std::size_t(res(g, "a.mip[0]").physical)].desc.bytes();
    CHECK(chain == (64 * 64 + 32 * 32 + 16 * 16) * 8);
    // b's chain takes a's texture; x and ldr (rgba8, screen) share one too.
    CHECK(g.bytes_unaliased - g.bytes_aliased == chain + 1280ull * 720 * 4);
    // A range output writes every level of it.
    CHECK(pass(g, "a1").outputs.front().resources.size() == 2);
}

TEST_CASE("levels of a persistent chain live in one persistent texture") {
    const CompiledGraph g = compile_ok(R"({
  "resources": {"p": {"format": "rgba16f", "size": [32, 32], "mips": 2, "persistent": true}},
  "passes": [
    {"name": "p0", "type": "Overlay", "outputs": {"dst": "p.mip[0]"}},
    {"name": "p1", "type": "Downsample", "inputs": {"src": "p.mip[0]"}, "outputs": {"dst": "p.mip[1]"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "p.mip[1]"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})");
    const PhysicalTexture& t = g.physical[std::size_t(res(g, "p.mip[1]").physical)];
    CHECK(t.persistent);
    CHECK(t.resources.size() == 2);
    CHECK(g.bytes_persistent == (32 * 32 + 16 * 16) * 8);
}

TEST_CASE("level errors: range, syntax, mips, feedback, arrays, multisampling") {
    // A level past the chain, with the place of the reference.
    CHECK(first_error(explicit_chain("3", "pyr.mip[1..4]")) ==
          "test.json:7:55: /passes/3/inputs/hdr: error E032 bad-level: 'pyr.mip[1..4]' names "
          "levels 1..4 of 'pyr', which has levels 0..2");
    // Levels of a resource without mips.
    const std::string one = first_error(R"({"passes": [
    {"name": "b", "type": "Blend", "outputs": {"out": "x"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "x.mip[1]"}, "outputs": {"ldr": "ldr"}}
  ], "output": "ldr"})");
    CHECK(one.find("E032 bad-level: 'x.mip[1]' names levels 1 of 'x', which has levels 0..0 "
                   "(describe it with \"mips\")") != std::string::npos);
    // Level 0 of a resource without mips is the resource itself.
    compile_ok(R"({"passes": [
    {"name": "b", "type": "Blend", "outputs": {"out": "x.mip[0]"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "x"}, "outputs": {"ldr": "ldr"}}
  ], "output": "ldr"})");
    // Syntax.
    for (const char* bad :
         {"pyr.mip[2..1]", "pyr.mip[]", "pyr.mip[x]", "pyr.mip[15]", "pyr.mip[1"}) {
        const std::string e = first_error(explicit_chain("3", bad));
        INFO(e);
        CHECK(e.find("/passes/3/inputs/hdr: error E032 bad-level: bad mip level reference '" +
                     std::string(bad) + "'") != std::string::npos);
    }
    // "mips" values.
    CHECK(first_error(explicit_chain("16", "pyr"))
              .find("/resources/pyr/mips: error E026 bad-resource: mips must be 1..15 or \"full\", "
                    "not 16") != std::string::npos);
    CHECK(first_error(explicit_chain("\"ful\"", "pyr"))
              .find("mips must be 1..15 or \"full\", not \"ful\" (did you mean 'full'?)") !=
          std::string::npos);
    CHECK(all_errors(explicit_chain("12", "pyr"))
              .find("E026 bad-resource: resource 'pyr' has 12 mips, but its full chain at 256x256 "
                    "has 9 "
                    "(use \"mips\": \"full\" or at most 9)") != std::string::npos);
    // A pass reading and writing one level.
    const std::string fb = first_error(explicit_chain("3", "pyr.mip[0..2]",
                                                      R"(
    {"name": "again", "type": "Downsample", "inputs": {"src": "pyr.mip[2]"}, "outputs": {"dst": "pyr.mip[2]"}},)"));
    CHECK(fb.find("/passes/3/inputs/src: error E032 bad-level: pass 'again' (Downsample) reads and "
                  "writes level 2 of 'pyr'") != std::string::npos);
    // Arrays have one level.
    CHECK(first_error(R"({"passes": [
    {"name": "s", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "m[]"}},
    {"name": "f", "type": "PBRForward", "inputs": {"shadow_maps": "m[].mip[0]"}, "outputs": {"color": "hdr"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hdr"}, "outputs": {"ldr": "ldr"}}
  ], "output": "ldr"})")
              .find("E032 bad-level: 'm[]' names mip levels of an array") != std::string::npos);
    // Multisampled textures have one level.
    CHECK(first_error(R"({"resources": {"ms": {"format": "rgba16f", "samples": 4, "mips": 2}},
  "passes": [
    {"name": "f", "type": "PBRForward", "outputs": {"color": "ms.mip[0]"}},
    {"name": "resolve", "type": "MSAAResolve", "inputs": {"src": "ms.mip[0]"}, "outputs": {"dst": "hdr"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hdr"}, "outputs": {"ldr": "ldr"}}
  ], "output": "ldr"})")
              .find("resource 'ms' has 4 samples and 2 mips") != std::string::npos);
}

TEST_CASE("level references and mips survive the JSON round trip") {
    std::vector<Diagnostic> d;
    const auto desc = parse_pipeline(explicit_chain("\"full\"", "pyr.mip[1..2]"), "t.json", d);
    REQUIRE(desc.has_value());
    const std::string text = to_json_text(*desc);
    CHECK(text.find("\"mips\": \"full\"") != std::string::npos);
    CHECK(text.find("\"pyr.mip[1..2]\"") != std::string::npos);
    CHECK(text.find("\"pyr.mip[0]\"") != std::string::npos);
    const auto again = parse_pipeline(text, "t.json", d);
    REQUIRE(again.has_value());
    CHECK(to_json_text(*again) == text);
}
