// Compiler phase 4: topological order (Kahn, ties broken by file order, so independent passes
// keep their order and the result is deterministic), cycle reports, culling.
#include <algorithm>
#include <functional>
#include <queue>

#include "graph/compile_state.h"

namespace facet::graph::detail {
namespace {

// Every node left after Kahn has a predecessor that is also left, so walking predecessors from
// one must come back to a node already on the walk: that loop is a cycle.
void report_cycles(CompileState& s, const std::vector<char>& left) {
    const int n = int(s.instances.size());
    std::vector<std::vector<int>> pred(static_cast<std::size_t>(n));
    for (int u = 0; u < n; ++u) {
        if (!left[std::size_t(u)]) continue;
        for (const Edge& e : s.succ_of(u))
            if (left[std::size_t(e.to)]) pred[std::size_t(e.to)].push_back(u);
    }
    for (auto& p : pred)
        std::sort(p.begin(), p.end());
    std::vector<char> done(std::size_t(n), 0);
    std::vector<int> on_walk(std::size_t(n), -1);
    std::vector<int> walk;
    for (int start = 0; start < n; ++start) {
        if (!left[std::size_t(start)] || done[std::size_t(start)]) continue;
        walk.clear();
        int u = start;
        while (on_walk[std::size_t(u)] < 0 && !done[std::size_t(u)]) {
            on_walk[std::size_t(u)] = int(walk.size());
            walk.push_back(u);
            u = pred[std::size_t(u)].front();
        }
        if (on_walk[std::size_t(u)] >= 0) {
            // walk[j..] with walk[i+1] -> walk[i]: forward order is the reverse.
            std::vector<int> cycle(walk.begin() + on_walk[std::size_t(u)], walk.end());
            std::reverse(cycle.begin(), cycle.end());
            std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
            std::string text;
            for (const int c : cycle)
                text += cat(s.instances[std::size_t(c)].name, " -> ");
            text += s.instances[std::size_t(cycle.front())].name;
            s.sink.add(Msg::Cycle, s.pass_loc(cycle.front()), {text},
                       "each pass in it needs something the next one writes");
        }
        for (const int w : walk) {
            done[std::size_t(w)] = 1;
            on_walk[std::size_t(w)] = -1;
        }
    }
}

}  // namespace

Vec<int> order_instances(CompileState& s, const Vec<char>* keep, bool report) {
    const int n = int(s.instances.size());
    auto in = [&](int u) { return !keep || (*keep)[std::size_t(u)]; };
    Vec<int> indeg(std::size_t(n), 0, s.arena);
    int count = 0;
    for (int u = 0; u < n; ++u) {
        if (!in(u)) continue;
        ++count;
        for (const Edge& e : s.succ_of(u))
            if (in(e.to)) ++indeg[std::size_t(e.to)];
    }
    std::priority_queue<int, Vec<int>, std::greater<int>> ready{std::greater<int>(),
                                                                Vec<int>(s.arena)};
    for (int u = 0; u < n; ++u)
        if (in(u) && indeg[std::size_t(u)] == 0) ready.push(u);
    Vec<int> order(s.arena);
    order.reserve(std::size_t(count));
    while (!ready.empty()) {
        const int u = ready.top();
        ready.pop();
        order.push_back(u);
        for (const Edge& e : s.succ_of(u))
            if (in(e.to) && --indeg[std::size_t(e.to)] == 0) ready.push(e.to);
    }
    if (report && int(order.size()) < count) {
        std::vector<char> left(std::size_t(n), 0);
        for (int u = 0; u < n; ++u)
            left[std::size_t(u)] = in(u) && indeg[std::size_t(u)] > 0;
        report_cycles(s, left);
    }
    return order;
}

Vec<char> cull(CompileState& s) {
    const int n = int(s.instances.size());
    Vec<char> keep(std::size_t(n), s.options.cull ? 0 : 1, s.arena);
    if (s.options.cull) {
        // Data predecessors, indexed by target.
        Vec<int> begin(std::size_t(n) + 1, 0, s.arena);
        for (const auto& e : s.edge_list)
            if (e.data) ++begin[std::size_t(e.to) + 1];
        for (int u = 0; u < n; ++u)
            begin[std::size_t(u) + 1] += begin[std::size_t(u)];
        Vec<int> needs(std::size_t(begin.back()), s.arena);
        Vec<int> fill(begin.begin(), begin.end() - 1, s.arena);
        for (const auto& e : s.edge_list)
            if (e.data) needs[std::size_t(fill[std::size_t(e.to)]++)] = e.from;
        Vec<int> stack(s.arena);
        auto mark = [&](int u) {
            if (!keep[std::size_t(u)]) {
                keep[std::size_t(u)] = 1;
                stack.push_back(u);
            }
        };
        if (s.output_version >= 0) {
            const int w = s.versions[std::size_t(s.output_version)].last_writer;
            if (w >= 0) mark(w);
        }
        for (int u = 0; u < n; ++u)
            if (s.instances[std::size_t(u)].side_effect) mark(u);
        // A kept pass reading "x.prev" needs x written this frame (for the next one): the last
        // writer of a history resource is kept while its previous frame is read.
        auto history_roots = [&] {
            for (const Logical& l : s.logicals) {
                if (l.history_of < 0) continue;
                const auto reads = s.accesses_of(l);
                if (std::none_of(reads.begin(), reads.end(),
                                 [&](const Access& a) { return keep[std::size_t(a.inst)] != 0; }))
                    continue;
                const Logical& src = s.logicals[std::size_t(l.history_of)];
                if (src.version_count == 0) continue;
                const int w =
                    s.versions[std::size_t(src.first_version + src.version_count - 1)].last_writer;
                if (w >= 0) mark(w);
            }
        };
        do {
            while (!stack.empty()) {
                const int u = stack.back();
                stack.pop_back();
                for (int k = begin[std::size_t(u)]; k < begin[std::size_t(u) + 1]; ++k)
                    mark(needs[std::size_t(k)]);
            }
            history_roots();
        } while (!stack.empty());
    }
    // The culled list in file order: disabled passes (listed by expand) and culled instances
    // (here), both already in file order, merged.
    std::vector<CulledPass> culled;
    culled.reserve(s.culled.size() + std::size_t(n));
    std::size_t next_listed = 0;
    auto flush_listed = [&](int up_to_file_index) {
        while (next_listed < s.culled.size() &&
               s.culled[next_listed].file_index <= up_to_file_index)
            culled.push_back(std::move(s.culled[next_listed++]));
    };
    for (int u = 0; u < n; ++u) {
        if (keep[std::size_t(u)]) continue;
        flush_listed(s.instances[std::size_t(u)].desc);
        const Instance& inst = s.instances[std::size_t(u)];
        std::vector<std::string> written;
        CulledPass c;
        for (const Bind& b : inst.outputs)
            for (const int v : s.versions_of(b))
                if (v >= 0) written.push_back(s.versions[std::size_t(v)].name);
        for (const Bind& b : inst.inputs)
            for (const int v : s.versions_of(b))
                if (v >= 0) c.reads.push_back(s.versions[std::size_t(v)].name);
        c.writes = written;
        c.name = inst.name;
        c.type_name = inst.type->name;
        c.file_index = inst.desc;
        c.reason = written.empty() ? std::string("writes nothing and is not a side effect")
                                   : cat("nothing it writes (", join_names(written),
                                         ") reaches the output '", s.desc.output, "'");
        culled.push_back(std::move(c));
    }
    flush_listed(int(s.desc.passes.size()));
    s.culled = std::move(culled);
    return keep;
}

}  // namespace facet::graph::detail
