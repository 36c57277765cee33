#pragma once
// The viewer's Dear ImGui panel. Pass settings are drawn generically from the registry's
// declarations (every pass: an enable toggle and one widget per ParamDecl: checkbox, slider,
// combo, colour), never per pass by hand. Also: the environment (file, intensity, rotation,
// background), lights, tone mapping, the debug view, the
// model editor (model / map files, flip V, colour spaces), camera, timing, memory, Save, and
// the last reload's errors.
#include <string>
#include <vector>

#include "app/camera_control.h"
#include "app/host.h"
#include "app/scene_loader.h"

namespace facet::app {

struct ViewerStats {
    double frame_ms = 0.0;  // smoothed wall time per frame
    double fps = 0.0;
    double last_frame_ms = 0.0;      // the frame just shown
    MotionPolicy* motion = nullptr;  // the viewer's moving-camera policy (editable), if any
};

class Panel {
public:
    Panel(Host& host, CameraController& camera);
    // Between ImGui::NewFrame() and ImGui::Render().
    void draw(const ViewerStats& stats);

    // True when panel edits wait to be compiled and it is time (throttled while dragging).
    bool take_recompile(double now_seconds);
    // A file dropped on the window or typed in: images become the selected map, the rest a
    // model. Errors end up in the panel's status line.
    void open_file(const std::string& path);
    void set_status(const std::string& text, bool error = false);

private:
    void draw_pipeline();
    void draw_display();
    void draw_environment();  // app/panel_environment.cpp
    // A typed or dropped environment (FILE.hdr or "sky"): applied and recompiled, or the reason
    // in the status line.
    void open_environment(const std::string& env);
    void draw_passes();
    void draw_lights();
    void draw_model();
    void draw_materials();  // app/panel_materials.cpp
    void draw_camera();
    void draw_timing(const ViewerStats& stats);
    void draw_memory();
    bool draw_param(const graph::ParamDecl& decl, std::size_t pass_index);
    void reimport(const SceneSetup& setup, bool keep_view);
    void sync_lights();

    Host& host_;
    CameraController& camera_;
    bool dirty_ = false;
    double last_recompile_ = -1.0;
    std::string status_;
    bool status_error_ = false;
    std::string model_path_, map_path_, save_path_, env_path_;
    bool env_path_set_ = false;  // env_path_ holds the pipeline's value (or the user's typing)
    int map_slot_ = 0;
    // Per light, what the panel edits that the Light does not hold as such: a directional
    // light's azimuth / elevation, a spot's target point.
    struct LightRow {
        LightAngles angles;
        glm::vec3 target{0.0f};
    };
    LightRow light_row(const Light& light) const;
    std::vector<LightRow> light_rows_;
    std::uint64_t light_generation_ = ~0ull;
    int new_light_type_ = 1;  // the "Add" button's kind: 0 directional, 1 point, 2 spot
    graph::FrameReport report_;
    double last_report_ = -1.0;
};

// Whether a path names an image (a map) rather than a model, by extension.
bool is_image_path(const std::string& path);

}  // namespace facet::app
