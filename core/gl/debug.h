#pragma once
// KHR_debug: GL messages go to the log, tagged with the pass that was running, and errors are
// counted so tests can fail on any GL error.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace facet::gl {

struct DebugMessage {
    unsigned type = 0, severity = 0, id = 0;
    bool is_error = false;  // GL_DEBUG_TYPE_ERROR (or a GL error found by glGetError)
    std::string scope;      // the innermost debug group (a pass instance name) when it arrived
    std::string text;
};

// Enables synchronous debug output and installs Facet's callback on the current context.
void install_debug_callback();

// Number of GL errors seen since start (or since reset_error_count()).
std::uint64_t error_count();
void reset_error_count();
// The most recent error messages (bounded), for test failure output.
std::vector<DebugMessage> recent_errors();
// Drains glGetError(). Errors that the debug callback has not already reported (no KHR_debug,
// or a context made without debug output) are counted, logged and recorded with `scope`.
// Returns the number of error flags drained.
int drain_errors(std::string_view scope);
// Counts, logs and records an error Facet found itself (a broken state contract, say) like a GL
// error, so that tests fail on it; `scope` names the pass.
void report_error(std::string_view scope, std::string text);
// True once install_debug_callback() enabled KHR_debug output on the current context.
bool debug_output_active();

// Optional extra sink (the viewer's panel); messages still go to the log.
void set_debug_sink(std::function<void(const DebugMessage&)> sink);

// RAII debug group: names the commands inside it in RenderDoc and tags GL errors with `name`.
class DebugGroup {
public:
    explicit DebugGroup(std::string_view name);
    ~DebugGroup();
    DebugGroup(const DebugGroup&) = delete;
    DebugGroup& operator=(const DebugGroup&) = delete;
};

// Innermost active debug group's name ("" outside any).
const std::string& current_scope();

// Object labels (glObjectLabel), no-ops when KHR_debug is missing.
void label(unsigned identifier, unsigned name, std::string_view text);

}  // namespace facet::gl
