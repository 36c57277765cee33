#include "graph/pass_registry.h"

#include <algorithm>
#include <stdexcept>

namespace facet::graph {

std::string_view slot_access_name(SlotAccess a) {
    switch (a) {
    case SlotAccess::Sampled:
        return "sampled";
    case SlotAccess::Attachment:
        return "attachment";
    case SlotAccess::Written:
        return "written";
    }
    return "?";
}

const SlotDecl* PassType::find_slot(std::string_view slot_name, SlotDir dir) const {
    for (const auto& s : slots)
        if (s.name == slot_name && s.dir == dir) return &s;
    return nullptr;
}
const SlotDecl* PassType::find_slot(std::string_view slot_name) const {
    for (const auto& s : slots)
        if (s.name == slot_name) return &s;
    return nullptr;
}
const ScratchDecl* PassType::find_scratch(std::string_view scratch_name) const {
    for (const auto& s : scratch)
        if (s.name == scratch_name) return &s;
    return nullptr;
}

const ParamDecl* PassType::find_param(std::string_view param_name) const {
    for (const auto& p : params)
        if (p.name == param_name) return &p;
    return nullptr;
}

void PassRegistry::add(PassType type) {
    if (find(type.name)) throw std::logic_error("pass type registered twice: " + type.name);
    types_.push_back(std::move(type));
}
const PassType* PassRegistry::find(std::string_view name) const {
    for (const auto& t : types_)
        if (t.name == name) return &t;
    return nullptr;
}
void PassRegistry::add_set(RepeatSet set) {
    if (find_set(set.name)) throw std::logic_error("repeat set registered twice: " + set.name);
    sets_.push_back(std::move(set));
}
const RepeatSet* PassRegistry::find_set(std::string_view name) const {
    for (const auto& s : sets_)
        if (s.name == name) return &s;
    return nullptr;
}
std::map<std::string, int, std::less<>> PassRegistry::set_sizes(const Scene* scene) const {
    std::map<std::string, int, std::less<>> sizes;
    for (const auto& s : sets_)
        sizes[s.name] = s.elements ? int(s.elements(scene).size()) : 0;
    return sizes;
}

std::vector<std::string> PassRegistry::names() const {
    std::vector<std::string> n;
    for (const auto& t : types_)
        n.push_back(t.name);
    std::sort(n.begin(), n.end());
    return n;
}

}  // namespace facet::graph
