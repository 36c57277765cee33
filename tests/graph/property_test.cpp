// Properties over random graphs (order respects every dependency; textures are shared only by
// resources whose lifetimes are disjoint), a 1000-pass pipeline, and hostile mutations of a
// valid file (no crash, no hang).
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <random>

#include "tests/graph/synthetic.h"
#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

namespace {

struct GenPass {
    std::string name, type;
    std::vector<std::pair<std::string, std::string>> inputs;  // slot, resource
    std::string output;                                       // "" for Readback
    std::string params;
};

std::string to_json_text(const std::vector<GenPass>& passes, const std::string& output) {
    std::string j = R"({"passes": [)";
    for (std::size_t i = 0; i < passes.size(); ++i) {
        const auto& p = passes[i];
        if (i) j += ",\n";
        j += R"({"name": ")" + p.name + R"(", "type": ")" + p.type + R"(", "inputs": {)";
        for (std::size_t k = 0; k < p.inputs.size(); ++k)
            j += (k ? ", \"" : "\"") + p.inputs[k].first + "\": \"" + p.inputs[k].second + "\"";
        j += "}";
        if (!p.output.empty())
            j += R"(, "outputs": {")" + std::string(p.type == "Overlay" ? "dst" : "out") +
                 R"(": ")" + p.output + "\"}";
        if (!p.params.empty()) j += ", \"params\": {" + p.params + "}";
        j += "}";
    }
    return j + "], \"output\": \"" + output + "\"}";
}

}  // namespace

TEST_CASE("property: random DAGs order every dependency and never share overlapping memory") {
    int compiled = 0, with_overlays = 0, shuffled = 0;
    for (unsigned seed = 1; seed <= 300; ++seed) {
        CAPTURE(seed);
        std::mt19937 rng(seed);
        const int n = 2 + int(rng() % 40);
        std::vector<GenPass> passes;
        std::vector<std::string> written;  // by Blends, in generation order
        bool overlays = false;
        const bool allow_overlays = seed % 2 == 0;
        for (int i = 0; i < n; ++i) {
            GenPass p;
            p.name = std::string("p").append(std::to_string(i));
            const int kind = int(rng() % 10);
            if (kind == 0 && !written.empty()) {
                p.type = "Readback";
                p.inputs.push_back({"src", written[rng() % written.size()]});
            } else if (kind == 1 && allow_overlays && !written.empty()) {
                p.type = "Overlay";
                p.output = written[rng() % written.size()];
                overlays = true;
            } else {
                p.type = "Blend";
                for (const char* slot : {"a", "b", "c"})
                    if (!written.empty() && rng() % 2)
                        p.inputs.push_back({slot, written[rng() % written.size()]});
                p.output = std::string("r").append(std::to_string(i));
                p.params = std::string("\"format\": \"") + (rng() % 2 ? "rgba16f" : "rgba8") +
                           "\", \"half\": " + (rng() % 3 == 0 ? "true" : "false");
                written.push_back(p.output);
            }
            passes.push_back(std::move(p));
        }
        if (written.empty()) continue;
        const std::string output = written[rng() % written.size()];
        // Without several writers the file order carries no meaning: shuffle it, and the
        // compiler must find the order from the data alone.
        const bool shuffle = !overlays && rng() % 2;
        if (shuffle) std::shuffle(passes.begin(), passes.end(), rng);
        with_overlays += overlays;
        shuffled += shuffle;
        const std::string json = to_json_text(passes, output);
        const Outcome out = compile_text(json, options_with(0));
        INFO(json);
        INFO(out.errors());
        REQUIRE(out.graph.has_value());
        ++compiled;
        const CompiledGraph& g = *out.graph;

        // The expected dependencies, from the file's rules, computed independently here:
        // a reader sees the last write before it in file order (or the last one if none).
        std::map<std::string, std::vector<int>> writers;  // resource -> file indices
        for (int i = 0; i < int(passes.size()); ++i)
            if (!passes[std::size_t(i)].output.empty())
                writers[passes[std::size_t(i)].output].push_back(i);
        std::vector<int> pos(passes.size(), -1);
        for (int k = 0; k < int(g.passes.size()); ++k)
            pos[std::size_t(g.passes[std::size_t(k)].file_index)] = k;
        for (int i = 0; i < int(passes.size()); ++i) {
            if (pos[std::size_t(i)] < 0) continue;
            for (const auto& [slot, r] : passes[std::size_t(i)].inputs) {
                const auto& w = writers.at(r);
                auto before = std::lower_bound(w.begin(), w.end(), i);
                const int seen = before == w.begin() ? w.back() : *(before - 1);
                CHECK(pos[std::size_t(seen)] >= 0);                   // what it reads was kept
                CHECK(pos[std::size_t(seen)] < pos[std::size_t(i)]);  // ... and runs first
                if (before != w.begin() && before != w.end() && pos[std::size_t(*before)] >= 0)
                    CHECK(pos[std::size_t(i)] < pos[std::size_t(*before)]);  // the next write waits
            }
        }
        // Writers of a resource run in file order.
        for (const auto& r : g.resources)
            for (std::size_t k = 1; k < r.writers.size(); ++k)
                CHECK(g.passes[std::size_t(r.writers[k - 1])].file_index <
                      g.passes[std::size_t(r.writers[k])].file_index);
        // Lifetimes cover every use; shared textures have disjoint lifetimes and equal
        // descriptions.
        for (int r = 0; r < int(g.resources.size()); ++r) {
            const auto& res = g.resources[std::size_t(r)];
            for (const int k : res.writers)
                CHECK((res.first <= k && k <= res.last));
            for (const int k : res.readers)
                CHECK((res.first <= k && k <= res.last));
            if (r == g.output) CHECK(res.last == int(g.passes.size()) - 1);
            REQUIRE(res.physical >= 0);
        }
        std::uint64_t bytes = 0;
        for (const auto& t : g.physical) {
            bytes += t.desc.bytes();
            for (std::size_t a = 0; a < t.resources.size(); ++a) {
                const auto& x = g.resources[std::size_t(t.resources[a])];
                CHECK(x.desc == t.desc);
                CHECK(x.physical == int(&t - g.physical.data()));
                for (std::size_t b = a + 1; b < t.resources.size(); ++b) {
                    const auto& y = g.resources[std::size_t(t.resources[b])];
                    CHECK((x.last < y.first || y.last < x.first));
                }
            }
        }
        CHECK(bytes == g.bytes_aliased);
        CHECK(g.bytes_aliased <= g.bytes_unaliased);
        // Every kept pass is needed: a side effect, or something it writes is read by a kept
        // pass after it, or it writes the output.
        for (int k = 0; k < int(g.passes.size()); ++k) {
            const auto& p = g.passes[std::size_t(k)];
            if (p.side_effect) continue;
            bool needed = false;
            for (const auto& b : p.outputs)
                for (const int r : b.resources) {
                    const auto& res = g.resources[std::size_t(r)];
                    needed = needed || r == g.output ||
                             std::any_of(res.readers.begin(), res.readers.end(),
                                         [&](int q) { return q > k; }) ||
                             std::any_of(res.writers.begin(), res.writers.end(),
                                         [&](int q) { return q > k; });
                }
            CHECK(needed);
        }
        // Deterministic.
        const Outcome again = compile_text(json, options_with(0));
        REQUIRE(again.graph.has_value());
        CHECK(plan_to_json(*again.graph) == plan_to_json(g));
    }
    CHECK(compiled > 250);
    CHECK(with_overlays > 50);
    CHECK(shuffled > 50);
}

