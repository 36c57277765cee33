// History resources: "history": true in "resources" keeps a resource's end-of-frame value for
// the next frame, read as "x.prev". Two textures (never aliased), their memory in the report and
// the exports, the culling rule (the writer of a history stays while its previous frame is
// read) and the E033 errors.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

// A temporal filter's shape: forward renders hdr, "resolve" mixes it with last frame's result
// (taa.prev) into taa, which the tonemap reads.
std::string temporal(const std::string& resources, const std::string& prev_ref = "taa.prev",
                     const std::string& resolve_out = "taa") {
    return R"({
  "resources": {)" +
           resources + R"(},
  "passes": [
    {"name": "forward", "type": "PBRForward", "outputs": {"color": "hdr", "depth": "depth"}},
    {"name": "resolve", "type": "Blend", "inputs": {"a": "hdr", "b": ")" +
           prev_ref + R"("}, "outputs": {"out": ")" + resolve_out + R"("},
     "params": {"format": "rgba16f"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "taa"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})";
}

std::string first_error(const std::string& json) {
    const Outcome out = compile_text(json);
    CHECK_FALSE(out.graph.has_value());
    REQUIRE_FALSE(out.diagnostics.empty());
    INFO(out.errors());
    return out.diagnostics.front().format();
}

}  // namespace

TEST_CASE("history: x.prev is a second texture holding last frame's x, never aliased") {
    const CompiledGraph g = compile_ok(temporal(R"("taa": {"history": true})"));
    CHECK(pass_order(g) == std::vector<std::string>{"forward", "resolve", "tonemap"});
    const int cur = g.find_resource("taa"), prev = g.find_resource("taa.prev");
    REQUIRE(cur >= 0);
    REQUIRE(prev >= 0);
    const CompiledResource& c = g.resources[std::size_t(cur)];
    const CompiledResource& p = g.resources[std::size_t(prev)];
    CHECK(p.previous);
    CHECK_FALSE(c.previous);
    CHECK(p.history == cur);
    CHECK(c.history == prev);
    CHECK(c.persistent);
    CHECK(p.persistent);
    CHECK(p.desc == c.desc);
    CHECK(p.desc.format == Format::RGBA16F);
    CHECK(p.writers.empty());
    CHECK(p.readers == std::vector<int>{1});
    REQUIRE(c.physical >= 0);
    REQUIRE(p.physical >= 0);
    CHECK(c.physical != p.physical);
    for (const int phys : {c.physical, p.physical}) {
        const PhysicalTexture& t = g.physical[std::size_t(phys)];
        CHECK(t.history);
        CHECK(t.persistent);
        CHECK(t.resources.size() == 1);  // nothing shares a history texture
    }
    const std::uint64_t one = 1280ull * 720 * 8;
    CHECK(g.bytes_history == 2 * one);
    CHECK(g.bytes_persistent == 2 * one);
    // The resolve reads the previous frame through its "b" slot, not a fallback.
    const SlotBinding* b = pass(g, "resolve").input("b");
    REQUIRE(b != nullptr);
    CHECK_FALSE(b->fallback);
    CHECK(b->resources == std::vector<int>{prev});
}

TEST_CASE("history: the exports show both textures, the next-frame copy and the bytes") {
    const CompiledGraph g = compile_ok(temporal(R"("taa": {"history": true})"));
    const std::string text = plan_to_text(g);
    CHECK(text.find("(history: previous frame)") != std::string::npos);
    CHECK(text.find("(history)") != std::string::npos);
    CHECK(text.find("of which history 14745600 bytes") != std::string::npos);
    const std::string dot = plan_to_dot(g);
    CHECK(dot.find(R"("r:taa" -> "r:taa.prev" [style=dashed)") != std::string::npos);
    const auto j = nlohmann::json::parse(plan_to_json(g));
    CHECK(j["memory"]["bytes_history"] == 14745600);
    bool found = false;
    for (const auto& r : j["resources"])
        if (r["name"] == "taa.prev") {
            found = true;
            CHECK(r["history"] == "taa");
            CHECK(r["previous"] == true);
        }
    CHECK(found);
    int history_textures = 0;
    for (const auto& t : j["physical"])
        history_textures += t.value("history", false) ? 1 : 0;
    CHECK(history_textures == 2);
}

