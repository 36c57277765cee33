// Param values: formatting, JSON and command-line conversion, type and range checks.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "graph/compiler.h"
#include "graph/errors.h"
#include "graph/param_value.h"

namespace facet::graph {

std::string_view param_type_name(ParamType t) {
    switch (t) {
    case ParamType::Bool:
        return "bool";
    case ParamType::Int:
        return "int";
    case ParamType::Float:
        return "float";
    case ParamType::Enum:
        return "enum";
    case ParamType::Vec3:
        return "vec3";
    case ParamType::Color:
        return "color";
    case ParamType::String:
        return "string";
    }
    return "?";
}

std::string format_number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string format_float(float v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string format_value(const ParamValue& v) {
    struct Visitor {
        std::string operator()(bool b) const { return b ? "true" : "false"; }
        std::string operator()(int i) const { return std::to_string(i); }
        std::string operator()(float f) const { return format_float(f); }
        std::string operator()(const std::string& s) const { return s; }
        std::string operator()(const glm::vec3& c) const {
            return format_float(c.x) + "," + format_float(c.y) + "," + format_float(c.z);
        }
    };
    return std::visit(Visitor{}, v);
}

const ParamValue* ParamSet::find(std::string_view name) const {
    const auto it = std::lower_bound(entries_.begin(), entries_.end(), name,
                                     [](const auto& e, std::string_view n) { return e.first < n; });
    return it != entries_.end() && it->first == name ? &it->second : nullptr;
}

const ParamValue& ParamSet::get(const std::string& name) const {
    if (const ParamValue* v = find(name)) return *v;
    throw std::out_of_range("no param '" + name + "'");
}

ParamSet ParamSet::from_sorted(std::vector<std::pair<std::string, ParamValue>> entries) {
    ParamSet p;
    p.entries_ = std::move(entries);
    if (!std::is_sorted(p.entries_.begin(), p.entries_.end(),
                        [](const auto& a, const auto& b) { return a.first < b.first; }))
        std::stable_sort(p.entries_.begin(), p.entries_.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
    return p;
}

void ParamSet::set(const std::string& name, ParamValue value) {
    const auto it =
        std::lower_bound(entries_.begin(), entries_.end(), name,
                         [](const auto& e, const std::string& n) { return e.first < n; });
    if (Map* m = map_.load(std::memory_order_acquire)) (*m)[name] = value;
    if (it != entries_.end() && it->first == name)
        it->second = std::move(value);
    else
        entries_.emplace(it, name, std::move(value));
}

const ParamSet::Map& ParamSet::values() const {
    if (Map* m = map_.load(std::memory_order_acquire)) return *m;
    auto built = std::make_unique<Map>(entries_.begin(), entries_.end());
    Map* expected = nullptr;
    if (map_.compare_exchange_strong(expected, built.get(), std::memory_order_acq_rel))
        return *built.release();
    return *expected;  // another thread built it first
}

// Assignment keeps a map already handed out by values() valid: its contents follow.
ParamSet& ParamSet::operator=(const ParamSet& o) {
    if (this != &o) {
        entries_ = o.entries_;
        if (Map* m = map_.load(std::memory_order_acquire))
            *m = Map(entries_.begin(), entries_.end());
    }
    return *this;
}

ParamSet& ParamSet::operator=(ParamSet&& o) noexcept {
    if (this != &o) {
        entries_ = std::move(o.entries_);
        if (Map* m = map_.load(std::memory_order_acquire)) {
            Map* theirs = o.map_.exchange(nullptr);
            if (theirs) {
                *m = std::move(*theirs);
                delete theirs;
            } else {
                *m = Map(entries_.begin(), entries_.end());
            }
        } else {
            map_.store(o.map_.exchange(nullptr), std::memory_order_release);
        }
    }
    return *this;
}

ParamSet::~ParamSet() {
    delete map_.load();
}

namespace {
// The double nearest the float's shortest text: 0.1f is written as 0.1, not 0.100000001490116.
double float_as_double(float f) {
    if (!std::isfinite(f)) return 0.0;
    const std::string text = format_float(f);
    double d = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), d);
    return d;
}
}  // namespace

nlohmann::json param_to_json(const ParamValue& v) {
    struct Visitor {
        nlohmann::json operator()(bool b) const { return b; }
        nlohmann::json operator()(int i) const { return i; }
        nlohmann::json operator()(float f) const { return float_as_double(f); }
        nlohmann::json operator()(const std::string& s) const { return s; }
        nlohmann::json operator()(const glm::vec3& c) const {
            return nlohmann::json::array(
                {float_as_double(c.x), float_as_double(c.y), float_as_double(c.z)});
        }
    };
    return std::visit(Visitor{}, v);
}

std::string expected_type(const ParamDecl& decl) {
    switch (decl.type) {
    case ParamType::Bool:
        return "true or false";
    case ParamType::Int:
        return "an int";
    case ParamType::Float:
        return "a number";
    case ParamType::Enum:
        return "one of " + join_names(decl.choices, 64);
    case ParamType::Vec3:
        return "three numbers [x, y, z]";
    case ParamType::Color:
        return "three numbers [r, g, b]";
    case ParamType::String:
        return "a string";
    }
    return "?";
}

std::string range_text(const ParamDecl& decl) {
    if (decl.type == ParamType::Enum) return "one of " + join_names(decl.choices, 64);
    if (decl.min && decl.max) return format_number(*decl.min) + ".." + format_number(*decl.max);
    if (decl.min) return "at least " + format_number(*decl.min);
    if (decl.max) return "at most " + format_number(*decl.max);
    return {};
}

std::string describe_json(const nlohmann::json& value) {
    std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    switch (value.type()) {
    case nlohmann::json::value_t::string:
        return "a string " + text;
    case nlohmann::json::value_t::boolean:
        return text;
    case nlohmann::json::value_t::null:
        return "null";
    case nlohmann::json::value_t::array:
        return "an array " + text;
    case nlohmann::json::value_t::object:
        return "an object " + text;
    default:
        return text;  // numbers
    }
}

namespace {

bool in_range(const ParamDecl& decl, double v) {
    if (!std::isfinite(v)) return false;
    if (decl.min && v < *decl.min) return false;
    if (decl.max && v > *decl.max) return false;
    return true;
}

// A float param's value against its bounds as floats: the value is a float, and a value at a
// declared bound that float cannot hold (0.99f is 0.9900000095 as a double) is at the bound, not
// beyond it (the panel's slider at its end, or a file's 0.99, once converted).
bool in_float_range(const ParamDecl& decl, float v) {
    if (!std::isfinite(v)) return false;
    if (decl.min && v < float(*decl.min)) return false;
    if (decl.max && v > float(*decl.max)) return false;
    return true;
}

std::string range_or_finite(const ParamDecl& decl) {
    const std::string r = range_text(decl);
    return r.empty() ? "a finite number" : r;
}

ParamCheck type_issue(const ParamDecl& decl, std::string got) {
    ParamCheck c;
    c.issue = ParamCheck::Issue::Type;
    c.got = std::move(got);
    c.expected = expected_type(decl);
    return c;
}
ParamCheck range_issue(std::string got, std::string expected) {
    ParamCheck c;
    c.issue = ParamCheck::Issue::Range;
    c.got = std::move(got);
    c.expected = std::move(expected);
    return c;
}

// A JSON number as double; integers beyond 2^53 lose precision, which only matters for values
// that are out of every sensible range anyway.
double number_of(const nlohmann::json& v) {
    if (v.is_number_unsigned()) return double(v.get<std::uint64_t>());
    if (v.is_number_integer()) return double(v.get<std::int64_t>());
    return v.get<double>();
}

}  // namespace

namespace {
// Whether a typed value lies within its declared range or choices.
bool value_in_range(const ParamDecl& decl, const ParamValue& value) {
    switch (decl.type) {
    case ParamType::Int:
        if (const int* i = std::get_if<int>(&value)) return in_range(decl, double(*i));
        return true;
    case ParamType::Float:
        if (const float* f = std::get_if<float>(&value)) return in_float_range(decl, *f);
        return true;
    case ParamType::Vec3:
    case ParamType::Color:
        if (const glm::vec3* c = std::get_if<glm::vec3>(&value))
            return in_float_range(decl, c->x) && in_float_range(decl, c->y) &&
                   in_float_range(decl, c->z);
        return true;
    case ParamType::Enum:
        if (const std::string* s = std::get_if<std::string>(&value)) {
            for (const auto& c : decl.choices)
                if (c == *s) return true;
            return false;
        }
        return true;
    case ParamType::Bool:
    case ParamType::String:
        return true;
    }
    return true;
}
}  // namespace

ParamCheck check_param_value(const ParamDecl& decl, ParamValue value) {
    ParamCheck c;
    if (value_in_range(decl, value)) {
        c.value.emplace(std::move(value));
        return c;
    }
    c.issue = ParamCheck::Issue::Range;
    switch (decl.type) {
    case ParamType::Enum:
        c.got = cat("'", std::get<std::string>(value), "'");
        c.expected = range_text(decl);
        break;
    case ParamType::Vec3:
    case ParamType::Color:
        c.got = format_value(value);
        c.expected = range_or_finite(decl) + " per component";
        break;
    default:
        c.got = format_value(value);
        c.expected = range_or_finite(decl);
        break;
    }
    return c;
}

ParamCheck check_param_json(const ParamDecl& decl, const nlohmann::json& v) {
    switch (decl.type) {
    case ParamType::Bool:
        if (!v.is_boolean()) return type_issue(decl, describe_json(v));
        return check_param_value(decl, ParamValue{v.get<bool>()});
    case ParamType::Int: {
        if (!v.is_number()) return type_issue(decl, describe_json(v));
        const double d = number_of(v);
        if (v.is_number_float() && std::isfinite(d) && d != std::floor(d))
            return type_issue(decl, describe_json(v));
        if (!std::isfinite(d) || d < double(std::numeric_limits<int>::min()) ||
            d > double(std::numeric_limits<int>::max()) || !in_range(decl, d))
            return range_issue(describe_json(v), range_or_finite(decl));
        return check_param_value(decl, ParamValue{int(d)});
    }
    case ParamType::Float: {
        if (!v.is_number()) return type_issue(decl, describe_json(v));
        const double d = number_of(v);
        if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max()) ||
            !in_range(decl, d))
            return range_issue(describe_json(v), range_or_finite(decl));
        return check_param_value(decl, ParamValue{float(d)});
    }
    case ParamType::Enum:
    case ParamType::String:
        if (!v.is_string()) return type_issue(decl, describe_json(v));
        return check_param_value(decl, ParamValue{v.get<std::string>()});
    case ParamType::Vec3:
    case ParamType::Color: {
        if (!v.is_array() || v.size() != 3) return type_issue(decl, describe_json(v));
        glm::vec3 c{0.0f};
        for (std::size_t k = 0; k < 3; ++k) {
            if (!v[k].is_number()) return type_issue(decl, describe_json(v));
            const double d = number_of(v[k]);
            if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max()) ||
                !in_range(decl, d))
                return range_issue(describe_json(v), range_or_finite(decl) + " per component");
            c[int(k)] = float(d);
        }
        return check_param_value(decl, ParamValue{c});
    }
    }
    return type_issue(decl, describe_json(v));
}

