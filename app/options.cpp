#include "app/options.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "app/errors.h"

namespace facet::app {

const OptionSpec* CommandSpec::find(const std::string& option) const {
    for (const auto& o : options)
        if (o.name == option) return &o;
    return nullptr;
}

std::optional<std::string> ParsedArgs::get(const std::string& option) const {
    auto it = values_.find(option);
    if (it == values_.end() || it->second.empty()) return std::nullopt;
    return it->second.back();
}

std::string ParsedArgs::get_or(const std::string& option, const std::string& fallback) const {
    auto v = get(option);
    return v ? *v : fallback;
}

std::vector<std::string> ParsedArgs::all(const std::string& option) const {
    auto it = values_.find(option);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] =
                std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1] ? 1u : 0u)});
            diag = up;
        }
    }
    return row[b.size()];
}

std::string command_prefix(const CommandSpec& spec) {
    return "facet " + spec.name;
}

}  // namespace

std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const auto& c : candidates) {
        const std::size_t d = edit_distance(word, c);
        if (d < best_d) {
            best_d = d;
            best = c;
        }
    }
    return best;
}

ParsedArgs parse_args(const CommandSpec& spec, const std::vector<std::string>& args) {
    ParsedArgs parsed;
    // --help wins over everything else on the line (even a typo next to it).
    for (const auto& a : args) {
        if (a == "--") break;
        if (a == "-h" || a == "--help") {
            parsed.help = true;
            return parsed;
        }
    }
    bool options_done = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (options_done || a.size() < 2 || a[0] != '-') {
            // "-" alone is a positional (no command reads stdin, but say so through the usage).
            parsed.positionals.push_back(a);
            continue;
        }
        if (a == "--") {
            options_done = true;
            continue;
        }
        std::string name = a, value;
        bool inline_value = false;
        if (auto eq = a.find('='); eq != std::string::npos) {
            name = a.substr(0, eq);
            value = a.substr(eq + 1);
            inline_value = true;
        }
        const OptionSpec* opt = spec.find(name);
        if (!opt) {
            std::vector<std::string> names;
            for (const auto& o : spec.options)
                names.push_back(o.name);
            std::string msg = "unknown option '" + name + "'";
            if (auto c = closest(name, names); !c.empty()) msg += " (did you mean '" + c + "'?)";
            msg += "; see '" + command_prefix(spec) + " --help'";
            throw input_error(msg);
        }
        if (opt->metavar.empty()) {
            if (inline_value) throw input_error(name + " takes no value (got '" + value + "')");
            value = "true";
        } else if (!inline_value) {
            if (i + 1 >= args.size())
                throw input_error(name + " needs a value: " + name + " " + opt->metavar);
            value = args[++i];
        }
        if (!opt->repeatable && parsed.has(name)) throw input_error(name + " given more than once");
        parsed.add(name, value);
    }
    const std::size_t required = spec.positionals.size() - spec.optional_positionals;
    if (parsed.positionals.size() < required)
        throw input_error("missing " + spec.positionals[parsed.positionals.size()] +
                          "; usage: " + "facet " + spec.synopsis.front());
    if (parsed.positionals.size() > spec.positionals.size())
        throw input_error("unexpected argument '" + parsed.positionals[spec.positionals.size()] +
                          "'; see '" + command_prefix(spec) + " --help'");
    return parsed;
}

std::string format_help(const CommandSpec& spec) {
    std::ostringstream out;
    for (std::size_t i = 0; i < spec.synopsis.size(); ++i)
        // A synopsis line that starts with a space continues the one above (aligned by its
        // author); any other line is another form of the command.
        out << (i == 0                              ? "usage: facet "
                : spec.synopsis[i].starts_with(' ') ? "       "
                                                    : "       facet ")
            << spec.synopsis[i] << "\n";
    out << "\n" << spec.summary << "\n";
    if (!spec.options.empty()) {
        out << "\noptions:\n";
        std::size_t width = 0;
        auto label = [](const OptionSpec& o) {
            return o.metavar.empty() ? o.name : o.name + " " + o.metavar;
        };
        for (const auto& o : spec.options)
            width = std::max(width, label(o).size());
        width = std::min<std::size_t>(width, 30);
        for (const auto& o : spec.options) {
            std::string l = label(o);
            out << "  " << l;
            if (l.size() > width)
                out << "\n  " << std::string(width, ' ');
            else
                out << std::string(width - l.size(), ' ');
            out << "  " << o.help << (o.repeatable ? " (repeatable)" : "") << "\n";
        }
        out << "  "
            << "-h, --help" << std::string(width > 10 ? width - 10 : 0, ' ')
            << "  show this help\n";
    }
    if (!spec.notes.empty()) out << "\n" << spec.notes;
    if (!spec.notes.empty() && spec.notes.back() != '\n') out << "\n";
    return out.str();
}