TEST_CASE("history: the writer is kept while its previous frame is read, even if nothing else "
          "reads it") {
    // "accumulate" writes acc, which only the next frame reads (as acc.prev, in "show").
    const CompiledGraph g = compile_ok(R"({
  "resources": {"acc": {"history": true}},
  "passes": [
    {"name": "forward", "type": "PBRForward", "outputs": {"color": "hdr"}},
    {"name": "accumulate", "type": "Blend", "inputs": {"a": "hdr", "b": "acc.prev"}, "outputs": {"out": "acc"}},
    {"name": "show", "type": "Blend", "inputs": {"a": "acc.prev"}, "outputs": {"out": "shown"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "shown"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})");
    CHECK(g.find_pass("accumulate") >= 0);
    CHECK(g.find_pass("forward") >= 0);
    CHECK(res(g, "acc.prev").history == g.find_resource("acc"));
}

TEST_CASE("history: a history nobody reads as .prev costs its own texture only") {
    const CompiledGraph g = compile_ok(temporal(R"("taa": {"history": true})", "hdr"));
    CHECK(g.find_resource("taa.prev") < 0);
    CHECK(res(g, "taa").history == -1);
    CHECK(res(g, "taa").persistent);
}

TEST_CASE("history: errors with the JSON pointer (E033)") {
    // A history resource nobody writes.
    CHECK(first_error(R"({
  "resources": {"nothing": {"history": true, "format": "rgba8"}},
  "passes": [
    {"name": "forward", "type": "PBRForward", "outputs": {"color": "hdr"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hdr"}, "outputs": {"ldr": "ldr"}}
  ],
  "output": "ldr"
})") == "test.json:2:17: /resources/nothing/history: error E033 bad-history: resource 'nothing' "
        "is declared \"history\" but no enabled pass writes it");
    // Reading .prev of a resource that is not a history.
    CHECK(first_error(temporal(R"("taa": {"format": "rgba16f"})")) ==
          "test.json:5:65: /passes/1/inputs/b: error E033 bad-history: pass 'resolve' (Blend) "
          "reads 'taa.prev', but 'taa' is not declared \"history\": true (declare it: "
          "\"resources\": {\"taa\": {\"history\": true}})");
    // Writing a previous frame.
    CHECK(first_error(temporal(R"("taa": {"history": true})", "hdr", "taa.prev"))
              .find("/passes/1/outputs/out: error E033 bad-history: pass 'resolve' (Blend) writes "
                    "'taa.prev': the previous frame is read-only (write 'taa')") !=
          std::string::npos);
    // A multisampled history.
    CHECK(first_error(temporal(R"("taa": {"history": true, "samples": 4})"))
              .find("/resources/taa/history: error E033 bad-history: history resource 'taa' has 4 "
                    "samples; history is single-sampled (resolve first)") != std::string::npos);
    // A history with mip levels.
    CHECK(
        first_error(temporal(R"("taa": {"history": true, "mips": 3})"))
            .find(
                "/resources/taa/history: error E033 bad-history: history resource 'taa' cannot be "
                "a mip chain (3 levels)") != std::string::npos);
    // An imported history.
    CHECK(compile_text(temporal(R"("taa": {"history": true, "imported": true})"))
              .errors()
              .find("/resources/taa/history: error E033 bad-history: history resource 'taa' "
                    "cannot be imported") != std::string::npos);
    // The previous frame of some levels.
    CHECK(first_error(temporal(R"("taa": {"history": true})", "taa.mip[1].prev"))
              .find("error E033 bad-history: 'taa.prev' reads the previous frame of mip levels of "
                    "'taa'") != std::string::npos);
}

TEST_CASE("history: the file round-trips with \"history\" and \".prev\"") {
    std::vector<Diagnostic> d;
    const auto desc = parse_pipeline(temporal(R"("taa": {"history": true})"), "t.json", d);
    REQUIRE(desc);
    CHECK(d.empty());
    REQUIRE(desc->resources.size() == 1);
    CHECK(desc->resources[0].history);
    CHECK(desc->passes[1].inputs.at("b").previous);
    CHECK(desc->passes[1].inputs.at("b").resource == "taa");
    const std::string text = to_json_text(*desc);
    CHECK(text.find("\"history\": true") != std::string::npos);
    CHECK(text.find("\"taa.prev\"") != std::string::npos);
    std::vector<Diagnostic> d2;
    const auto again = parse_pipeline(text, "t.json", d2);
    REQUIRE(again);
    CHECK(to_json_text(*again) == text);
}
