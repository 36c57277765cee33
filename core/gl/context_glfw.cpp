// Windowed GL 4.5 core context through GLFW 3.3. Without a display there is nothing to open:
// the error says so and points at the headless `facet render`.
#include <cstdlib>
#include <string>

#include "core/gl/gl.h"  // glad first: GLFW must not pull in the system GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/gl/context.h"
#include "core/gl/debug.h"
#include "core/gl/driver_pin.h"
#include "core/log.h"

namespace facet::gl {
namespace {

std::string g_last_glfw_error;
int g_glfw_users = 0;

void on_glfw_error(int code, const char* text) {
    g_last_glfw_error =
        std::string(text ? text : "unknown error") + " (GLFW error " + std::to_string(code) + ")";
}

const char* kHeadlessHint = "; to render without a window use `facet render` (headless)";

bool env_set(const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
}

}  // namespace

WindowContext::WindowContext(const WindowOptions& options) {
    glfwSetErrorCallback(on_glfw_error);
    if (!env_set("DISPLAY") && !env_set("WAYLAND_DISPLAY"))
        throw ContextError(std::string("no display: cannot open a window (DISPLAY is not set)") +
                           kHeadlessHint);
    g_last_glfw_error.clear();
    pin_driver_for_leak_checks();
    if (!glfwInit())
        throw ContextError("cannot open a window: " + g_last_glfw_error + kHeadlessHint);
    ++g_glfw_users;

    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    // The default framebuffer holds display-encoded values written by the final pass; the
    // executor never relies on GL_FRAMEBUFFER_SRGB for it.
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);

    window_ =
        glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string why = g_last_glfw_error;
        if (--g_glfw_users == 0) glfwTerminate();
        throw ContextError("cannot create an OpenGL 4.5 core window: " + why + kHeadlessHint);
    }
    glfwMakeContextCurrent(window_);
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress));
    if (version < GLAD_MAKE_VERSION(4, 5)) {
        glfwDestroyWindow(window_);
        window_ = nullptr;
        if (--g_glfw_users == 0) glfwTerminate();
        throw ContextError("OpenGL 4.5 core is required; the window offers " +
                           std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                           std::to_string(GLAD_VERSION_MINOR(version)) + kHeadlessHint);
    }
    info_.platform = "glfw";
    fill_gl_strings(info_);
    if (options.debug) install_debug_callback();
    set_vsync(options.vsync);
    log::info("window {}x{}: {} | {}", options.width, options.height, info_.renderer,
              info_.version);
}

WindowContext::~WindowContext() {
    if (window_) glfwDestroyWindow(window_);
    if (--g_glfw_users == 0) glfwTerminate();
}

void WindowContext::make_current() {
    glfwMakeContextCurrent(window_);
}

void WindowContext::set_vsync(bool on) {
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(on ? 1 : 0);
}

bool WindowContext::should_close() const {
    return glfwWindowShouldClose(window_) != 0;
}

void WindowContext::swap_buffers() {
    glfwSwapBuffers(window_);
}

void WindowContext::poll_events() {
    glfwPollEvents();
}

void WindowContext::framebuffer_size(int& w, int& h) const {
    glfwGetFramebufferSize(window_, &w, &h);
}

}  // namespace facet::gl
