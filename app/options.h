#pragma once
// Command-line parsing for the host's commands. Each command declares its options once in a
// CommandSpec; the parser and `--help` both read that table, so the help cannot drift from
// what is accepted. Values are parsed by the typed helpers below, which throw
// CliError(exit 2) with a message naming the flag, what was expected and what was given.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/scene.h"
#include "graph/resource.h"

namespace facet::app {

struct OptionSpec {
    std::string name;     // "--scene"
    std::string metavar;  // "PATH"; empty for a switch without a value
    std::string help;     // one line
    bool repeatable = false;
};

struct CommandSpec {
    std::string name;                      // "render"
    std::string summary;                   // one line, for `facet --help`
    std::vector<std::string> synopsis;     // usage lines after "facet "
    std::vector<std::string> positionals;  // names of required positionals, e.g. "PIPELINE"
    std::size_t optional_positionals = 0;  // how many of the trailing positionals may be missing
    std::vector<OptionSpec> options;
    std::string notes;  // free text printed after the option list

    const OptionSpec* find(const std::string& option) const;
};

class ParsedArgs {
public:
    bool help = false;
    std::vector<std::string> positionals;

    bool has(const std::string& option) const { return values_.count(option) != 0; }
    // The value of a non-repeatable option (nullopt when absent).
    std::optional<std::string> get(const std::string& option) const;
    std::string get_or(const std::string& option, const std::string& fallback) const;
    // Every value of a repeatable option, in command-line order.
    std::vector<std::string> all(const std::string& option) const;
    void add(const std::string& option, const std::string& value) {
        values_[option].push_back(value);
    }

private:
    std::map<std::string, std::vector<std::string>> values_;
};

// Accepts `--opt VALUE`, `--opt=VALUE`, switches, `-h`/`--help` anywhere and `--` to end
// options. Throws CliError(2): unknown option (with "did you mean"), missing value, a value for
// a switch, a non-repeatable option given twice, missing or extra positionals.
ParsedArgs parse_args(const CommandSpec& spec, const std::vector<std::string>& args);

// The `facet CMD --help` text.
std::string format_help(const CommandSpec& spec);

// The closest candidate by edit distance, or "" when nothing is close.
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

// ---- typed values (each throws CliError(2) naming `flag`) ----

inline constexpr int kMaxRenderEdge = 16384;

// "WxH", each edge 1..16384.
graph::Extent parse_size(const std::string& text, const std::string& flag);
// A whole number in [min, max].
int parse_int(const std::string& text, const std::string& flag, int min, int max);
// One finite number.
float parse_float(const std::string& text, const std::string& flag);
// `text` cut at every `sep`, empty parts kept ("a,,b" → "a", "", "b"; "" → one empty part).
std::vector<std::string> split(const std::string& text, char sep);
// Comma-separated finite numbers; their count must lie in [min_count, max_count].
std::vector<float> parse_floats(const std::string& text, const std::string& flag,
                                std::size_t min_count, std::size_t max_count,
                                const std::string& expected);

struct OrbitArg {
    float yaw_deg = 0, pitch_deg = 0;
    std::optional<float> distance_radii;  // default: the host's framing distance
};
OrbitArg parse_orbit(const std::string& text, const std::string& flag);

struct LightArg {
    float azimuth_deg = 0, elevation_deg = 45, lux = 3;
    glm::vec3 color{1.0f};
};
LightArg parse_light(const std::string& text, const std::string& flag);

// --point-light X,Y,Z[,CANDELA[,RANGE]][:R,G,B]: position (metres), intensity (candela,
// default kDefaultCandela), range (metres, > 0, or "inf": unlimited, the default), linear
// colour after a colon. A shadow-casting point light.
inline constexpr float kDefaultCandela = 10.0f;
Light parse_point_light(const std::string& text, const std::string& flag);
// --spot-light X,Y,Z,TX,TY,TZ[,CANDELA[,RANGE[,INNER,OUTER]]][:R,G,B]: position, the point it
// aims at, intensity, range as for a point light, cone angles from the axis in degrees
// (0 <= INNER < OUTER <= 90; default 0 and 45, the glTF defaults).
Light parse_spot_light(const std::string& text, const std::string& flag);

// "KEY=VALUE" with both non-empty.
std::pair<std::string, std::string>
parse_key_value(const std::string& text, const std::string& flag, const std::string& expected);

}  // namespace facet::app
