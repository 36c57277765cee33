// CompiledGraph lookups and its exports: text, Graphviz dot, plan.json. Everything here is a
// pure function of the graph, with locale-independent number formatting, so the same graph
// gives the same bytes.
#include "graph/plan.h"

#include <algorithm>
#include <charconv>
#include <set>

#include <nlohmann/json.hpp>

#include "graph/errors.h"
#include "graph/param_value.h"

namespace facet::graph {

const SlotBinding* CompiledPass::input(std::string_view slot) const {
    for (const auto& b : inputs)
        if (b.slot == slot) return &b;
    return nullptr;
}
const SlotBinding* CompiledPass::output(std::string_view slot) const {
    for (const auto& b : outputs)
        if (b.slot == slot) return &b;
    return nullptr;
}
int CompiledGraph::find_resource(std::string_view name) const {
    for (std::size_t i = 0; i < resources.size(); ++i)
        if (resources[i].name == name) return int(i);
    // A chain of mip levels by its own name: its level 0.
    if (name.find('.') == std::string_view::npos)
        for (std::size_t i = 0; i < resources.size(); ++i)
            if (resources[i].level == 0 && resources[i].name.size() == name.size() + 7 &&
                resources[i].name.compare(0, name.size(), name) == 0 &&
                resources[i].name.compare(name.size(), 7, ".mip[0]") == 0)
                return int(i);
    return -1;
}
int CompiledGraph::find_pass(std::string_view name) const {
    for (std::size_t i = 0; i < passes.size(); ++i)
        if (passes[i].name == name) return int(i);
    return -1;
}

namespace {

const char* load_name(LoadOp op) {
    switch (op) {
    case LoadOp::Clear:
        return "clear";
    case LoadOp::Load:
        return "load";
    case LoadOp::DontCare:
        return "dont_care";
    }
    return "?";
}
const char* store_name(StoreOp op) {
    return op == StoreOp::Store ? "store" : "dont_care";
}

std::string mib(std::uint64_t bytes) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, double(bytes) / (1024.0 * 1024.0),
                                 std::chars_format::fixed, 1);
    return cat(std::string_view(buf, std::size_t(r.ptr - buf)), " MiB");
}

std::string pad(std::string s, std::size_t width) {
    if (s.size() < width) s.append(width - s.size(), ' ');
    return s;
}

std::string names_of(const CompiledGraph& g, const std::vector<int>& ids) {
    std::string s;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (i) s += ", ";
        s += g.resources[std::size_t(ids[i])].name;
    }
    return s;
}

std::string vec4_text(const glm::vec4& c) {
    return cat(format_float(c.x), ",", format_float(c.y), ",", format_float(c.z), ",",
               format_float(c.w));
}

bool is_depth_slot(const CompiledPass& p, const std::string& slot) {
    const SlotDecl* d = p.type ? p.type->find_slot(slot, SlotDir::Output) : nullptr;
    return d && d->kind == SlotKind::Depth;
}

bool is_buffer_slot(const CompiledPass& p, const std::string& slot) {
    const SlotDecl* d = p.type ? p.type->find_slot(slot, SlotDir::Output) : nullptr;
    return d && d->kind == SlotKind::Buffer;
}

std::string load_text(const CompiledPass& p, const SlotBinding& b) {
    if (b.load != LoadOp::Clear) return load_name(b.load);
    return is_depth_slot(p, b.slot) ? cat("clear(", format_float(b.clear_depth), ")")
                                    : cat("clear(", vec4_text(b.clear_color), ")");
}

std::string lifetime_text(const CompiledResource& r) {
    if (r.first < 0) return "-";
    return cat("[", std::to_string(r.first), ", ", std::to_string(r.last), "]");
}

std::string physical_text(const CompiledGraph& g, const CompiledResource& r) {
    if (r.imported) return "imported";
    if (r.physical < 0) return "-";
    // An array element: its layer of the array's texture; a mip level: its level of the chain.
    std::string level;
    if (r.level >= 0)
        level = cat(" mip ", std::to_string(r.level), "/",
                    std::to_string(g.physical[std::size_t(r.physical)].desc.mips));
    return cat("#", std::to_string(r.physical),
               r.layer >= 0 ? cat(" layer ", std::to_string(r.layer)) : "", level,
               r.previous       ? " (history: previous frame)"
               : r.history >= 0 ? " (history)"
               : r.persistent   ? " (persistent)"
                                : "");
}

}  // namespace

