// `facet view`: the interactive window. A Host renders the pipeline into its output texture,
// which is blitted to the window; the ImGui panel draws on top. Orbit / fly camera, drag and
// drop of models and maps, window resize → recompile for the new screen size, and hot reload
// of the pipeline file and shaders.
#include <chrono>
#include <memory>
#include <thread>

#include "core/gl/gl.h"  // glad before GLFW
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "backends/imgui_impl_glfw.h"
#include "backends/imgui_impl_opengl3.h"

#include "app/camera_control.h"
#include "app/cli.h"
#include "app/command_util.h"
#include "app/commands.h"
#include "app/desc_edit.h"
#include "app/errors.h"
#include "app/host.h"
#include "app/motion_policy.h"
#include "app/panel.h"
#include "app/present.h"
#include "core/log.h"

namespace facet::app {

const CommandSpec& view_spec() {
    static const CommandSpec spec = [] {
        CommandSpec s;
        s.name = "view";
        s.summary =
            "Open a window (GLFW) with the live pipeline: orbit / fly camera, a panel built\n"
            "from the declared pass parameters, hot reload of the pipeline file and shaders.";
        s.synopsis = {
            "view [--scene PATH] [--pipeline PATH] [--size WxH] [--set PASS.PARAM=VALUE]...",
            "           [--disable PASS]... [--camera N] [--orbit YAW,PITCH[,DIST]]",
            "           [--light AZIMUTH,ELEVATION,LUX[,R,G,B]]... [--map SLOT=PATH]... [--flip-v]",
            "           [--point-light X,Y,Z[,CD[,RANGE]][:R,G,B]]...",
            "           [--spot-light X,Y,Z,TX,TY,TZ[,CD[,RANGE[,IN,OUT]]][:R,G,B]]...",
            "           [--frames N --screenshot FILE.png] [--screenshot-ui FILE.png]"};
        add_scene_options(s.options);
        add_pipeline_options(s.options);
        s.options.push_back({"--size", "WxH", "window size in pixels (default 1280x720)"});
        s.options.push_back({"--frames", "N", "render N frames, then exit (automated runs)"});
        s.options.push_back(
            {"--screenshot", "FILE.png", "with --frames: save the last frame (without the panel)"});
        s.options.push_back(
            {"--screenshot-ui", "FILE.png", "with --frames: save the last frame with the panel"});
        s.options.push_back({"--no-vsync", "", "do not wait for the display's refresh"});
        s.options.push_back({"--no-panel", "", "start with the panel hidden (H toggles it)"});
        s.options.push_back({"--motion-target", "MS",
                             "while the camera moves, lower the resolution to stay near MS per "
                             "frame (default 66; 0 = always full quality)"});
        s.options.push_back({"--spin", "DEG",
                             "orbit the camera by DEG degrees per frame (demos; with --frames, "
                             "measures the moving-camera frames)"});
        s.options.push_back({"--motion-disable", "PASS",
                             "also switch PASS off while the camera moves (repeatable)"});
        add_debug_options(s.options);
        s.notes =
            "Controls: orbit - left drag rotate, right drag or shift+left drag pan, wheel zoom,\n"
            "F frame the scene; Tab toggles fly mode - WASD move, Q/E down/up, drag to look,\n"
            "wheel changes the speed; H hides the panel; Esc quits. Drop a model file on the\n"
            "window to load it, or an image to use it as the panel's selected map.\n"
            "Saving a pipeline or shader file reloads it; errors show in the panel while the last\n"
            "good pipeline keeps rendering. Needs a display; use 'facet render' without one.\n"
            "While the camera moves, frames slower than --motion-target render at a lower\n"
            "resolution (steps of about half the pixels, down to 1/8 per axis); the full frame\n"
            "returns 0.3 s after the camera stops. The panel's Timing section switches it.\n";
        return s;
    }();
    return spec;
}

namespace {

// Input the GLFW callbacks collect between frames (the callbacks chain with ImGui's).
struct InputQueue {
    double scroll = 0.0;
    std::vector<std::string> drops;
    std::vector<int> keys;  // pressed this frame
};
InputQueue* g_input = nullptr;

void on_scroll(GLFWwindow*, double, double dy) {
    if (g_input) g_input->scroll += dy;
}
void on_drop(GLFWwindow*, int count, const char** paths) {
    if (!g_input) return;
    for (int i = 0; i < count; ++i)
        g_input->drops.emplace_back(paths[i]);
}
void on_key(GLFWwindow*, int key, int, int action, int) {
    if (g_input && action == GLFW_PRESS) g_input->keys.push_back(key);
}

// ImGui's lifetime, tied to the window (shut down before the context goes).
struct ImGuiSession {
    explicit ImGuiSession(GLFWwindow* window) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 450");
    }
    ~ImGuiSession() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;
};

}  // namespace

