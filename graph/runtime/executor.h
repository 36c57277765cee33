#pragma once
// Realizes a CompiledGraph as GL textures and framebuffers (once; again only for what a
// resize or recompile changes) and runs it: per pass a debug group, a timer query, the
// framebuffer bound with its load actions, execute(), discards. Optional dumps and timing.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "graph/pass.h"
#include "graph/plan.h"

namespace facet::graph {

struct PassTiming {
    std::string pass;
    double gpu_ms = 0.0; // median over the window
    double cpu_ms = 0.0;
    std::string type;                     // pass type name
    int gpu_samples = 0, cpu_samples = 0; // samples behind the medians
};

struct FrameReport {
    int frames = 0; // frames in the median window
    double frame_cpu_ms = 0.0, frame_gpu_ms = 0.0;
    double executor_overhead_ms = 0.0; // CPU time of execute() beyond the passes' own
    // One per pass of the current plan that executed in the window, in plan order. GPU
    // results arrive a few frames late (never waited for); flush_timings() collects them all.
    // frame_gpu_ms is the sum of the passes' GPU medians.
    std::vector<PassTiming> passes;
    std::string to_json() const;
};

struct DumpOptions {
    std::filesystem::path dir;
    std::string only_pass; // "" = every pass; else a base or instance name
};

// What the last set_plan() created and what it kept (tests: "rebuild only what changed").
struct RealizeStats {
    int textures_created = 0, textures_reused = 0;
    int framebuffers_created = 0, framebuffers_reused = 0;
    int passes_created = 0, passes_kept = 0;
};

class Executor {
public:
    Executor();
    ~Executor();
    // Takes a new plan. Keeps pass objects whose (name, type) survive, re-prepares them, and
    // reallocates only textures whose physical description changed. Throws on a pass's
    // prepare() failure, leaving the previous plan in place (last good pipeline).
    void set_plan(const CompiledGraph& graph, const Scene* scene);
    const CompiledGraph& plan() const; // throws std::logic_error before the first set_plan
    bool has_plan() const;
    RealizeStats realize_stats() const;

    // A host texture for an imported resource (e.g. a persistent history texture the host
    // owns). An imported resource without one is the default framebuffer: texture 0, FBO 0.
    // texture 0 removes the import. view() reflects it at once, passes from the next execute().
    void import_texture(const std::string& resource, GLuint texture, GLenum target = GL_TEXTURE_2D);

    // Runs one frame. FrameData::shadows is resized to the scene's lights.
    void execute(FrameData& frame);
    // Executes one frame with dumps after each pass (or the one named). Returns files written.
    std::vector<std::filesystem::path> execute_with_dump(FrameData& frame, const DumpOptions& dump);

    // The texture of a resource (after realize); the output is find_resource(plan().output).
    TextureView view(int resource) const;
    // Reads a resource back as float RGBA (rows top to bottom): colour values as stored
    // (8-bit formats exactly k/255, sRGB ones still encoded), depth as (d, d, d, 1).
    // Multisampled resources are resolved into a temporary texture first; `layer` picks one
    // layer of an array. Throws std::out_of_range for a bad index.
    Image read_back(int resource, int layer = 0) const;

    FrameReport report() const;         // medians over the last `timing_window` frames
    void set_timing_window(int frames); // default 60
    void set_timing_enabled(bool on);   // default on
    // Waits for the GPU (glFinish) and collects every outstanding timer query: call before a
    // final report() (`facet render --stats`), never in a frame loop.
    void flush_timings();
    // Debug fill of every transient when first acquired in a frame (NaN for float formats,
    // magenta for 8-bit, depth 0). Defaults to the plan's options.poison_transients.
    void set_poison_transients(bool on);
    // Files the passes depend on (shaders), for hot reload.
    std::vector<std::filesystem::path> watched_files() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace facet::graph
