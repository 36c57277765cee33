// --point-light and --spot-light values (app/options.h). Kept apart from options.cpp: the
// number lists have optional middles (RANGE may be "inf") and a colour after a colon, and every
// bad part gets its own message naming the flag and the part.
#include <cmath>
#include <cstdlib>

#include <glm/gtc/constants.hpp>

#include "app/errors.h"
#include "app/options.h"

namespace facet::app {
namespace {

struct Parts {
    std::vector<std::string> numbers;  // before the colon, split on commas
    std::vector<std::string> color;    // after it (empty without a colon)
};

bool number(const std::string& s, float& out) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v) || std::abs(v) > 3.4e38) return false;
    out = float(v);
    return true;
}

class LightText {
public:
    LightText(const std::string& text, const std::string& flag, std::string syntax)
        : text_(text), flag_(flag), syntax_(std::move(syntax)) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw input_error(flag_ + " " + text_ + ": " + what);
    }
    [[noreturn]] void fail_syntax(const std::string& detail) const {
        throw input_error(flag_ + ": expected " + syntax_ + ", got '" + text_ + "' (" + detail +
                          ")");
    }

    Parts split_parts(std::size_t min_count, std::size_t max_count) const {
        const auto halves = split(text_, ':');
        if (halves.size() > 2) fail_syntax("more than one ':'");
        Parts p;
        p.numbers = split(halves[0], ',');
        if (p.numbers.size() < min_count || p.numbers.size() > max_count)
            fail_syntax(std::to_string(p.numbers.size()) + " number" +
                        (p.numbers.size() == 1 ? "" : "s") + " before the colour");
        if (halves.size() == 2) p.color = split(halves[1], ',');
        return p;
    }
    float value(const std::string& part, const char* what) const {
        float v = 0;
        if (!number(part, v)) fail_syntax(std::string(what) + " '" + part + "' is not a number");
        return v;
    }
    float intensity(const std::string& part) const {
        const float v = value(part, "CANDELA");
        if (v < 0.0f) fail("intensity " + part + " must not be negative (candela)");
        return v;
    }
    // "inf" = unlimited (0 in Light::range).
    float range(const std::string& part) const {
        if (part == "inf") return 0.0f;
        const float v = value(part, "RANGE");
        if (!(v > 0.0f)) fail("range " + part + " must be positive (metres), or inf for unlimited");
        return v;
    }
    glm::vec3 color(const std::vector<std::string>& parts) const {
        if (parts.size() != 3)
            fail_syntax("the colour after ':' needs 3 numbers R,G,B, got " +
                        std::to_string(parts.size()));
        glm::vec3 c(0.0f);
        for (int i = 0; i < 3; ++i) {
            c[i] = value(parts[std::size_t(i)], "colour component");
            if (c[i] < 0.0f)
                fail("colour component " + parts[std::size_t(i)] + " must not be negative");
        }
        return c;
    }
    glm::vec3 vec(const Parts& p, std::size_t first, const char* what) const {
        return {value(p.numbers[first], what), value(p.numbers[first + 1], what),
                value(p.numbers[first + 2], what)};
    }

private:
    const std::string& text_;
    const std::string& flag_;
    std::string syntax_;
};

}  // namespace

Light parse_point_light(const std::string& text, const std::string& flag) {
    const LightText t(text, flag,
                      "X,Y,Z[,CANDELA[,RANGE]][:R,G,B] (metres, candela, metres or inf, colour)");
    const Parts p = t.split_parts(3, 5);
    Light l;
    l.type = LightType::Point;
    l.position = t.vec(p, 0, "X,Y,Z");
    l.intensity = p.numbers.size() > 3 ? t.intensity(p.numbers[3]) : kDefaultCandela;
    l.range = p.numbers.size() > 4 ? t.range(p.numbers[4]) : 0.0f;
    if (!p.color.empty()) l.color = t.color(p.color);
    l.casts_shadow = true;
    return l;
}

Light parse_spot_light(const std::string& text, const std::string& flag) {
    const LightText t(
        text, flag,
        "X,Y,Z,TX,TY,TZ[,CANDELA[,RANGE[,INNER,OUTER]]][:R,G,B] (position and target in "
        "metres, candela, metres or inf, cone angles in degrees, colour)");
    const Parts p = t.split_parts(6, 10);
    if (p.numbers.size() == 9) t.fail_syntax("INNER without OUTER: give both cone angles");
    Light l;
    l.type = LightType::Spot;
    l.position = t.vec(p, 0, "X,Y,Z");
    const glm::vec3 target = t.vec(p, 3, "TX,TY,TZ");
    const glm::vec3 axis = target - l.position;
    const float len = glm::length(axis);
    if (!(len > 0.0f) || !std::isfinite(len))
        t.fail("the target must differ from the position (it gives the spot's direction)");
    l.direction = axis / len;
    l.intensity = p.numbers.size() > 6 ? t.intensity(p.numbers[6]) : kDefaultCandela;
    l.range = p.numbers.size() > 7 ? t.range(p.numbers[7]) : 0.0f;
    if (p.numbers.size() == 10) {
        const float inner = t.value(p.numbers[8], "INNER"), outer = t.value(p.numbers[9], "OUTER");
        if (inner < 0.0f)
            t.fail("inner cone angle " + p.numbers[8] + " must not be negative (degrees)");
        if (outer > 90.0f)
            t.fail("outer cone angle " + p.numbers[9] + " must be at most 90 degrees");
        if (!(inner < outer))
            t.fail("inner cone angle " + p.numbers[8] + " must be less than the outer " +
                   p.numbers[9] + " (degrees)");
        l.inner_cone_angle = glm::radians(inner);
        l.outer_cone_angle = glm::radians(outer);
    }
    if (!p.color.empty()) l.color = t.color(p.color);
    l.casts_shadow = true;
    return l;
}

}  // namespace facet::app
