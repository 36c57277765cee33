#include "graph/pass_registry.h"

#include <algorithm>
#include <cctype>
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
const SlotDecl& PassType::declared_slot(std::string_view slot_name, SlotDir dir,
                                        std::string_view pass_name) const {
    if (const SlotDecl* s = find_slot(slot_name, dir)) return *s;
    std::string declared;
    for (const auto& s : slots)
        if (s.dir == dir) declared += (declared.empty() ? "" : ", ") + s.name;
    const char* kind = dir == SlotDir::Input ? "input" : "output";
    throw std::logic_error("pass '" + std::string(pass_name) + "' (" + name + ") asked for " +
                           kind + " slot '" + std::string(slot_name) + "', which " + name +
                           " does not declare (its " + kind +
                           "s: " + (declared.empty() ? "none" : declared) + ")");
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

namespace {

// Names a pipeline file, --set and the panel spell: lower-case identifiers.
bool identifier(std::string_view n) {
    if (n.empty() || !(std::islower(static_cast<unsigned char>(n[0])) || n[0] == '_')) return false;
    return std::all_of(n.begin(), n.end(), [](char c) {
        return std::islower(static_cast<unsigned char>(c)) ||
               std::isdigit(static_cast<unsigned char>(c)) || c == '_';
    });
}

bool default_fits(const ParamDecl& p) {
    const ParamValue& v = p.default_value;
    auto in_range = [&](double x) { return (!p.min || x >= *p.min) && (!p.max || x <= *p.max); };
    switch (p.type) {
    case ParamType::Bool:
        return std::holds_alternative<bool>(v);
    case ParamType::Int:
        return std::holds_alternative<int>(v) && in_range(std::get<int>(v));
    case ParamType::Float:
        return std::holds_alternative<float>(v) && in_range(std::get<float>(v));
    case ParamType::Enum:
        return std::holds_alternative<std::string>(v) && !p.choices.empty() &&
               std::find(p.choices.begin(), p.choices.end(), std::get<std::string>(v)) !=
                   p.choices.end();
    case ParamType::String:
        return std::holds_alternative<std::string>(v);
    case ParamType::Vec3:
    case ParamType::Color:
        if (!std::holds_alternative<glm::vec3>(v)) return false;
        {
            const glm::vec3 c = std::get<glm::vec3>(v);
            return in_range(c.x) && in_range(c.y) && in_range(c.z);
        }
    }
    return false;
}

}  // namespace

std::string declaration_problem(const PassType& t) {
    auto bad = [&](const std::string& what) { return "pass type " + t.name + ": " + what; };
    if (t.name.empty()) return "a pass type without a name";
    std::vector<std::string> seen;  // slots of one direction, scratch and params share names
    auto claim = [&](const std::string& kind, const std::string& n) -> std::string {
        if (!identifier(n)) return bad(kind + " '" + n + "' is not a lower-case identifier");
        if (std::find(seen.begin(), seen.end(), kind + ":" + n) != seen.end())
            return bad(kind + " '" + n + "' declared twice");
        seen.push_back(kind + ":" + n);
        return "";
    };
    for (const auto& s : t.slots) {
        std::string p = claim(s.dir == SlotDir::Input ? "input" : "output", s.name);
        if (!p.empty()) return p;
    }
    for (const auto& s : t.scratch) {
        if (std::string p = claim("scratch", s.name); !p.empty()) return p;
        if (!s.relative_to.empty() && !t.find_slot(s.relative_to))
            return bad("scratch '" + s.name + "' is sized relative to '" + s.relative_to +
                       "', which is not a slot");
        if (!s.size_param.empty()) {
            const ParamDecl* p = t.find_param(s.size_param);
            if (!p || p->type != ParamType::Int)
                return bad("scratch '" + s.name + "' is sized by '" + s.size_param +
                           "', which is not an int param");
        }
        if (s.buffer) {
            const std::uint64_t least =
                s.bytes + s.bytes_per_element * std::uint64_t(std::max(0, s.min_elements));
            if (least == 0)
                return bad("scratch buffer '" + s.name +
                           "' can be empty (bytes, and bytes_per_element × min_elements, are 0)");
            if (least > kMaxBufferBytes)
                return bad("scratch buffer '" + s.name + "' holds " + std::to_string(least) +
                           " bytes at least, more than " + std::to_string(kMaxBufferBytes));
            if (s.bytes_per_element > 0 && s.per_element_of.empty())
                return bad("scratch buffer '" + s.name +
                           "' has bytes_per_element but no per_element_of set");
            if (s.bytes_per_element == 0 && !s.per_element_of.empty())
                return bad("scratch buffer '" + s.name + "' is sized by the set '" +
                           s.per_element_of + "' with bytes_per_element 0");
        }
        if (!s.unless_bound.empty() && !t.find_slot(s.unless_bound, SlotDir::Output))
            return bad("scratch '" + s.name + "' names '" + s.unless_bound +
                       "' as its output, which is not an output slot");
        if (s.persistent && s.attach)
            return bad("scratch '" + s.name +
                       "' is persistent and attached (an attached scratch is cleared before "
                       "every execute)");
        if (!s.only_with_set.empty() && !identifier(s.only_with_set))
            return bad("scratch '" + s.name + "' names '" + s.only_with_set +
                       "' as its set, which is not a lower-case identifier");
    }
    for (const auto& p : t.params) {
        if (std::string q = claim("param", p.name); !q.empty()) return q;
        if (!default_fits(p))
            return bad("param '" + p.name + "' (" + std::string(param_type_name(p.type)) +
                       "): default " + format_value(p.default_value) +
                       " is outside its type, range or choices");
    }
    return "";
}

void PassRegistry::add(PassType type) {
    if (find(type.name)) throw std::logic_error("pass type registered twice: " + type.name);
    if (std::string p = declaration_problem(type); !p.empty()) throw std::logic_error(p);
    for (const ScratchDecl& s : type.scratch)
        if (s.buffer && !s.per_element_of.empty() && !find_set(s.per_element_of))
            throw std::logic_error("pass type " + type.name + ": scratch buffer '" + s.name +
                                   "' is sized by the set '" + s.per_element_of +
                                   "', which is not registered (add_set before add)");
    for (const ScratchDecl& s : type.scratch)
        if (!s.only_with_set.empty() && !find_set(s.only_with_set))
            throw std::logic_error("pass type " + type.name + ": scratch '" + s.name +
                                   "' exists only with the set '" + s.only_with_set +
                                   "', which is not registered (add_set before add)");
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