int cmd_view(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    (void)err;
    const CommandSpec& spec = view_spec();
    const ParsedArgs a = parse_args(spec, args);
    if (a.help) {
        out << format_help(spec);
        return kExitOk;
    }
    HostConfig config;
    config.scene = scene_setup_from(a);
    config.pipeline = pipeline_setup_from(a);
    if (auto s = a.get("--size")) config.screen = parse_size(*s, "--size");
    const int frames =
        a.has("--frames") ? parse_int(*a.get("--frames"), "--frames", 1, 1000000) : 0;
    MotionPolicy motion;
    if (auto t = a.get("--motion-target")) {
        motion.target_ms = double(parse_int(*t, "--motion-target", 0, 100000));
        motion.enabled = motion.target_ms > 0.0;
    }
    motion.disable = a.all("--motion-disable");
    const float spin_deg = a.has("--spin") ? parse_float(*a.get("--spin"), "--spin") : 0.0f;
    const std::string screenshot = a.get_or("--screenshot", "");
    const std::string screenshot_ui = a.get_or("--screenshot-ui", "");
    for (const char* flag : {"--screenshot", "--screenshot-ui"}) {
        if (a.has(flag) && frames == 0)
            throw input_error(std::string(flag) + " needs --frames N (which frame to save)");
        if (a.has(flag) && a.get(flag)->empty())
            throw input_error(std::string(flag) + ": empty path");
    }

    gl::WindowOptions wo;
    wo.width = config.screen.width;
    wo.height = config.screen.height;
    wo.title = "Facet - " +
               (config.scene.path.empty() ? std::string("built-in scene") : config.scene.path);
    wo.vsync = !a.has("--no-vsync") && frames == 0;

    // Order matters for destruction: window (context) outlives everything that holds GL names.
    std::unique_ptr<gl::WindowContext> window;
    Host host(std::move(config));  // bad scene / pipeline → exit 2 before a window opens
    for (const auto& name : motion.disable)
        if (find_pass(host.desc(), name) < 0)
            throw input_error("--motion-disable " + name +
                              ": the pipeline has no pass of that name");
    try {
        window = std::make_unique<gl::WindowContext>(wo);
    } catch (const gl::ContextError& e) {
        throw runtime_error(e.what());
    }
    GLFWwindow* win = window->window();
    int fb_w = 0, fb_h = 0;
    window->framebuffer_size(fb_w, fb_h);
    if (fb_w > 0 && fb_h > 0) host.resize({fb_w, fb_h});
    host.start_gpu();

    InputQueue input;
    g_input = &input;
    struct ResetInput {
        ~ResetInput() { g_input = nullptr; }
    } reset_input;
    // Ours first: ImGui's backend chains to the callbacks installed before it.
    glfwSetScrollCallback(win, on_scroll);
    glfwSetDropCallback(win, on_drop);
    glfwSetKeyCallback(win, on_key);

    auto presenter = std::make_unique<Presenter>();
    ImGuiSession imgui(win);
    CameraController camera;
    camera.reset(host.camera(), host.scene().bounds);
    MotionGovernor governor(std::move(motion));
    MotionTimings timings;
    MotionState shown;
    double last_frame_ms = 0.0;
    Panel panel(host, camera);
    bool show_panel = !a.has("--no-panel");

    double last_time = glfwGetTime(), last_poll = last_time, smoothed_ms = 16.0;
    double last_x = 0, last_y = 0;
    glfwGetCursorPos(win, &last_x, &last_y);
    bool dragging = false;
    int frame = 0;
    while (!window->should_close()) {
        window->poll_events();
        const double now = glfwGetTime();
        const double dt = now - last_time;
        last_time = now;
        smoothed_ms += (dt * 1000.0 - smoothed_ms) * 0.05;
        last_frame_ms = dt * 1000.0;

        ImGuiIO& io = ImGui::GetIO();
        // ---- files dropped on the window ----
        for (const auto& path : input.drops)
            panel.open_file(path);
        input.drops.clear();

        // ---- keys ----
        if (!io.WantCaptureKeyboard) {
            for (int key : input.keys) {
                if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(win, GLFW_TRUE);
                if (key == GLFW_KEY_F) camera.frame(host.scene().bounds);
                if (key == GLFW_KEY_H) show_panel = !show_panel;
                if (key == GLFW_KEY_TAB)
                    camera.set_mode(camera.mode() == CameraController::Mode::Orbit
                                        ? CameraController::Mode::Fly
                                        : CameraController::Mode::Orbit);
            }
            if (camera.mode() == CameraController::Mode::Fly) {
                auto down = [&](int k) { return glfwGetKey(win, k) == GLFW_PRESS ? 1.0f : 0.0f; };
                const glm::vec3 move(down(GLFW_KEY_D) - down(GLFW_KEY_A),
                                     down(GLFW_KEY_E) - down(GLFW_KEY_Q),
                                     down(GLFW_KEY_W) - down(GLFW_KEY_S));
                if (move != glm::vec3(0.0f)) {
                    const float boost =
                        glfwGetKey(win, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ? 4.0f : 1.0f;
                    camera.fly(move, float(dt) * boost, 0.0f, 0.0f);
                }
            }
        }
        input.keys.clear();

        // ---- mouse ----
        double x = 0, y = 0;
        glfwGetCursorPos(win, &x, &y);
        const float dx = float(x - last_x), dy = float(y - last_y);
        last_x = x;
        last_y = y;
        const bool left = glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        const bool right = glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
        if (!left && !right)
            dragging = false;
        else if (!dragging && !io.WantCaptureMouse)
            dragging = true;
        if (dragging && (dx != 0.0f || dy != 0.0f)) {
            const bool shift = glfwGetKey(win, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                               glfwGetKey(win, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
            if (camera.mode() == CameraController::Mode::Fly)
                camera.fly({}, 0.0f, dx, dy);
            else if (right || shift)
                camera.pan(dx, dy, float(std::max(fb_h, 1)));
            else
                camera.rotate(dx, dy);
        }
        if (input.scroll != 0.0 && !io.WantCaptureMouse) {
            camera.zoom(float(input.scroll));
        }
        input.scroll = 0.0;
        if (spin_deg != 0.0f) camera.rotate(spin_deg / 0.3f, 0.0f);  // rotate() takes pixels
        // The controller returns the camera it was reset to until it is moved, so an untouched
        // view renders exactly what `facet render` does with the same options.
        host.camera() = camera.camera();

        // ---- resize, hot reload, panel edits ----
        window->framebuffer_size(fb_w, fb_h);
        if (fb_w <= 0 || fb_h <= 0) {  // minimized
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            continue;
        }
        host.resize({fb_w, fb_h});
        if (now - last_poll > 0.25) {
            last_poll = now;
            if (host.reload_if_changed())
                panel.set_status(host.errors().empty()
                                     ? "reloaded " + host.pipeline_path().filename().string()
                                     : "reload failed (see Pipeline)",
                                 !host.errors().empty());
        }
        if (panel.take_recompile(now)) host.recompile();

        // ---- the frame ----
        if (frame > 0) timings.add(shown, last_frame_ms);  // the previous frame, as it was shown
        // Moving camera: a cheaper frame (app/motion_policy.h); a failed recompile turns it off.
        if (!host.set_motion_state(governor.update(host.camera(), now, last_frame_ms),
                                   governor.policy().disable)) {
            governor.policy().enabled = false;
            panel.set_status("moving-camera frames turned off: the reduced plan does not compile",
                             true);
        }
        shown = host.motion_state();
        host.render_frame();
        presenter->blit_to_window(host.output_view(), fb_w, fb_h);
        ++frame;
        const bool last = frames > 0 && frame >= frames;
        if (last && !screenshot.empty())  // the frame alone: comparable with `facet render`
            write_png(screenshot, presenter->read_window(fb_w, fb_h), out);

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        if (show_panel)
            panel.draw({smoothed_ms, smoothed_ms > 0.0 ? 1000.0 / smoothed_ms : 0.0, last_frame_ms,
                        &governor.policy()});
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (last) {
            if (!screenshot_ui.empty())
                write_png(screenshot_ui, presenter->read_window(fb_w, fb_h), out);
            out << timings.summary() << "\n";
            break;
        }
        window->swap_buffers();
    }
    return kExitOk;
}

}  // namespace facet::app
