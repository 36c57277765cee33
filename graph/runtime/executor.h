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
    double gpu_ms = 0.0;  // median over the window
    double cpu_ms = 0.0;
};

struct FrameReport {
    int frames = 0;  // frames in the median window
    double frame_cpu_ms = 0.0, frame_gpu_ms = 0.0;
    double executor_overhead_ms = 0.0;  // CPU time of execute() beyond the passes' own
    std::vector<PassTiming> passes;     // one per executed pass, in order
    std::string to_json() const;
};

struct DumpOptions {
    std::filesystem::path dir;
    std::string only_pass;  // "" = every pass; else a base or instance name
};

class Executor {
public:
    Executor();
    ~Executor();
    // Takes a new plan. Keeps pass objects whose (name, type) survive, re-prepares them, and
    // reallocates only textures whose physical description changed. Throws on a pass's
    // prepare() failure, leaving the previous plan in place (last good pipeline).
    void set_plan(const CompiledGraph& graph, const Scene* scene);
    const CompiledGraph& plan() const;

    // Runs one frame. FrameData::shadows is resized to the scene's lights.
    void execute(FrameData& frame);
    // Executes one frame with dumps after each pass (or the one named). Returns files written.
    std::vector<std::filesystem::path> execute_with_dump(FrameData& frame, const DumpOptions& dump);

    // The texture of a resource (after realize); the output is find_resource(plan().output).
    TextureView view(int resource) const;
    // Reads a single-sample colour resource back as float RGBA (rows top to bottom).
    Image read_back(int resource) const;

    FrameReport report() const;  // medians over the last `timing_window` frames
    void set_timing_window(int frames);
    void set_timing_enabled(bool on);
    // Files the passes depend on (shaders), for hot reload.
    std::vector<std::filesystem::path> watched_files() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace facet::graph
