// History of a buffer: a buffer a pass writes, declared "history", is readable next frame as
// "x.prev"; the plan holds both buffers (bytes_buffers, both physicals marked history,
// persistent, never aliased). A buffer history nobody writes is still E033, and so is history
// of a file's "bytes" buffer nobody writes.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

std::string counter(const std::string& resource, bool writer_enabled = true) {
    return R"({
  "resources": {"counter": )" +
           resource + R"(},
  "passes": [
    {"name": "count", "type": "Record", "enabled": )" +
           std::string(writer_enabled ? "true" : "false") + R"(, "params": {"bytes": 48},
     "outputs": {"rec": "counter"}},
    {"name": "use", "type": "UseRecord", "inputs": {"rec": "counter.prev"},
     "outputs": {"out": "ldr"}}
  ],
  "output": "ldr"
})";
}

}  // namespace

TEST_CASE("buffer history: x.prev is a second buffer of x's size, both in the plan") {
    for (const char* decl : {R"({"history": true})", R"({"history": true, "bytes": 48})"}) {
        CAPTURE(decl);
        const CompiledGraph g = compile_ok(counter(decl));
        const CompiledResource& cur = res(g, "counter");
        const CompiledResource& prev = res(g, "counter.prev");
        CHECK(cur.desc.buffer);
        CHECK(prev.desc == cur.desc);
        CHECK(prev.previous);
        CHECK(prev.history == g.find_resource("counter"));
        CHECK(cur.history == g.find_resource("counter.prev"));
        REQUIRE(cur.physical >= 0);
        REQUIRE(prev.physical >= 0);
        CHECK(cur.physical != prev.physical);
        for (const int p : {cur.physical, prev.physical}) {
            CHECK(g.physical[std::size_t(p)].desc.buffer);
            CHECK(g.physical[std::size_t(p)].persistent);
            CHECK(g.physical[std::size_t(p)].history);
        }
        CHECK(g.bytes_buffers == 2 * 48);
        CHECK(g.bytes_history == 0);  // textures only: the buffers are in bytes_buffers
        const auto j = nlohmann::json::parse(plan_to_json(g));
        CHECK(j["memory"]["bytes_buffers"] == 96);
        CHECK(plan_to_text(g).find("2 buffers 96 bytes") != std::string::npos);
    }
}

TEST_CASE("buffer history nobody writes is E033") {
    const Outcome out = compile_text(counter(R"({"history": true, "bytes": 48})", false));
    CHECK_FALSE(out.graph.has_value());
    INFO(out.errors());
    bool found = false;
    for (const auto& d : out.diagnostics)
        if (d.format().find("/resources/counter/history: error E033 bad-history: resource "
                            "'counter' is declared \"history\" but no enabled pass writes it") !=
            std::string::npos)
            found = true;
    CHECK(found);
}