// "probes 2, cascades 0" (or "none").
std::string sets_text(const CompileOptions& o) {
    std::string s;
    for (const auto& [name, count] : o.repeat_sets)
        s += cat(s.empty() ? "" : ", ", name, " ", std::to_string(count));
    return s.empty() ? "none" : s;
}

std::string plan_to_text(const CompiledGraph& g) {
    std::string s;
    s +=
        cat("pipeline '", g.pipeline_name, "'", g.file.empty() ? "" : cat(" (", g.file, ")"), "\n");
    s += cat("screen ", std::to_string(g.options.screen.width), "x",
             std::to_string(g.options.screen.height), ", sets ", sets_text(g.options), "; cull ",
             g.options.cull ? "on" : "off", ", alias ", g.options.alias ? "on" : "off", ", poison ",
             g.options.poison_transients ? "on" : "off", "\n\n");

    s += cat("order (", std::to_string(g.passes.size()), " passes):\n");
    std::size_t name_w = 0, type_w = 0;
    for (const auto& p : g.passes) {
        name_w = std::max(name_w, p.name.size());
        type_w = std::max(type_w, p.type_name.size());
    }
    for (std::size_t k = 0; k < g.passes.size(); ++k) {
        const auto& p = g.passes[k];
        std::string line =
            cat("  ", pad(std::to_string(k), 4), pad(p.name, name_w + 2), pad(p.type_name, type_w));
        if (!p.repeat.empty()) line += cat("  ", p.repeat, " #", std::to_string(p.instance));
        if (p.side_effect) line += "  side effect";
        while (!line.empty() && line.back() == ' ')
            line.pop_back();
        s += line + "\n";
        for (const auto& b : p.inputs) {
            s += cat("        in  ", b.slot, ": ");
            if (b.resources.empty()) {
                const SlotDecl* d = p.type ? p.type->find_slot(b.slot, SlotDir::Input) : nullptr;
                s += cat("(fallback", d && !d->fallback.empty() ? cat(": ", d->fallback) : "", ")");
            } else {
                s += names_of(g, b.resources);
            }
            s += "\n";
        }
        for (const auto& b : p.outputs) {
            s += cat("        out ", b.slot, ": ");
            if (b.resources.empty())
                s += "(unbound)\n";
            else if (is_buffer_slot(p, b.slot))
                s += cat(names_of(g, b.resources), "  (buffer)\n");
            else
                s += cat(names_of(g, b.resources), "  load=", load_text(p, b),
                         " store=", store_name(b.store), "\n");
        }
        for (const auto& b : p.scratch) {
            const bool buffer =
                !b.resources.empty() && g.resources[std::size_t(b.resources.front())].desc.buffer;
            s += cat("        scratch ", b.slot, ": ", names_of(g, b.resources),
                     buffer ? "  (buffer)" : "", "\n");
        }
    }

    s += cat("\nculled (", std::to_string(g.culled.size()), "):\n");
    std::size_t culled_w = 0;
    for (const auto& c : g.culled)
        culled_w = std::max(culled_w, c.name.size());
    for (const auto& c : g.culled)
        s += cat("  ", pad(c.name, culled_w + 2), c.reason, "\n");

    s += cat("\nresources (", std::to_string(g.resources.size()), "):\n");
    std::size_t rn = 4, rl = 8, rp = 8, rd = 4;
    for (const auto& r : g.resources) {
        rn = std::max(rn, r.name.size());
        rl = std::max(rl, lifetime_text(r).size());
        rp = std::max(rp, physical_text(g, r).size());
        rd = std::max(rd, describe(r.desc).size());
    }
    s += cat("  ", pad("name", rn + 2), pad("lifetime", rl + 2), pad("physical", rp + 2),
             pad("desc", rd + 2), "bytes\n");
    for (std::size_t i = 0; i < g.resources.size(); ++i) {
        const auto& r = g.resources[i];
        s += cat("  ", pad(r.name, rn + 2), pad(lifetime_text(r), rl + 2),
                 pad(physical_text(g, r), rp + 2), pad(describe(r.desc), rd + 2),
                 std::to_string(r.desc.bytes()), int(i) == g.output ? "  (output)" : "", "\n");
    }

    std::size_t transient_textures = 0, transient_resources = 0, buffers = 0;
    for (const auto& t : g.physical)
        if (t.desc.buffer)
            ++buffers;
        else if (!t.persistent) {
            ++transient_textures;
            transient_resources += t.resources.size();
        }
    s += cat("\noutput: ", g.output >= 0 ? g.resources[std::size_t(g.output)].name : "-", "\n");
    s += cat("memory: ", std::to_string(g.bytes_aliased), " bytes (", mib(g.bytes_aliased),
             ") with aliasing, ", std::to_string(g.bytes_unaliased), " bytes (",
             mib(g.bytes_unaliased), ") without; ", std::to_string(transient_textures),
             " textures for ", std::to_string(transient_resources),
             " transient resources; persistent ", std::to_string(g.bytes_persistent), " bytes (",
             mib(g.bytes_persistent), ")",
             g.bytes_history ? cat(", of which history ", std::to_string(g.bytes_history),
                                   " bytes (", mib(g.bytes_history), ")")
                             : "",
             buffers ? cat("; ", std::to_string(buffers), " buffers ",
                           std::to_string(g.bytes_buffers), " bytes")
                     : "",
             "\n");
    return s;
}

