#pragma once
// doctest helpers for the compiler tests: compile JSON text against the test registry.
#include <optional>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "tests/graph/test_registry.h"

namespace facet::graph::test {

inline CompileOptions options_with(int lights, Extent screen = {1280, 720}) {
    CompileOptions o;
    o.with_set("shadow_lights", lights);
    o.screen = screen;
    return o;
}

struct Outcome {
    std::vector<Diagnostic> diagnostics;
    std::optional<CompiledGraph> graph;
    std::string errors() const { return format_all(diagnostics); }
};

// Parses and compiles; diagnostics of both steps end up in one list.
inline Outcome compile_text(const std::string& json, const CompileOptions& o = options_with(2),
                            const std::string& file = "test.json") {
    Outcome out;
    auto desc = parse_pipeline(json, file, out.diagnostics);
    if (!desc) return out;
    auto r = compile(*desc, test_registry(), o);
    out.graph = std::move(r.graph);
    for (auto& d : r.diagnostics)
        out.diagnostics.push_back(std::move(d));
    return out;
}

// Compiles and REQUIREs success.
inline CompiledGraph compile_ok(const std::string& json,
                                const CompileOptions& o = options_with(2)) {
    Outcome out = compile_text(json, o);
    INFO(out.errors());
    REQUIRE(out.graph.has_value());
    return std::move(*out.graph);
}

inline std::vector<std::string> pass_order(const CompiledGraph& g) {
    std::vector<std::string> n;
    for (const auto& p : g.passes)
        n.push_back(p.name);
    return n;
}

inline const CompiledResource& res(const CompiledGraph& g, const std::string& name) {
    const int i = g.find_resource(name);
    REQUIRE_MESSAGE(i >= 0, "no resource " << name);
    return g.resources[std::size_t(i)];
}

inline const CompiledPass& pass(const CompiledGraph& g, const std::string& name) {
    const int i = g.find_pass(name);
    REQUIRE_MESSAGE(i >= 0, "no pass " << name);
    return g.passes[std::size_t(i)];
}

}  // namespace facet::graph::test