namespace {

std::string trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && (s[b] == ' ' || s[b] == '\t'))
        ++b;
    while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t'))
        --e;
    return std::string(s.substr(b, e - b));
}

std::optional<double> parse_double(const std::string& s) {
    double d = 0;
    const char* begin = s.data();
    if (!s.empty() && s[0] == '+') ++begin;
    const auto r = std::from_chars(begin, s.data() + s.size(), d);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty()) return std::nullopt;
    return d;
}

}  // namespace

std::optional<ParamValue> parse_param_value(const ParamDecl& decl, const std::string& raw,
                                            std::string& error) {
    const std::string text = trim(raw);
    nlohmann::json j;
    switch (decl.type) {
    case ParamType::Bool:
        if (text == "true" || text == "1" || text == "on")
            j = true;
        else if (text == "false" || text == "0" || text == "off")
            j = false;
        else
            j = text;
        break;
    case ParamType::Int:
    case ParamType::Float:
        if (const auto d = parse_double(text)) {
            if (decl.type == ParamType::Int && std::isfinite(*d) && *d == std::floor(*d) &&
                std::fabs(*d) < 9e15)
                j = std::int64_t(*d);
            else
                j = *d;
        } else {
            j = text;
        }
        break;
    case ParamType::Enum:
    case ParamType::String:
        j = text;
        break;
    case ParamType::Vec3:
    case ParamType::Color: {
        j = nlohmann::json::array();
        std::size_t start = 0;
        bool bad = false;
        while (true) {
            const std::size_t comma = text.find(',', start);
            const std::string part = trim(std::string_view(text).substr(
                start, comma == std::string::npos ? std::string::npos : comma - start));
            if (const auto d = parse_double(part))
                j.push_back(*d);
            else
                bad = true;
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
        if (bad) j = text;
        break;
    }
    }
    const ParamCheck c = check_param_json(decl, j);
    if (c.issue == ParamCheck::Issue::None) return c.value;
    const std::string shown = "'" + text + "'";
    if (c.issue == ParamCheck::Issue::Type) {
        error = shown + " is not " + c.expected;
    } else {
        error = shown + " is out of range, expected " + c.expected;
        if (decl.type == ParamType::Enum) {
            error = shown + " is not " + c.expected;
            const std::string dym = did_you_mean(text, decl.choices);
            if (!dym.empty()) error += " (" + dym + ")";
        }
    }
    return std::nullopt;
}

}  // namespace facet::graph
