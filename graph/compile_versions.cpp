// Compiler phase 2: resource versions and dependency edges.
//
// The writers of a resource run in file order; a reader sees the last write before it in file
// order (a reader that precedes every writer sees the final one, so a file listed "backwards"
// still works). Edges: writer → reader (data), reader → next writer (write-after-read),
// writer → next writer (data when the next one preserves the contents, else ordering only).
// A pass that reads and writes the same resource gets a new version ("ldr@2", a separate
// texture): sampling and rendering into one texture would be a feedback loop. An imported
// resource starts with contents of its own: reads before any write see those.
#include <algorithm>

#include "graph/compile_state.h"

namespace facet::graph::detail {
namespace {

int new_version(CompileState& s, int logical) {
    Logical& l = s.logicals[std::size_t(logical)];
    Version v;
    v.logical = logical;
    v.segment = l.version_count;
    v.name = v.segment == 0 ? l.name : cat(l.name, "@", std::to_string(v.segment + 1));
    if (l.version_count++ == 0) l.first_version = int(s.versions.size());
    s.versions.push_back(std::move(v));
    return int(s.versions.size()) - 1;
}

void add_edge(CompileState& s, int from, int to, bool data) {
    if (from != to) s.edge_list.push_back({from, to, data});
}

void index_edges(CompileState& s) {
    const std::size_t n = s.instances.size();
    s.succ_begin.assign(n + 1, 0);
    for (const auto& e : s.edge_list)
        ++s.succ_begin[std::size_t(e.from) + 1];
    for (std::size_t i = 0; i < n; ++i)
        s.succ_begin[i + 1] += s.succ_begin[i];
    s.succ.resize(s.edge_list.size());
    Vec<int> fill(s.succ_begin.begin(), s.succ_begin.end() - 1, s.arena);
    for (const auto& e : s.edge_list)
        s.succ[std::size_t(fill[std::size_t(e.from)]++)] = {e.to, e.data};
}

}  // namespace

void new_version_for_output(CompileState& s, int logical) {
    new_version(s, logical);
}

void build_versions(CompileState& s) {
    s.versions.reserve(s.logicals.size() + 8);
    s.edge_list.reserve(s.accesses.size() * 2);
    Vec<int> pending(s.arena);          // readers of the current version since its last write
    Vec<const Access*> early(s.arena);  // reads before any write in file order
    for (int li = 0; li < int(s.logicals.size()); ++li) {
        const auto accesses = s.accesses_of(s.logicals[std::size_t(li)]);
        int cur = -1, last_writer = -1;
        pending.clear();
        early.clear();
        // Imported resources and a history's previous frame hold contents before any write.
        if (s.logicals[std::size_t(li)].imported || s.logicals[std::size_t(li)].history_of >= 0)
            cur = new_version(s, li);
        for (std::size_t idx = 0; idx < accesses.size(); ++idx) {
            const Access& a = accesses[idx];
            if (!a.write) {
                if (cur < 0) {
                    early.push_back(&a);
                    continue;
                }
                s.elem_version[std::size_t(a.elem)] = cur;
                if (last_writer >= 0) add_edge(s, last_writer, a.inst, true);
                pending.push_back(a.inst);
                continue;
            }
            const Bind& b = s.bind_of(a);
            const bool self_read =
                idx > 0 && accesses[idx - 1].inst == a.inst && !accesses[idx - 1].write;
            if (self_read && s.logicals[std::size_t(li)].level >= 0) {
                // A new version of one level would need a texture of its own: refused.
                const Logical& l = s.logicals[std::size_t(li)];
                const std::string& name = l.name;
                s.sink.add(Msg::LevelFeedback, s.bind_of(accesses[idx - 1]).ref->loc,
                           {s.label_of(a.inst), std::to_string(l.level),
                            name.substr(0, name.rfind(".mip["))});
            }
            if (self_read) {
                if (cur < 0) {
                    const Access& read = accesses[idx - 1];
                    s.sink.add(
                        Msg::SelfReadFirst, s.bind_of(read).ref->loc,
                        {s.logicals[std::size_t(li)].display,
                         s.desc.passes[std::size_t(s.instances[std::size_t(a.inst)].desc)].name});
                    std::erase_if(early, [&](const Access* e) { return e->inst == a.inst; });
                }
                cur = new_version(s, li);
                pending.clear();
            } else if (cur < 0) {
                cur = new_version(s, li);
            } else {
                if (last_writer >= 0)
                    add_edge(s, last_writer, a.inst, b.slot->init == OutputInit::Preserve);
                for (const int r : pending)
                    add_edge(s, r, a.inst, false);
                pending.clear();
            }
            s.versions[std::size_t(cur)].last_writer = a.inst;
            s.elem_version[std::size_t(a.elem)] = cur;
            last_writer = a.inst;
        }
        if (!early.empty()) {
            if (cur < 0) cur = new_version(s, li);
            for (const Access* a : early) {
                s.elem_version[std::size_t(a->elem)] = cur;
                if (last_writer >= 0) add_edge(s, last_writer, a->inst, true);
            }
        }
    }
    index_edges(s);
}

}  // namespace facet::graph::detail
