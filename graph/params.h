#pragma once
// Declared pass parameters and their values. A pass type declares each parameter once (type,
// range, default, enum choices, help); the compiler, `--set`, the GUI and the docs read it.
#include <atomic>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

namespace facet::graph {

enum class ParamType { Bool, Int, Float, Enum, Vec3, Color, String };
std::string_view
param_type_name(ParamType t);  // "bool", "int", "float", "enum", "vec3", "color", "string"

// bool, int, float, enum/string, vec3/color.
using ParamValue = std::variant<bool, int, float, std::string, glm::vec3>;

struct ParamDecl {
    std::string name;
    ParamType type = ParamType::Float;
    ParamValue default_value;
    std::optional<double> min, max;    // Int and Float (inclusive); Vec3/Color per component
    std::vector<std::string> choices;  // Enum
    std::string help;
};

std::string format_value(const ParamValue& v);  // "1.5", "true", "pcf", "0,0,0"

// The resolved parameters of one pass instance: every declared param has a value.
//
// Stored as a vector sorted by name (one allocation: the compiler builds one per pass on every
// edit); values() offers the same contents as a std::map, built on first use and kept in step
// by set(). values() may be called from several threads at once. References from get() stay
// valid while set() only changes existing names (the compiler declares every param).
class ParamSet {
public:
    using Map = std::map<std::string, ParamValue>;
    ParamSet() = default;
    ParamSet(const ParamSet& o) : entries_(o.entries_) {}
    ParamSet(ParamSet&& o) noexcept
        : entries_(std::move(o.entries_)), map_(o.map_.exchange(nullptr)) {}
    ParamSet& operator=(const ParamSet& o);
    ParamSet& operator=(ParamSet&& o) noexcept;
    ~ParamSet();

    // From (name, value) pairs sorted by name without repeats (the compiler's fast path).
    static ParamSet from_sorted(std::vector<std::pair<std::string, ParamValue>> entries);
    void set(const std::string& name, ParamValue value);
    bool has(const std::string& name) const { return find(name) != nullptr; }
    const ParamValue& get(const std::string& name) const;  // throws std::out_of_range
    bool get_bool(const std::string& name) const { return std::get<bool>(get(name)); }
    int get_int(const std::string& name) const { return std::get<int>(get(name)); }
    float get_float(const std::string& name) const { return std::get<float>(get(name)); }
    const std::string& get_enum(const std::string& name) const {
        return std::get<std::string>(get(name));
    }
    const std::string& get_string(const std::string& name) const { return get_enum(name); }
    glm::vec3 get_vec3(const std::string& name) const { return std::get<glm::vec3>(get(name)); }
    const Map& values() const;
    std::size_t size() const { return entries_.size(); }
    bool operator==(const ParamSet& o) const { return entries_ == o.entries_; }

private:
    const ParamValue* find(std::string_view name) const;
    std::vector<std::pair<std::string, ParamValue>> entries_;  // sorted by name
    mutable std::atomic<Map*> map_{nullptr};
};

}  // namespace facet::graph
