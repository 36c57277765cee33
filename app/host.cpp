#include "app/host.h"

#include <regex>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include "app/command_util.h"
#include "app/culled_warnings.h"
#include "app/environment_setup.h"
#include "app/errors.h"
#include "app/paths.h"
#include "app/pipeline_load.h"
#include "app/scene_loader.h"
#include "core/log.h"
#include "core/scene/gpu_scene.h"
#include "graph/runtime/gl_limits.h"
#include "graph/runtime/jitter.h"
#include "graph/runtime/readback.h"
#include "passes/registry.h"

namespace facet::app {

std::vector<HostError> to_host_errors(const std::vector<graph::Diagnostic>& diagnostics) {
    std::vector<HostError> out;
    for (const auto& d : diagnostics)
        out.push_back({d.file, d.line, d.format()});
    return out;
}

std::vector<std::string> error_lines(const std::vector<HostError>& errors) {
    std::vector<std::string> lines;
    for (const auto& e : errors)
        lines.push_back(e.message);
    return lines;
}

Image to_rgb8(const Image& rgba) {
    Image out;
    out.width = rgba.width;
    out.height = rgba.height;
    out.channels = 3;
    out.u8.resize(rgba.pixel_count() * 3);
    const int in_channels = rgba.channels;
    for (std::size_t i = 0; i < rgba.pixel_count(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const int src = std::min(c, in_channels - 1);
            float v = rgba.is_float
                          ? rgba.f32[i * std::size_t(in_channels) + std::size_t(src)]
                          : rgba.u8[i * std::size_t(in_channels) + std::size_t(src)] / 255.0f;
            if (!(v >= 0.0f)) v = 0.0f;  // NaN → black
            if (v > 1.0f) v = 1.0f;
            out.u8[i * 3 + std::size_t(c)] = std::uint8_t(std::lround(v * 255.0f));
        }
    }
    return out;
}

namespace {

// The first "path:line:" in a shader log or exception text ("pass 'tonemap' (Tonemap):
// shaders/tonemap/tonemap.frag:29:1: error: ..."), so the panel can show file and line.
HostError error_from_text(const std::string& text) {
    HostError e{"", 0, text};
    for (std::size_t i = text.find(':'); i != std::string::npos; i = text.find(':', i + 1)) {
        std::size_t j = i + 1;
        while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])))
            ++j;
        if (j == i + 1 || j >= text.size() || text[j] != ':') continue;
        std::size_t b = text.find_last_of(" \t\n'\"(", i);
        b = b == std::string::npos ? 0 : b + 1;
        if (b >= i) continue;
        e.file = text.substr(b, i - b);
        e.line = std::stoi(text.substr(i + 1, j - i - 1));
        break;
    }
    return e;
}

void check_screen(graph::Extent screen) {
    if (screen.width < 1 || screen.height < 1 || screen.width > kMaxRenderEdge ||
        screen.height > kMaxRenderEdge)
        throw input_error("render size " + std::to_string(screen.width) + "x" +
                          std::to_string(screen.height) + " is outside 1..16384");
}

}  // namespace

namespace {
// The neutral studio for a model without lights of its own (choose_default_environment), said once.
void use_default_environment(HostConfig& config, const Scene& scene) {
    if (choose_default_environment(config.pipeline, config.scene, scene))
        log::info("{}: no lights of its own: lit by the neutral studio environment and the key + "
                  "fill lights (pipelines/forward_ibl.json; --env none for the lights alone)",
                  display_path(config.scene.path));
}
}  // namespace

Host::Host(HostConfig config) : config_(std::move(config)) {
    check_screen(config_.screen);                                // before the (slow) scene load
    if (config_.pipeline.env) check_env(*config_.pipeline.env);  // exit 2 before any work
    scene_ = app::load_scene(config_.scene);
    use_default_environment(config_, scene_);
    pipeline_path_ = config_.pipeline.path;
    init_pipeline();
}

