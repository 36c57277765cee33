#pragma once
// Converting and checking param values against their declaration: JSON values from a pipeline
// file (compiler) and strings from the command line (`--set`). One set of rules for both.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "graph/params.h"

namespace facet::graph {

struct ParamCheck {
    enum class Issue { None, Type, Range } issue = Issue::None;
    std::optional<ParamValue> value;  // set iff issue == None
    std::string got;                  // the offending value as the user wrote it
    std::string expected;             // "a float", "0..16", "one of aces, reinhard"
};

ParamCheck check_param_json(const ParamDecl& decl, const nlohmann::json& value);
// Range and choices of an already typed value (defaults, --set).
ParamCheck check_param_value(const ParamDecl& decl, ParamValue value);

nlohmann::json param_to_json(const ParamValue& v);
// "a float", "an int", "true or false", "one of aces, reinhard", "three numbers [x, y, z]"
std::string expected_type(const ParamDecl& decl);
// "0..16", "at least 0", "one of a, b", "" when unbounded.
std::string range_text(const ParamDecl& decl);
// A JSON value for messages: `a string "abc"`, `an array`, `1.5` (truncated when long).
std::string describe_json(const nlohmann::json& value);
// Shortest round-trip text of a number, locale-independent ("1", "1.5", "1e+30").
std::string format_number(double v);
std::string format_float(float v);

}  // namespace facet::graph
