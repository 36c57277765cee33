// KHR_debug routing: every message goes to the log with the pass (debug group) it came from;
// errors are counted so tests can assert that none happened.
#include "core/gl/debug.h"

#include <atomic>
#include <cstdio>
#include <deque>
#include <mutex>

#include "core/gl/context.h"
#include "core/gl/gl.h"
#include "core/log.h"

namespace facet::gl {
namespace {

std::atomic<std::uint64_t> g_errors{0};
std::mutex g_mutex;
std::deque<DebugMessage> g_recent;
std::function<void(const DebugMessage&)> g_sink;
std::vector<std::string> g_scopes;  // debug group stack (GL is single-threaded here)
const std::string kEmpty;
bool g_debug_active = false;

const char* type_name(GLenum type) {
    switch (type) {
    case GL_DEBUG_TYPE_ERROR:
        return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR:
        return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR:
        return "undefined-behaviour";
    case GL_DEBUG_TYPE_PORTABILITY:
        return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE:
        return "performance";
    case GL_DEBUG_TYPE_MARKER:
        return "marker";
    default:
        return "other";
    }
}

void GLAPIENTRY on_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                           const GLchar* message, const void* /*user*/) {
    if (type == GL_DEBUG_TYPE_PUSH_GROUP || type == GL_DEBUG_TYPE_POP_GROUP) return;
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    // Mesa repeats shader compile/link logs here as "errors"; they are not GL API errors and
    // reach the user as a gl::ShaderError naming file:line instead.
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) {
        log::debug("GL shader compiler: {}",
                   std::string_view(message, length < 0 ? std::char_traits<char>::length(message)
                                                        : std::size_t(length)));
        return;
    }
    DebugMessage m;
    m.type = type;
    m.severity = severity;
    m.id = id;
    m.is_error = type == GL_DEBUG_TYPE_ERROR || type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR;
    m.scope = current_scope();
    m.text.assign(message,
                  length < 0 ? std::char_traits<char>::length(message) : std::size_t(length));
    std::string where = m.scope.empty() ? "" : " in pass '" + m.scope + "'";
    if (m.is_error) {
        ++g_errors;
        log::error("GL {}{}: {}", type_name(type), where, m.text);
    } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
        log::warn("GL {}{}: {}", type_name(type), where, m.text);
    } else {
        log::debug("GL {}{}: {}", type_name(type), where, m.text);
    }
    std::lock_guard lock(g_mutex);
    if (m.is_error) {
        g_recent.push_back(m);
        if (g_recent.size() > 32) g_recent.pop_front();
    }
    if (g_sink) g_sink(m);
}

}  // namespace

void install_debug_callback() {
    if (!GLAD_GL_KHR_debug && !GLAD_GL_VERSION_4_3) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_message, nullptr);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    g_debug_active = true;
}

bool debug_output_active() {
    return g_debug_active;
}

void report_error(std::string_view scope, std::string text) {
    DebugMessage m;
    m.type = GL_DEBUG_TYPE_ERROR;
    m.severity = GL_DEBUG_SEVERITY_HIGH;
    m.is_error = true;
    m.scope = scope.empty() ? current_scope() : std::string(scope);
    m.text = std::move(text);
    ++g_errors;
    log::error("GL error{}: {}", m.scope.empty() ? "" : " in pass '" + m.scope + "'", m.text);
    std::lock_guard lock(g_mutex);
    g_recent.push_back(m);
    if (g_recent.size() > 32) g_recent.pop_front();
    if (g_sink) g_sink(m);
}

int drain_errors(std::string_view scope) {
    int n = 0;
    for (GLenum e = glGetError(); e != GL_NO_ERROR && n < 64; e = glGetError()) {
        ++n;
        if (g_debug_active) continue;  // the callback has already counted and logged it
        char buf[16];
        std::snprintf(buf, sizeof buf, "%04X", unsigned(e));
        report_error(scope, log::format("glGetError() = 0x{}", std::string(buf)));
    }
    return n;
}

std::uint64_t error_count() {
    return g_errors.load();
}
void reset_error_count() {
    g_errors = 0;
    std::lock_guard lock(g_mutex);
    g_recent.clear();
}
std::vector<DebugMessage> recent_errors() {
    std::lock_guard lock(g_mutex);
    return {g_recent.begin(), g_recent.end()};
}
void set_debug_sink(std::function<void(const DebugMessage&)> sink) {
    std::lock_guard lock(g_mutex);
    g_sink = std::move(sink);
}

DebugGroup::DebugGroup(std::string_view name) {
    g_scopes.emplace_back(name);
    if (glPushDebugGroup)
        glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, GLsizei(name.size()), name.data());
}
DebugGroup::~DebugGroup() {
    if (glPopDebugGroup) glPopDebugGroup();
    g_scopes.pop_back();
}
const std::string& current_scope() {
    return g_scopes.empty() ? kEmpty : g_scopes.back();
}

void label(unsigned identifier, unsigned name, std::string_view text) {
    if (glObjectLabel && name != 0)
        glObjectLabel(identifier, name, GLsizei(text.size()), text.data());
}

void fill_gl_strings(ContextInfo& info) {
    auto str = [](GLenum e) {
        const GLubyte* s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
    };
    info.vendor = str(GL_VENDOR);
    info.renderer = str(GL_RENDERER);
    info.version = str(GL_VERSION);
}

}  // namespace facet::gl