Host::Host(HostConfig config, Scene scene) : config_(std::move(config)), scene_(std::move(scene)) {
    if (config_.pipeline.env) check_env(*config_.pipeline.env);
    // A batch's pipeline follows its first model (the neutral studio when it has no lights).
    use_default_environment(config_, scene_);
    pipeline_path_ = config_.pipeline.path;
    init_pipeline();
}

void Host::init_pipeline() {
    check_screen(config_.screen);
    camera_ = initial_camera();

    graph::PipelineDesc desc;
    std::vector<graph::Diagnostic> diags;
    if (!load_edited_pipeline(config_.pipeline.path, config_.pipeline.env,
                              config_.pipeline.no_cache, config_.pipeline.sets,
                              config_.pipeline.disables, desc, diags))
        throw pipeline_load_error(config_.pipeline.path, diags);
    auto result = graph::compile(desc, passes::builtin_registry(), compile_options());
    if (!result.ok()) throw pipeline_compile_error(config_.pipeline.path, result.diagnostics);
    desc_ = std::move(desc);
    plan_ = std::move(*result.graph);
    light_layout_ = light_layout(scene_.lights);
    warn_culled_passes();
    executor_ = std::make_unique<graph::Executor>();
    rewatch();
}

void Host::warn_culled_passes() {
    // Once per change: a recompile for a new light count or a reload of the same file does not
    // repeat what the user has already been told.
    const auto lines = culled_pass_warnings(*plan_, display_path(pipeline_path_));
    std::string text;
    for (const auto& line : lines)
        text += line + "\n";
    if (text == culled_warned_) return;
    culled_warned_ = text;
    for (const auto& line : lines)
        log::warn("{}", line);
}

Host::~Host() = default;

graph::CompileOptions Host::compile_options() const {
    graph::CompileOptions o;
    o.screen = render_screen();
    o.repeat_sets = passes::builtin_registry().set_sizes(&scene_);
    o.cull = config_.pipeline.cull;
    o.alias = config_.pipeline.alias;
    o.poison_transients = config_.pipeline.poison;
    return o;
}

Camera Host::initial_camera() const {
    return choose_camera(scene_, config_.scene,
                         float(config_.screen.width) / float(config_.screen.height));
}

bool Host::load_desc(graph::PipelineDesc& out, std::vector<HostError>& errors) const {
    std::vector<graph::Diagnostic> diags;
    if (!load_edited_pipeline(pipeline_path_.string(), config_.pipeline.env,
                              config_.pipeline.no_cache, config_.pipeline.sets,
                              config_.pipeline.disables, out, diags)) {
        errors = to_host_errors(diags);
        return false;
    }
    return true;
}

graph::Extent Host::render_screen() const {
    if (!motion_.reduced) return config_.screen;
    auto scaled = [&](int v) { return std::max(1, int(std::lround(double(v) * motion_.scale))); };
    return {scaled(config_.screen.width), scaled(config_.screen.height)};
}

bool Host::set_motion_state(const MotionState& state, const std::vector<std::string>& disable) {
    if (gpu_) gpu_->cap_anisotropy(state.reduced ? state.anisotropy : 16.0f);
    const bool same_plan = state.reduced == motion_.reduced && state.scale == motion_.scale &&
                           (!state.reduced || disable == motion_disable_);
    if (same_plan) {
        motion_ = state;
        return true;
    }
    const MotionState old_state = motion_;
    std::vector<std::string> old_disable = std::move(motion_disable_);
    motion_ = state;
    motion_disable_ = disable;
    std::vector<HostError> errors;
    if (!compile_and_apply(desc_, errors)) {
        motion_ = old_state;
        motion_disable_ = std::move(old_disable);
        errors_ = std::move(errors);
        return false;
    }
    return true;
}

graph::PipelineDesc Host::with_motion(const graph::PipelineDesc& desc) const {
    // While the camera moves, the policy's passes are off (a copy: desc_ stays what the user set).
    graph::PipelineDesc out = desc;
    if (motion_.reduced)
        for (auto& pass : out.passes)
            if (std::find(motion_disable_.begin(), motion_disable_.end(), pass.name) !=
                motion_disable_.end())
                pass.enabled = false;
    return out;
}

