#pragma once
// Declared pass parameters and their values. A pass type declares each parameter once (type,
// range, default, enum choices, help); the compiler, `--set`, the GUI and the docs read it.
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

namespace facet::graph {

enum class ParamType { Bool, Int, Float, Enum, Vec3, Color, String };
std::string_view param_type_name(ParamType t);  // "bool", "int", "float", "enum", "vec3", "color", "string"

// bool, int, float, enum/string, vec3/color.
using ParamValue = std::variant<bool, int, float, std::string, glm::vec3>;

struct ParamDecl {
    std::string name;
    ParamType type = ParamType::Float;
    ParamValue default_value;
    std::optional<double> min, max;   // Int and Float (inclusive); Vec3/Color per component
    std::vector<std::string> choices; // Enum
    std::string help;
};

std::string format_value(const ParamValue& v);  // "1.5", "true", "pcf", "0,0,0"

// The resolved parameters of one pass instance: every declared param has a value.
class ParamSet {
public:
    void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
    bool has(const std::string& name) const { return values_.count(name) != 0; }
    const ParamValue& get(const std::string& name) const;  // throws std::out_of_range
    bool get_bool(const std::string& name) const { return std::get<bool>(get(name)); }
    int get_int(const std::string& name) const { return std::get<int>(get(name)); }
    float get_float(const std::string& name) const { return std::get<float>(get(name)); }
    const std::string& get_enum(const std::string& name) const { return std::get<std::string>(get(name)); }
    const std::string& get_string(const std::string& name) const { return get_enum(name); }
    glm::vec3 get_vec3(const std::string& name) const { return std::get<glm::vec3>(get(name)); }
    const std::map<std::string, ParamValue>& values() const { return values_; }
    bool operator==(const ParamSet&) const = default;

private:
    std::map<std::string, ParamValue> values_;
};

}  // namespace facet::graph
