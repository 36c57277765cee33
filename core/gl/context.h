#pragma once
// OpenGL 4.5 core contexts: headless (EGL surfaceless / EGL device) and windowed (GLFW).
#include <memory>
#include <stdexcept>
#include <string>

struct GLFWwindow;

namespace facet::gl {

// Thrown when no usable GL 4.5 context can be created. what() is one line meant for the user.
struct ContextError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct ContextInfo {
    std::string platform;  // "egl-surfaceless", "egl-device", "glfw"
    std::string vendor, renderer, version;
};

class Context {
public:
    virtual ~Context() = default;
    virtual void make_current() = 0;
    // Unbinds it from the calling thread, so that another thread can make it current (`render`
    // creates its context on a helper thread while the model loads).
    virtual void release_current() {}
    const ContextInfo& info() const { return info_; }

protected:
    ContextInfo info_;
};

// Fills vendor/renderer/version from the current context.
void fill_gl_strings(ContextInfo& info);

struct HeadlessOptions {
    bool debug = true;  // request a debug context and install the KHR_debug callback
};

// Tries EGL_EXT_platform_device (real GPUs, e.g. NVIDIA) first when FACET_EGL_PLATFORM=device,
// otherwise Mesa's surfaceless platform, then the other. Throws ContextError on failure.
std::unique_ptr<Context> create_headless_context(const HeadlessOptions& options = {});

struct WindowOptions {
    int width = 1280, height = 720;
    std::string title = "Facet";
    bool vsync = true;
    bool debug = true;
    bool visible = true;
};

class WindowContext : public Context {
public:
    // Throws ContextError (e.g. no display: the message suggests `facet render`).
    explicit WindowContext(const WindowOptions& options);
    ~WindowContext() override;
    void make_current() override;
    GLFWwindow* window() const { return window_; }
    void set_vsync(bool on);
    bool should_close() const;
    void swap_buffers();
    void poll_events();  // glfwPollEvents (input callbacks run from here)
    void framebuffer_size(int& w, int& h) const;

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace facet::gl