bool Host::compile_and_apply(const graph::PipelineDesc& file_desc, std::vector<HostError>& errors) {
    const graph::PipelineDesc desc = with_motion(file_desc);
    auto result = graph::compile(desc, passes::builtin_registry(), compile_options());
    if (!result.ok()) {
        errors = to_host_errors(result.diagnostics);
        return false;
    }
    if (gpu_) {
        try {
            executor_->set_plan(*result.graph, &scene_);
        } catch (const std::exception& e) {
            // The executor keeps the previous plan: so do we.
            errors = {error_from_text(e.what())};
            return false;
        }
    }
    plan_ = std::move(*result.graph);
    light_layout_ = light_layout(scene_.lights);
    if (!motion_.reduced) warn_culled_passes();  // a moving frame's switched-off passes are no news
    return true;
}

std::unique_ptr<GpuScene> Host::upload(Scene& scene) const {
    if (config_.release_pixels) return std::make_unique<GpuScene>(scene, GpuScene::ReleasePixels{});
    return std::make_unique<GpuScene>(scene);
}

void Host::start_gpu() {
    try {
        gpu_ = upload(scene_);
        executor_->set_plan(*plan_, &scene_);
    } catch (const CliError&) {
        throw;
    } catch (const graph::GlLimitError& e) {
        gpu_.reset();  // the pipeline asks for more than this GL allows: bad input
        throw input_error(std::string("cannot start the renderer: ") + e.what());
    } catch (const std::exception& e) {
        gpu_.reset();
        throw runtime_error(std::string("cannot start the renderer: ") + e.what());
    }
    rewatch();
}

void Host::rewatch() {
    std::vector<std::filesystem::path> files{pipeline_path_};
    if (gpu_)
        for (auto& f : executor_->watched_files())
            files.push_back(f);
    watcher_.watch(std::move(files));
}

bool Host::reload_if_changed() {
    const auto changed = watcher_.poll();
    if (changed.empty()) return false;
    for (const auto& f : changed)
        log::info("reload: {} changed", display_path(f));
    reload();
    return true;
}

bool Host::reload() {
    std::vector<HostError> errors;
    graph::PipelineDesc desc;
    const bool ok = load_desc(desc, errors) && compile_and_apply(desc, errors);
    if (ok) {
        desc_ = std::move(desc);
        errors_.clear();
        ++reloads_;
        log::info("reload: {} applied ({} passes)", display_path(pipeline_path_),
                  plan_->passes.size());
    } else {
        errors_ = std::move(errors);
        for (const auto& e : errors_)
            log::error("reload failed: {}", e.message);
    }
    // Shaders may have come or gone with the new plan; a failed reload keeps watching what
    // the last good plan uses (plus the pipeline file, which the user is fixing).
    rewatch();
    return ok;
}

bool Host::recompile() {
    std::vector<HostError> errors;
    if (!compile_and_apply(desc_, errors)) {
        errors_ = std::move(errors);
        return false;
    }
    errors_.clear();
    rewatch();
    return true;
}

void Host::save_pipeline(const std::filesystem::path& path) const {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw runtime_error("cannot write '" + path.string() + "'");
    out << graph::to_json(desc_).dump(2) << "\n";
    if (!out) throw runtime_error("cannot write '" + path.string() + "'");
}

void Host::resize(graph::Extent screen) {
    if (screen == config_.screen || screen.width < 1 || screen.height < 1) return;
    const auto old = config_.screen;
    config_.screen = screen;
    std::vector<HostError> errors;
    if (!compile_and_apply(desc_, errors)) {
        config_.screen = old;
        errors_ = std::move(errors);
    }
}

bool Host::lights_changed() {
    if (light_layout(scene_.lights) == light_layout_) return false;
    return recompile();
}

void Host::material_changed(int index) {
    if (gpu_ && index >= 0 && std::size_t(index) < scene_.materials.size())
        gpu_->update_material(index, scene_.materials[std::size_t(index)]);
    // A transmission raised from 0 on the scene's first transmissive material (or lowered on its
    // last) changes the "transmissive_scene" set: the opaque scene-colour passes come or go.
    if (plan_ && plan_->options.repeat_sets != passes::builtin_registry().set_sizes(&scene_))
        recompile();
}

