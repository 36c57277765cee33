#pragma once
// The host's state, independent of how frames are shown: the scene (CPU and GPU), the pipeline
// file with the command line's edits, the last good compiled plan and the executor that runs
// it. `render` drives it headless, `view` drives it from a window, tests drive it directly.
//
// Life cycle: construct (CPU only: loads the scene and compiles the pipeline; bad input throws
// CliError(2)) → start_gpu() with a current GL context (uploads, realizes; throws CliError(1))
// → render_frame() in a loop, with reload_if_changed() between frames. A reload that fails
// (bad JSON, compile errors, a shader that does not build) keeps the last good plan running
// and leaves the reasons in errors().
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/file_watch.h"
#include "app/light_edit.h"
#include "app/motion_policy.h"
#include "app/setup.h"
#include "core/image/image.h"
#include "core/scene/scene.h"
#include "graph/compiler.h"
#include "graph/runtime/executor.h"

namespace facet {
class GpuScene;
}

namespace facet::app {

struct HostConfig {
    SceneSetup scene;
    PipelineSetup pipeline;
    graph::Extent screen{1280, 720};
    // Free each texture's decoded pixels once it is on the GPU (`render`: nothing re-uploads
    // them). The viewer keeps them off: its reloads re-prepare passes that may read them.
    bool release_pixels = false;
};

// One problem of a failed reload, for the panel: file and line where known.
struct HostError {
    std::string file;
    int line = 0;
    std::string message;  // the full formatted line (Diagnostic::format() or the shader log)
};

class Host {
public:
    explicit Host(HostConfig config);
    // With a scene already loaded from config.scene (batch rendering loads each model itself,
    // so that a bad model is told apart from a bad pipeline).
    Host(HostConfig config, Scene scene);
    ~Host();
    Host(const Host&) = delete;
    Host& operator=(const Host&) = delete;

    // ---- GPU (needs the GL context current) ----
    void start_gpu();
    bool gpu_started() const { return gpu_ != nullptr; }
    void render_frame();
    // Renders one frame dumping attachments (see graph::DumpOptions); returns the files written.
    std::vector<std::filesystem::path> render_frame_with_dump(const graph::DumpOptions& dump);
    // The pipeline's output as 8-bit RGB, rows top to bottom.
    Image output_image() const;
    graph::TextureView output_view() const;
    std::uint64_t frames_rendered() const { return frame_.frame_index; }

    // ---- hot reload ----
    // Polls the pipeline file and every file the passes read (shaders). On a change, reloads
    // (see reload()) and returns true; false when nothing changed.
    bool reload_if_changed();
    // Re-reads the pipeline file, re-applies --set/--disable, compiles and (with the GPU
    // started) re-prepares the passes. On failure keeps the last good plan; returns false.
    bool reload();
    const std::vector<HostError>& errors() const { return errors_; }
    std::uint64_t reload_count() const { return reloads_; }  // successful reloads

    // ---- edits (the viewer's panel) ----
    // The pipeline as currently applied (file + --set/--disable + panel edits). Edit it, then
    // recompile(); false (and errors()) when the edit does not compile.
    graph::PipelineDesc& desc() { return desc_; }
    const graph::PipelineDesc& desc() const { return desc_; }
    bool recompile();
    // Writes desc() back to the pipeline file (the Save button). Throws CliError(1).
    void save_pipeline(const std::filesystem::path& path) const;
    void resize(graph::Extent screen);
    graph::Extent screen() const { return config_.screen; }
    // The viewer's moving-camera frame (app/motion_policy.h): a reduced state renders at
    // `state.scale` of screen() per axis with the passes named in `disable` switched off (a
    // name the plan does not have is ignored). Recompiles when the state changes; returns
    // false (and errors()) when that does not compile, keeping the previous state.
    bool set_motion_state(const MotionState& state, const std::vector<std::string>& disable = {});
    const MotionState& motion_state() const { return motion_; }
    // The size the plan renders at: screen(), scaled while the motion state is reduced.
    graph::Extent render_screen() const;

    Scene& scene() { return scene_; }
    const Scene& scene() const { return scene_; }
    // After editing scene().lights: recompiles (true) when the light layout changed (count,
    // kinds or which lights cast shadows: app/light_edit.h light_layout), which shadow pass
    // instances and the passes' prepare() depend on; position, colour, intensity, range and
    // cone edits are read every frame and need nothing.
    bool lights_changed();
    // KHR_materials_variants: draw variant `variant` of scene().variants (-1: the defaults).
    // Every material is on the GPU already, so this rebinds materials (no reload); the setup
    // remembers it for later re-imports.
    void select_variant(int variant);
    // After editing scene().materials[index]'s factors (the panel): re-uploads them. The layered
    // lobes a material needs are read every frame (PBRForward picks the draw's variant).
    void material_changed(int index);
    // Replaces the scene (a model dropped on the window, a map override): re-imports with the
    // given setup; on failure keeps the current scene and throws CliError(2). keep_view keeps
    // the current lights and camera (re-importing the same model with other maps).
    void load_scene(const SceneSetup& setup, bool keep_view = false);
    // The same with the scene already loaded (from `setup`). Passes, their programs and the
    // IBL products stay when the plan keeps them (set_plan() reuses passes by name and type).
    void set_scene(Scene next, const SceneSetup& setup, bool keep_view = false);
    // Changes whenever load_scene() replaces the scene.
    std::uint64_t scene_generation() const { return scene_generation_; }
    const SceneSetup& scene_setup() const { return config_.scene; }

    Camera& camera() { return camera_; }
    // The camera the options ask for (--camera / --orbit / the framing default).
    Camera initial_camera() const;

    const graph::CompiledGraph& plan() const { return *plan_; }
    graph::Executor& executor() { return *executor_; }
    const HostConfig& config() const { return config_; }
    const std::filesystem::path& pipeline_path() const { return pipeline_path_; }

private:
    void init_pipeline();
    std::unique_ptr<GpuScene> upload(Scene& scene) const;
    bool load_desc(graph::PipelineDesc& out, std::vector<HostError>& errors) const;
    bool compile_and_apply(const graph::PipelineDesc& desc, std::vector<HostError>& errors);
    graph::PipelineDesc with_motion(const graph::PipelineDesc& desc) const;
    graph::CompileOptions compile_options() const;
    void rewatch();
    void prepare_frame();
    void warn_culled_passes();

    HostConfig config_;
    std::filesystem::path pipeline_path_;
    Scene scene_;
    Camera camera_;
    graph::PipelineDesc desc_;
    std::optional<graph::CompiledGraph> plan_;
    std::unique_ptr<GpuScene> gpu_;
    std::unique_ptr<graph::Executor> executor_;
    graph::FrameData frame_;
    FileWatcher watcher_;
    std::vector<HostError> errors_;
    std::uint64_t reloads_ = 0;
    std::uint64_t scene_generation_ = 0;
    std::string culled_warned_;            // the culled-pass warnings last logged
    std::vector<LightSlot> light_layout_;  // the lights the current plan was compiled for
    MotionState motion_;
    std::vector<std::string> motion_disable_;
};

// Diagnostics as HostErrors (file, line and the formatted line).
std::vector<HostError> to_host_errors(const std::vector<graph::Diagnostic>& diagnostics);
std::vector<std::string> error_lines(const std::vector<HostError>& errors);

// Float RGBA (as read back) → 8-bit RGB with rounding; rows unchanged.
Image to_rgb8(const Image& rgba);

}  // namespace facet::app
