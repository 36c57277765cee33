#pragma once
// How the host reports failure: every command error is a CliError carrying its exit code, so
// one place (run_cli) prints it to stderr and returns the code. 2 = bad input (flags, values,
// unreadable files, pipeline errors), 1 = runtime failure (no GL context, a shader that fails).
#include <stdexcept>
#include <string>
#include <vector>

namespace facet::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitBadInput = 2;

struct CliError : std::runtime_error {
    CliError(int code, const std::string& message, std::vector<std::string> detail_lines = {})
        : std::runtime_error(message), exit_code(code), details(std::move(detail_lines)) {}
    int exit_code;
    // Printed verbatim after the message, one per line (e.g. every Diagnostic::format()).
    std::vector<std::string> details;
};

inline CliError input_error(const std::string& message, std::vector<std::string> details = {}) {
    return CliError(kExitBadInput, message, std::move(details));
}
inline CliError runtime_error(const std::string& message, std::vector<std::string> details = {}) {
    return CliError(kExitRuntime, message, std::move(details));
}

}  // namespace facet::app
