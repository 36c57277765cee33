#pragma once
// Minimal leveled logging to stderr with "{}" placeholders (GCC 12 has no <format>).
// FACET_LOG=debug|info|warn|error|quiet sets the level (default info).
#include <sstream>
#include <string>
#include <string_view>

namespace facet::log {

enum class Level { Debug = 0, Info = 1, Warn = 2, Error = 3, Quiet = 4 };
Level level();
void set_level(Level l);
void write(Level l, const std::string& message);

namespace detail {
inline void format_to(std::ostringstream& out, std::string_view fmt) {
    out << fmt;
}
template <typename T, typename... Rest>
void format_to(std::ostringstream& out, std::string_view fmt, const T& first, const Rest&... rest) {
    const auto pos = fmt.find("{}");
    if (pos == std::string_view::npos) {
        out << fmt;
        return;
    }
    out << fmt.substr(0, pos) << first;
    format_to(out, fmt.substr(pos + 2), rest...);
}
}  // namespace detail

// format("{} of {}", 1, 2) == "1 of 2"
template <typename... Args> std::string format(std::string_view fmt, const Args&... args) {
    std::ostringstream out;
    detail::format_to(out, fmt, args...);
    return out.str();
}

template <typename... Args> void debug(std::string_view fmt, const Args&... a) {
    if (level() <= Level::Debug) write(Level::Debug, format(fmt, a...));
}
template <typename... Args> void info(std::string_view fmt, const Args&... a) {
    if (level() <= Level::Info) write(Level::Info, format(fmt, a...));
}
template <typename... Args> void warn(std::string_view fmt, const Args&... a) {
    if (level() <= Level::Warn) write(Level::Warn, format(fmt, a...));
}
template <typename... Args> void error(std::string_view fmt, const Args&... a) {
    if (level() <= Level::Error) write(Level::Error, format(fmt, a...));
}

}  // namespace facet::log