void Host::select_variant(int variant) {
    if (variant < -1 || variant >= int(scene_.variants.size())) return;
    scene_.variant = variant;
    config_.scene.variant = variant >= 0 ? scene_.variants[std::size_t(variant)].name : "";
    if (gpu_) gpu_->select_variant(variant);
}

void Host::load_scene(const SceneSetup& setup, bool keep_view) {
    set_scene(app::load_scene(setup), setup, keep_view);  // throws CliError(2), scene untouched
}

void Host::set_scene(Scene next, const SceneSetup& setup, bool keep_view) {
    if (keep_view) next.lights = scene_.lights;
    // CPU first: a scene the pipeline cannot compile for changes nothing.
    Scene previous = std::move(scene_);
    scene_ = std::move(next);
    auto result = graph::compile(with_motion(desc_), passes::builtin_registry(), compile_options());
    if (!result.ok()) {
        scene_ = std::move(previous);
        throw input_error("the pipeline does not compile for this scene",
                          error_lines(to_host_errors(result.diagnostics)));
    }
    if (gpu_) {
        std::unique_ptr<GpuScene> next_gpu;
        try {
            next_gpu = upload(scene_);
        } catch (const std::exception& e) {
            scene_ = std::move(previous);
            throw input_error(std::string("cannot upload the scene: ") + e.what());
        }
        // One set_plan: passes are prepared once for the new scene (they may hold per-scene
        // data from prepare()); on failure the executor keeps the old plan and scene.
        try {
            executor_->set_plan(*result.graph, &scene_);
        } catch (const std::exception& e) {
            scene_ = std::move(previous);
            // The executor rolled its passes back while scene_ still held the new scene:
            // prepare them again for the scene they draw.
            try {
                executor_->set_plan(*plan_, &scene_);
            } catch (const std::exception& again) {
                log::warn("could not return to the previous scene: {}", again.what());
            }
            throw input_error(std::string("cannot prepare the passes for this scene: ") + e.what());
        }
        gpu_ = std::move(next_gpu);
    }
    plan_ = std::move(*result.graph);
    warn_culled_passes();
    config_.scene = setup;
    if (!keep_view) camera_ = initial_camera();
    ++scene_generation_;
    rewatch();
}

void Host::prepare_frame() {
    frame_.scene = &scene_;
    frame_.gpu = gpu_.get();
    frame_.camera = camera_;
    frame_.screen = render_screen();
    frame_.view = camera_.view();
    frame_.projection =
        camera_.projection(float(config_.screen.width) / float(config_.screen.height));
    // A plan with temporal AA gets a new sub-pixel offset each frame (frame_index advances).
    graph::apply_jitter(frame_, plan_ && graph::wants_jitter(*plan_));
}

void Host::render_frame() {
    prepare_frame();
    executor_->execute(frame_);
    ++frame_.frame_index;
}

std::vector<std::filesystem::path> Host::render_frame_with_dump(const graph::DumpOptions& dump) {
    prepare_frame();
    auto files = executor_->execute_with_dump(frame_, dump);
    ++frame_.frame_index;
    return files;
}

Image Host::output_image() const {
    // 8-bit outputs (Tonemap's RGBA8) go straight to RGB: the same bytes as through float
    // (k/255 rounds back to k) without a 16-byte-per-pixel copy at the moment memory peaks.
    const Image raw = graph::read_texture_raw(executor_->view(plan_->output), 0);
    if (!raw.is_float && raw.channels == 4) {
        Image out;
        out.width = raw.width;
        out.height = raw.height;
        out.channels = 3;
        out.u8.resize(raw.pixel_count() * 3);
        for (std::size_t i = 0; i < raw.pixel_count(); ++i)
            for (std::size_t c = 0; c < 3; ++c)
                out.u8[i * 3 + c] = raw.u8[i * 4 + c];
        return out;
    }
    return to_rgb8(graph::to_float_rgba(raw));
}

graph::TextureView Host::output_view() const {
    return executor_->view(plan_->output);
}

}  // namespace facet::app
