#include "app/registry_text.h"

#include <algorithm>
#include <sstream>

#include "core/log.h"

namespace facet::app {

namespace {

std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string describe_slot(const graph::SlotDecl& s) {
    std::string d = s.kind == graph::SlotKind::Depth    ? "depth"
                    : s.kind == graph::SlotKind::Buffer ? "buffer"
                                                        : "color";
    d += " ";
    d += graph::slot_access_name(s.access);
    if (s.samples == graph::SampleReq::Single) d += ", single-sampled";
    if (s.samples == graph::SampleReq::Multi) d += ", multisampled";
    if (s.array) d += ", array";
    if (s.persistent) d += ", persistent";
    if (s.dir == graph::SlotDir::Input) d += s.required ? ", required" : ", optional";
    if (!s.fallback.empty()) d += " (fallback: " + s.fallback + ")";
    return d;
}

}  // namespace

std::string describe_param_type(const graph::ParamDecl& p) {
    std::string t(graph::param_type_name(p.type));
    if (p.type == graph::ParamType::Enum) {
        t += " ";
        for (std::size_t i = 0; i < p.choices.size(); ++i) {
            if (i) t += '|';
            t += p.choices[i];
        }
        return t;
    }
    if (p.min || p.max) {
        t += ' ';
        if (p.min) t += number(*p.min);
        t += "..";
        if (p.max) t += number(*p.max);
    }
    return t;
}

std::string describe_pass_types(const graph::PassRegistry& registry) {
    std::ostringstream out;
    for (const auto& name : registry.names()) {
        const graph::PassType& t = *registry.find(name);
        out << t.name;
        if (!t.help.empty()) out << " - " << t.help;
        if (t.side_effect) out << " [side effect]";
        out << "\n";
        std::size_t w = 4;
        for (const auto& s : t.slots)
            w = std::max(w, s.name.size());
        for (const auto& p : t.params)
            w = std::max(w, p.name.size());
        for (const auto& s : t.slots) {
            out << "  " << (s.dir == graph::SlotDir::Input ? "in   " : "out  ") << s.name
                << std::string(w - s.name.size() + 2, ' ') << describe_slot(s);
            if (!s.help.empty()) out << ". " << s.help;
            out << "\n";
        }
        for (const auto& p : t.params) {
            out << "  param " << p.name << std::string(w - p.name.size() + 2, ' ')
                << describe_param_type(p) << " = " << graph::format_value(p.default_value);
            if (!p.help.empty()) out << ". " << p.help;
            out << "\n";
        }
        out << "\n";
    }
    if (registry.types().empty()) out << "(no pass types registered)\n";
    return out.str();
}

}  // namespace facet::app