namespace {

std::string dot_escape(std::string_view s) {
    std::string out;
    for (const char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out;
}

std::string pass_id(std::string_view name) {
    return cat("\"p:", dot_escape(name), "\"");
}
std::string res_id(std::string_view name) {
    return cat("\"r:", dot_escape(name), "\"");
}

}  // namespace

std::string plan_to_dot(const CompiledGraph& g) {
    std::string s;
    s += cat("digraph \"", dot_escape(g.pipeline_name), "\" {\n");
    s += "  rankdir=LR;\n  node [fontname=\"Helvetica\", fontsize=10];\n"
         "  edge [fontname=\"Helvetica\", fontsize=9];\n";
    for (std::size_t k = 0; k < g.passes.size(); ++k) {
        const auto& p = g.passes[k];
        s += cat("  ", pass_id(p.name), " [shape=box, style=\"rounded,filled\", fillcolor=\"",
                 p.side_effect ? "#f6d8a8" : "#cfe2f3", "\", label=\"", std::to_string(k), ": ",
                 dot_escape(p.name), "\\n", dot_escape(p.type_name), "\"];\n");
    }
    for (std::size_t i = 0; i < g.resources.size(); ++i) {
        const auto& r = g.resources[i];
        const bool out = int(i) == g.output;
        if (r.desc.buffer) {
            s += cat("  ", res_id(r.name),
                     " [shape=note, style=filled, fillcolor=\"#e8f0d8\", label=\"",
                     dot_escape(r.name), "\\n", describe(r.desc), "\\n", lifetime_text(r), " ",
                     physical_text(g, r), "\"];\n");
            continue;
        }
        s += cat("  ", res_id(r.name), " [shape=", r.imported ? "box3d" : "ellipse",
                 out ? ", peripheries=2" : "", ", label=\"", dot_escape(r.name), "\\n",
                 std::to_string(r.desc.width), "x", std::to_string(r.desc.height), " ",
                 format_name(r.desc.format), " x", std::to_string(r.desc.samples),
                 r.desc.layers > 1 ? cat(" [", std::to_string(r.desc.layers), "]") : "",
                 r.desc.mips > 1 ? cat(" ", std::to_string(r.desc.mips), " mips") : "", "\\n",
                 lifetime_text(r), " ", physical_text(g, r), "\"];\n");
    }
    // Culled passes and the resources only they touch, in grey.
    std::set<std::string> known;
    for (const auto& r : g.resources)
        known.insert(r.name);
    std::set<std::string> ghost;
    for (const auto& c : g.culled) {
        s += cat("  ", pass_id(c.name),
                 " [shape=box, style=\"rounded,filled,dashed\", fillcolor=\"#e0e0e0\", "
                 "fontcolor=\"#808080\", color=\"#a0a0a0\", label=\"",
                 dot_escape(c.name), "\\n", dot_escape(c.type_name), "\\n(", dot_escape(c.reason),
                 ")\"];\n");
        for (const auto* list : {&c.reads, &c.writes})
            for (const auto& r : *list)
                if (!known.count(r)) ghost.insert(r);
    }
    for (const auto& r : ghost)
        s +=
            cat("  ", res_id(r),
                " [shape=ellipse, style=dashed, color=\"#a0a0a0\", fontcolor=\"#808080\", label=\"",
                dot_escape(r), "\"];\n");
    for (const auto& p : g.passes) {
        for (const auto& b : p.inputs)
            for (const int r : b.resources)
                s += cat("  ", res_id(g.resources[std::size_t(r)].name), " -> ", pass_id(p.name),
                         " [label=\"read ", dot_escape(b.slot), "\"];\n");
        for (const auto& b : p.outputs)
            for (const int r : b.resources)
                s += cat("  ", pass_id(p.name), " -> ", res_id(g.resources[std::size_t(r)].name),
                         " [label=\"write ", dot_escape(b.slot), "\"];\n");
        for (const auto& b : p.scratch)
            for (const int r : b.resources)
                s += cat("  ", pass_id(p.name), " -> ", res_id(g.resources[std::size_t(r)].name),
                         " [style=dotted, arrowhead=none, label=\"scratch ", dot_escape(b.slot),
                         "\"];\n");
    }
    // History: the end-of-frame copy into the previous frame's texture.
    for (const auto& r : g.resources)
        if (r.previous && r.history >= 0)
            s += cat("  ", res_id(g.resources[std::size_t(r.history)].name), " -> ", res_id(r.name),
                     " [style=dashed, color=\"#6a8f3a\", label=\"next frame\"];\n");
    for (const auto& c : g.culled) {
        for (const auto& r : c.reads)
            s +=
                cat("  ", res_id(r), " -> ", pass_id(c.name),
                    " [label=\"read\", color=\"#a0a0a0\", fontcolor=\"#808080\", style=dashed];\n");
        for (const auto& r : c.writes)
            s += cat(
                "  ", pass_id(c.name), " -> ", res_id(r),
                " [label=\"write\", color=\"#a0a0a0\", fontcolor=\"#808080\", style=dashed];\n");
    }
    s += "}\n";
    return s;
}

namespace {
nlohmann::ordered_json sets_json(const CompileOptions& o) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const auto& [name, count] : o.repeat_sets)
        j[name] = count;
    return j;
}
}  // namespace

