#pragma once
// The benchmark's renderer: a scene on the GPU, pipelines compiled from descs edited in code
// (`--set`-style assignments, resource sample counts), frames timed on the wall clock with the
// GPU finished after each, resources read back. Uses the Executor directly (not the Host), so
// one scene upload serves every sweep point. Needs a current GL 4.5 context.
#include <memory>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "core/scene/scene.h"
#include "graph/compiler.h"
#include "graph/runtime/executor.h"

namespace facet {
class GpuScene;
}

namespace facet::app::bench {

// Loads a pipeline file (throws std::runtime_error with the diagnostics).
graph::PipelineDesc load_desc(const std::string& path);
graph::PipelineDesc parse_desc(const std::string& json_text, const std::string& name);
// "pass.param=value" through graph::apply_set (throws std::runtime_error on a bad edit).
void set(graph::PipelineDesc& desc, const std::string& assignment);
// Sets (or adds) the `samples` of a declared resource.
void set_samples(graph::PipelineDesc& desc, const std::string& resource, int samples);

struct FrameTiming {
    double median_ms = 0.0;  // wall clock of execute() + glFinish, median over the frames
    double min_ms = 0.0, max_ms = 0.0;
    double q1_ms = 0.0, q3_ms = 0.0;  // quartiles of the frames (0: not recorded, older CSVs)
    // --retime: the lowest and highest median of one round (0: not re-timed or not recorded).
    double round_min_ms = 0.0, round_max_ms = 0.0;
    int frames = 0;
    std::vector<double> samples;  // every timed frame, ms
    graph::FrameReport report;    // per-pass GPU/CPU medians over the same frames
};

class Renderer {
public:
    Renderer(Scene scene, Camera camera);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Replaces the scene (uploads it again; the next use() re-prepares the passes).
    void set_scene(Scene scene);
    const Scene& scene() const { return scene_; }
    Camera& camera() { return camera_; }

    // Compiles and realizes a pipeline at `size`. Throws std::runtime_error with diagnostics.
    const graph::CompiledGraph& use(const graph::PipelineDesc& desc, graph::Extent size,
                                    bool alias = true);
    const graph::CompiledGraph& plan() const { return *plan_; }
    void render();  // one frame
    FrameTiming time_frames(int warmup, int frames);
    // A resource of the current plan as float RGBA, rows top to bottom. Throws when absent.
    Image read(const std::string& resource, int layer = 0) const;
    // All visibility layers of a mask resource, one image per light (light i = channel i % 4
    // of layer i / 4), `lights` of them.
    std::vector<Image> read_visibility(const std::string& resource, int lights) const;
    graph::Executor& executor() { return *executor_; }

private:
    Scene scene_;
    Camera camera_;
    std::unique_ptr<GpuScene> gpu_;
    std::unique_ptr<graph::Executor> executor_;
    std::optional<graph::CompiledGraph> plan_;
    graph::FrameData frame_;
    bool scene_changed_ = false;
};

// Median of a sample (copied; empty → 0).
double median(std::vector<double> v);
// Quantile q in [0, 1] of a sample, interpolated between order statistics (empty → 0).
double quantile(std::vector<double> v, double q);

}  // namespace facet::app::bench
