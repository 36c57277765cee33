// Headless GL 4.5 core through EGL: Mesa's surfaceless platform (llvmpipe here) or the EGL
// device platform (NVIDIA and other GPUs without a display). EGL itself is loaded by glad at
// run time, so a machine without libEGL gets a ContextError instead of a loader failure.
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string>

#include <glad/egl.h>

#include "core/gl/context.h"
#include "core/gl/debug.h"
#include "core/gl/driver_pin.h"
#include "core/gl/gl.h"

namespace facet::gl {
namespace {

// EGL displays are process-wide and not reference-counted: eglGetPlatformDisplay gives every
// caller the same handle, and one eglTerminate invalidates every context on it. Two Contexts
// alive at once (a test's shared context and a Host's own) would break each other, so each
// Context holds a use of its display and the last one to go terminates it.
std::mutex display_uses_mutex;
std::map<EGLDisplay, int> display_uses;

void acquire_display(EGLDisplay d) {
    std::lock_guard lock(display_uses_mutex);
    ++display_uses[d];
}

void release_display(EGLDisplay d) {
    std::lock_guard lock(display_uses_mutex);
    auto it = display_uses.find(d);
    if (it == display_uses.end() || --it->second > 0) return;
    display_uses.erase(it);
    eglTerminate(d);
}

bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

class EglContext final : public Context {
public:
    EglContext(EGLDisplay display, EGLContext context, std::string platform)
        : display_(display), context_(context) {
        info_.platform = std::move(platform);
    }
    ~EglContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        release_display(display_);
    }
    void make_current() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
    }
    void release_current() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    void query_strings() { fill_gl_strings(info_); }

private:
    EGLDisplay display_;
    EGLContext context_;
};

EGLDisplay open_display(const std::string& platform, const char* client_ext) {
    if (platform == "surfaceless") {
        if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless")) return EGL_NO_DISPLAY;
        return eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                        nullptr);
    }
    // EGL_EXT_platform_device: the first device that gives a display.
    if (!has_extension(client_ext, "EGL_EXT_platform_device") || !eglQueryDevicesEXT)
        return EGL_NO_DISPLAY;
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!eglQueryDevicesEXT(16, devices, &count)) return EGL_NO_DISPLAY;
    for (EGLint i = 0; i < count; ++i) {
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (d != EGL_NO_DISPLAY) {
            EGLint major, minor;
            if (eglInitialize(d, &major, &minor)) return d;
        }
    }
    return EGL_NO_DISPLAY;
}

}  // namespace

std::unique_ptr<Context> create_headless_context(const HeadlessOptions& options) {
    pin_driver_for_leak_checks();
    // First load: client extensions and eglGetPlatformDisplayEXT need no display.
    if (!gladLoaderLoadEGL(EGL_NO_DISPLAY))
        throw ContextError(
            "no EGL: could not load libEGL (install libegl1 and Mesa: scripts/install-deps.sh)");
    const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);

    const char* env = std::getenv("FACET_EGL_PLATFORM");
    std::string first = env && std::string(env) == "device" ? "device" : "surfaceless";
    std::string second = first == "device" ? "surfaceless" : "device";

    std::string last_error;
    for (const std::string& platform : {first, second}) {
        EGLDisplay display = open_display(platform, client_ext);
        if (display == EGL_NO_DISPLAY) {
            last_error += " [" + platform + ": no display]";
            continue;
        }
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display, &major, &minor)) {
            last_error += " [" + platform + ": eglInitialize failed]";
            continue;
        }
        acquire_display(display);
        // Reload with the display so display extensions resolve.
        gladLoaderLoadEGL(display);
        if (!eglBindAPI(EGL_OPENGL_API)) {
            last_error += " [" + platform + ": no desktop OpenGL API]";
            release_display(display);
            continue;
        }
        const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                  4,
                                  EGL_CONTEXT_MINOR_VERSION,
                                  5,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_CONTEXT_OPENGL_DEBUG,
                                  options.debug ? EGL_TRUE : EGL_FALSE,
                                  EGL_NONE};
        EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
        if (context == EGL_NO_CONTEXT) {
            last_error += " [" + platform + ": no OpenGL 4.5 core context]";
            release_display(display);
            continue;
        }
        if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
            last_error += " [" + platform + ": eglMakeCurrent failed]";
            eglDestroyContext(display, context);
            release_display(display);
            continue;
        }
        auto ctx = std::make_unique<EglContext>(display, context, "egl-" + platform);
        int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress));
        if (version < GLAD_MAKE_VERSION(4, 5))
            throw ContextError("OpenGL 4.5 core is required; the EGL context offers " +
                               std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                               std::to_string(GLAD_VERSION_MINOR(version)));
        ctx->query_strings();
        if (options.debug) install_debug_callback();
        return ctx;
    }
    throw ContextError("no headless OpenGL 4.5 context:" + last_error);
}

}  // namespace facet::gl
