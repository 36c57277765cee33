// History resources ("history": true in "resources"): the value the passes leave in x at the
// end of a frame is readable in the next frame as "x.prev". The compiler gives "x.prev" a
// logical of its own (compile_bind.cpp), with contents at the start of the frame and x's
// description; the executor keeps it in a second texture (or buffer) and copies x into it after
// each frame.
// Here: the checks that need the whole file (nobody writes x, x of a kind history does not
// support) and the description of "x.prev".
#include "graph/compile_state.h"

namespace facet::graph::detail {
namespace {

SourceLoc history_loc(const ResourceDecl& d) {
    SourceLoc loc = d.loc;
    loc.pointer = cat(d.loc.pointer, "/history");
    return loc;
}

}  // namespace

void check_history(CompileState& s) {
    for (const ResourceDecl& d : s.desc.resources) {
        if (!d.history) continue;
        if (d.imported) {
            s.sink.add(Msg::HistoryShape, history_loc(d), {d.name, "imported"},
                       "the host owns an imported texture's contents");
            continue;
        }
        if (!s.enabled_writers.count(d.name)) {
            std::string hint;
            if (const auto w = s.disabled_writers.find(d.name); w != s.disabled_writers.end())
                hint = cat("its only writer '", s.desc.passes[std::size_t(w->second)].name,
                           "' is disabled");
            s.sink.add(Msg::HistoryNotWritten, history_loc(d), {d.name}, hint);
            continue;
        }
        if (const int levels = s.mip_count(d.name); levels > 1)
            s.sink.add(Msg::HistoryShape, history_loc(d),
                       {d.name, cat("a mip chain (", std::to_string(levels), " levels)")});
    }
}

void describe_history(CompileState& s) {
    for (Logical& l : s.logicals) {
        if (l.history && l.described && l.decl) {
            if (l.desc.buffer)  // a buffer keeps its bytes: nothing to refuse
                continue;
            if (l.desc.samples > 1)
                s.sink.add(Msg::HistoryMultisample, history_loc(*l.decl),
                           {l.display, std::to_string(l.desc.samples)},
                           "insert an MSAAResolve pass and make its output the history");
            else if (l.desc.layers > 1 || l.desc.cube)
                s.sink.add(
                    Msg::HistoryShape, history_loc(*l.decl),
                    {l.display, cat("layered (", std::to_string(l.desc.layers), " layers)")});
        }
    }
    for (Logical& l : s.logicals) {
        if (l.history_of < 0) continue;
        const Logical& src = s.logicals[std::size_t(l.history_of)];
        if (!src.described) continue;
        l.desc = src.desc;
        l.described = true;
    }
}

}  // namespace facet::graph::detail