std::string plan_to_json(const CompiledGraph& g) {
    using ojson = nlohmann::ordered_json;
    auto names = [&](const std::vector<int>& ids) {
        ojson a = ojson::array();
        for (const int r : ids)
            a.push_back(g.resources[std::size_t(r)].name);
        return a;
    };
    auto desc_json = [](ojson& o, const ResolvedDesc& d) {
        if (d.buffer) {
            o["kind"] = "buffer";
            o["bytes"] = d.bytes();
            return;
        }
        o["format"] = std::string(format_name(d.format));
        o["width"] = d.width;
        o["height"] = d.height;
        o["samples"] = d.samples;
        o["layers"] = d.layers;
        if (d.mips > 1) o["mips"] = d.mips;
        o["bytes"] = d.bytes();
    };
    ojson j = ojson::object();
    j["pipeline"] = g.pipeline_name;
    j["file"] = g.file;
    j["options"] =
        ojson{{"screen", ojson::array({g.options.screen.width, g.options.screen.height})},
              {"repeat_sets", sets_json(g.options)},
              {"cull", g.options.cull},
              {"alias", g.options.alias},
              {"poison_transients", g.options.poison_transients}};
    ojson passes = ojson::array();
    for (const auto& p : g.passes) {
        ojson o = ojson::object();
        o["name"] = p.name;
        o["base_name"] = p.base_name;
        o["type"] = p.type_name;
        o["instance"] = p.instance;
        o["repeat"] = p.repeat;
        o["file_index"] = p.file_index;
        o["pointer"] = p.pointer;
        o["side_effect"] = p.side_effect;
        ojson params = ojson::object();
        for (const auto& [k, v] : p.params.values())
            params[k] = ojson(param_to_json(v));
        o["params"] = std::move(params);
        ojson in = ojson::array();
        for (const auto& b : p.inputs)
            in.push_back(ojson{
                {"slot", b.slot}, {"resources", names(b.resources)}, {"fallback", b.fallback}});
        o["inputs"] = std::move(in);
        ojson out = ojson::array();
        for (const auto& b : p.outputs) {
            ojson ob{{"slot", b.slot},
                     {"resources", names(b.resources)},
                     {"load", load_name(b.load)},
                     {"store", store_name(b.store)}};
            if (b.load == LoadOp::Clear) {
                ob["clear_color"] = ojson(param_to_json(glm::vec3(b.clear_color)));
                ob["clear_color"].push_back(ojson(param_to_json(b.clear_color.w)));
                ob["clear_depth"] = ojson(param_to_json(b.clear_depth));
            }
            out.push_back(std::move(ob));
        }
        o["outputs"] = std::move(out);
        if (!p.scratch.empty()) {
            ojson scratch = ojson::array();
            for (const auto& b : p.scratch)
                scratch.push_back(ojson{{"name", b.slot}, {"resources", names(b.resources)}});
            o["scratch"] = std::move(scratch);
        }
        passes.push_back(std::move(o));
    }
    j["passes"] = std::move(passes);
    ojson culled = ojson::array();
    for (const auto& c : g.culled)
        culled.push_back(ojson{{"name", c.name},
                               {"type", c.type_name},
                               {"file_index", c.file_index},
                               {"reason", c.reason},
                               {"reads", c.reads},
                               {"writes", c.writes}});
    j["culled"] = std::move(culled);
    ojson resources = ojson::array();
    for (const auto& r : g.resources) {
        ojson o = ojson::object();
        o["name"] = r.name;
        desc_json(o, r.desc);
        o["persistent"] = r.persistent;
        o["imported"] = r.imported;
        o["first"] = r.first;
        o["last"] = r.last;
        o["physical"] = r.physical;
        if (r.level >= 0) o["level"] = r.level;
        if (r.scratch) o["scratch"] = true;
        if (r.history >= 0) {
            o["history"] = g.resources[std::size_t(r.history)].name;
            o["previous"] = r.previous;
        }
        ojson w = ojson::array(), rd = ojson::array();
        for (const int k : r.writers)
            w.push_back(g.passes[std::size_t(k)].name);
        for (const int k : r.readers)
            rd.push_back(g.passes[std::size_t(k)].name);
        o["writers"] = std::move(w);
        o["readers"] = std::move(rd);
        resources.push_back(std::move(o));
    }
    j["resources"] = std::move(resources);
    ojson physical = ojson::array();
    for (std::size_t i = 0; i < g.physical.size(); ++i) {
        const auto& t = g.physical[i];
        ojson o = ojson::object();
        o["index"] = i;
        desc_json(o, t.desc);
        o["persistent"] = t.persistent;
        if (t.history) o["history"] = true;
        o["resources"] = names(t.resources);
        physical.push_back(std::move(o));
    }
    j["physical"] = std::move(physical);
    j["output"] = g.output >= 0 ? ojson(g.resources[std::size_t(g.output)].name) : ojson(nullptr);
    j["memory"] = ojson{{"bytes_aliased", g.bytes_aliased},
                        {"bytes_unaliased", g.bytes_unaliased},
                        {"bytes_persistent", g.bytes_persistent},
                        {"bytes_history", g.bytes_history},
                        {"bytes_buffers", g.bytes_buffers}};
    return j.dump(2, ' ', false, ojson::error_handler_t::replace) + "\n";
}

}  // namespace facet::graph