// ---- typed values ----

namespace {

bool parse_number(const std::string& text, double& out) {
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) return false;
    out = v;
    return true;
}

}  // namespace

std::vector<std::string> split(const std::string& text, char sep) {
    std::vector<std::string> parts;
    std::string cur;
    for (char c : text) {
        if (c == sep) {
            parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    parts.push_back(cur);
    return parts;
}

graph::Extent parse_size(const std::string& text, const std::string& flag) {
    const auto x = text.find_first_of("xX");
    double w = 0, h = 0;
    if (x == std::string::npos || !parse_number(text.substr(0, x), w) ||
        !parse_number(text.substr(x + 1), h) || w != std::floor(w) || h != std::floor(h) ||
        text.find_first_of(".eE+-") != std::string::npos)
        throw input_error(flag + ": expected WIDTHxHEIGHT in pixels (e.g. 1280x720), got '" + text +
                          "'");
    if (w < 1 || h < 1 || w > kMaxRenderEdge || h > kMaxRenderEdge)
        throw input_error(flag + " " + text + ": width and height must each be between 1 and " +
                          std::to_string(kMaxRenderEdge) + " pixels");
    return {int(w), int(h)};
}

int parse_int(const std::string& text, const std::string& flag, int min, int max) {
    double v = 0;
    if (!parse_number(text, v) || v != std::floor(v) ||
        text.find_first_of(".eE") != std::string::npos)
        throw input_error(flag + ": expected a whole number, got '" + text + "'");
    if (v < min || v > max)
        throw input_error(flag + " " + text + ": must be between " + std::to_string(min) + " and " +
                          std::to_string(max));
    return int(v);
}

float parse_float(const std::string& text, const std::string& flag) {
    double v = 0;
    if (!parse_number(text, v)) throw input_error(flag + ": expected a number, got '" + text + "'");
    return float(v);
}

std::vector<float> parse_floats(const std::string& text, const std::string& flag,
                                std::size_t min_count, std::size_t max_count,
                                const std::string& expected) {
    const auto parts = split(text, ',');
    std::vector<float> values;
    for (const auto& p : parts) {
        double v = 0;
        if (!parse_number(p, v))
            throw input_error(flag + ": expected " + expected + ", got '" + text + "' ('" + p +
                              "' is not a number)");
        values.push_back(float(v));
    }
    if (values.size() < min_count || values.size() > max_count)
        throw input_error(flag + ": expected " + expected + ", got " +
                          std::to_string(values.size()) + " number" +
                          (values.size() == 1 ? "" : "s") + " in '" + text + "'");
    return values;
}

OrbitArg parse_orbit(const std::string& text, const std::string& flag) {
    const auto v = parse_floats(text, flag, 2, 3, "YAW,PITCH[,DISTANCE] (degrees, degrees, radii)");
    OrbitArg o{v[0], v[1], std::nullopt};
    if (o.pitch_deg < -89.9f || o.pitch_deg > 89.9f)
        throw input_error(flag + " " + text +
                          ": pitch must lie strictly between -90 and 90 degrees");
    if (v.size() == 3) {
        if (v[2] <= 0.0f)
            throw input_error(flag + " " + text +
                              ": distance must be positive (bounding-sphere radii)");
        o.distance_radii = v[2];
    }
    return o;
}

LightArg parse_light(const std::string& text, const std::string& flag) {
    const auto v = parse_floats(text, flag, 3, 6,
                                "AZIMUTH,ELEVATION,LUX[,R,G,B] (degrees, degrees, lux, colour)");
    if (v.size() != 3 && v.size() != 6)
        throw input_error(flag +
                          ": expected AZIMUTH,ELEVATION,LUX or AZIMUTH,ELEVATION,LUX,R,G,B, "
                          "got '" +
                          text + "'");
    LightArg l{v[0], v[1], v[2], glm::vec3(1.0f)};
    if (l.elevation_deg < -90.0f || l.elevation_deg > 90.0f)
        throw input_error(flag + " " + text + ": elevation must be between -90 and 90 degrees");
    if (l.lux < 0.0f)
        throw input_error(flag + " " + text + ": intensity (lux) must not be negative");
    if (v.size() == 6) {
        l.color = {v[3], v[4], v[5]};
        if (v[3] < 0 || v[4] < 0 || v[5] < 0)
            throw input_error(flag + " " + text + ": colour components must not be negative");
    }
    return l;
}

std::pair<std::string, std::string>
parse_key_value(const std::string& text, const std::string& flag, const std::string& expected) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw input_error(flag + ": expected " + expected + ", got '" + text + "'");
    return {text.substr(0, eq), text.substr(eq + 1)};
}

}  // namespace facet::app