TEST_CASE("a 1000-pass pipeline compiles") {
    const std::string json = synthetic_pipeline(1000);
    const Outcome out = compile_text(json, options_with(4));
    INFO(out.errors());
    REQUIRE(out.graph.has_value());
    const CompiledGraph& g = *out.graph;
    CHECK(g.passes.size() + g.culled.size() >= 990);
    CHECK(g.passes.size() > 700);
    CHECK(g.culled.size() > 50);  // dead branches and disabled passes
    CHECK(g.passes.front().name == "shadow[0]");
    CHECK(g.passes.back().name == "tonemap");
    CHECK(g.physical.size() < g.resources.size() / 4);  // the long chains alias heavily
    CHECK(g.bytes_aliased < g.bytes_unaliased / 4);
    for (const auto& t : g.physical)
        for (std::size_t a = 1; a < t.resources.size(); ++a) {
            const CompiledResource& prev = g.resources[std::size_t(t.resources[a - 1])];
            const CompiledResource& next = g.resources[std::size_t(t.resources[a])];
            // An array's elements are its layers (alive together); aliases never overlap.
            if (t.desc.array)
                CHECK(next.layer > prev.layer);
            else
                CHECK(prev.last < next.first);
        }
}

TEST_CASE("hostile input: mutations of a valid file never crash or hang") {
    std::mt19937 rng(12345);
    const std::string base = kExamplePipeline;
    const std::string alphabet = "{}[]\":,0123456789.-e \n\\tnulfasrx[]";
    int ok = 0, failed = 0;
    for (int i = 0; i < 3000; ++i) {
        std::string s = base;
        const int edits = 1 + int(rng() % 4);
        for (int e = 0; e < edits; ++e) {
            const std::size_t at = rng() % s.size();
            switch (rng() % 4) {
            case 0:
                s[at] = alphabet[rng() % alphabet.size()];
                break;
            case 1:
                s.erase(at, 1 + rng() % 8);
                break;
            case 2:
                s.insert(at, 1, alphabet[rng() % alphabet.size()]);
                break;
            case 3:
                s.insert(at, s.substr(rng() % s.size(), rng() % 40));
                break;
            }
            if (s.empty()) s.push_back('{');
        }
        const Outcome out = compile_text(s, options_with(int(rng() % 4)));
        (out.graph ? ok : failed)++;
        if (out.graph) {
            CHECK_FALSE(plan_to_text(*out.graph).empty());
            CHECK_FALSE(plan_to_dot(*out.graph).empty());
        } else {
            CHECK_FALSE(out.diagnostics.empty());
            for (const auto& d : out.diagnostics)
                CHECK_FALSE(d.message.empty());
        }
    }
    CHECK(ok > 0);
    CHECK(failed > 0);
}
