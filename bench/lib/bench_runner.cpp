#include "bench/lib/bench_runner.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "core/scene/gpu_scene.h"
#include "graph/runtime/jitter.h"
#include "passes/registry.h"

namespace facet::app::bench {

namespace {
std::string join(const std::vector<graph::Diagnostic>& diags) {
    std::string s;
    for (const auto& d : diags)
        s += d.format() + "\n";
    return s;
}
}  // namespace

graph::PipelineDesc load_desc(const std::string& path) {
    std::vector<graph::Diagnostic> diags;
    auto desc = graph::load_pipeline(path, diags);
    if (!desc) throw std::runtime_error("cannot load " + path + ":\n" + join(diags));
    return *desc;
}

graph::PipelineDesc parse_desc(const std::string& text, const std::string& name) {
    std::vector<graph::Diagnostic> diags;
    auto desc = graph::parse_pipeline(text, name, diags);
    if (!desc) throw std::runtime_error("cannot parse " + name + ":\n" + join(diags));
    return *desc;
}

void set(graph::PipelineDesc& desc, const std::string& assignment) {
    const auto diags = graph::apply_set(desc, passes::builtin_registry(), assignment);
    if (!diags.empty()) throw std::runtime_error("--set " + assignment + ": " + join(diags));
}

void set_samples(graph::PipelineDesc& desc, const std::string& resource, int samples) {
    for (auto& r : desc.resources)
        if (r.name == resource) {
            r.samples = samples;
            return;
        }
    graph::ResourceDecl r;
    r.name = resource;
    r.samples = samples;
    desc.resources.push_back(r);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const double pos = std::clamp(q, 0.0, 1.0) * double(v.size() - 1);
    const std::size_t lo = std::size_t(pos), hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
}

Renderer::Renderer(Scene scene, Camera camera)
    : scene_(std::move(scene)), camera_(std::move(camera)),
      gpu_(std::make_unique<GpuScene>(scene_)), executor_(std::make_unique<graph::Executor>()) {}

Renderer::~Renderer() = default;

void Renderer::set_scene(Scene scene) {
    scene_ = std::move(scene);
    gpu_ = std::make_unique<GpuScene>(scene_);
    scene_changed_ = true;
    if (plan_) executor_->set_plan(*plan_, &scene_);  // passes holding per-scene data re-prepare
}

const graph::CompiledGraph& Renderer::use(const graph::PipelineDesc& desc, graph::Extent size,
                                          bool alias) {
    graph::CompileOptions o;
    o.screen = size;
    o.repeat_sets = passes::builtin_registry().set_sizes(&scene_);
    o.alias = alias;
    auto result = graph::compile(desc, passes::builtin_registry(), o);
    if (!result.ok())
        throw std::runtime_error("pipeline '" + desc.name + "' does not compile:\n" +
                                 join(result.diagnostics));
    executor_->set_plan(*result.graph, &scene_);
    plan_ = std::move(*result.graph);
    return *plan_;
}

void Renderer::render() {
    if (!plan_) throw std::logic_error("Renderer::render before use()");
    frame_.scene = &scene_;
    frame_.gpu = gpu_.get();
    frame_.camera = camera_;
    frame_.screen = plan_->options.screen;
    frame_.view = camera_.view();
    frame_.projection =
        camera_.projection(float(frame_.screen.width) / float(std::max(frame_.screen.height, 1)));
    graph::apply_jitter(frame_, graph::wants_jitter(*plan_));
    executor_->execute(frame_);
    ++frame_.frame_index;
}

FrameTiming Renderer::time_frames(int warmup, int frames) {
    for (int i = 0; i < warmup; ++i)
        render();
    glFinish();
    executor_->set_timing_window(frames);
    std::vector<double> ms;
    ms.reserve(std::size_t(frames));
    for (int i = 0; i < frames; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        render();
        glFinish();  // the frame is done when the GPU is: wall time is the honest frame time
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
    }
    executor_->flush_timings();
    FrameTiming t;
    t.frames = frames;
    t.median_ms = median(ms);
    t.min_ms = ms.empty() ? 0.0 : *std::min_element(ms.begin(), ms.end());
    t.max_ms = ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end());
    t.q1_ms = quantile(ms, 0.25);
    t.q3_ms = quantile(ms, 0.75);
    t.report = executor_->report();
    t.samples = std::move(ms);
    return t;
}

Image Renderer::read(const std::string& resource, int layer) const {
    const int r = plan_ ? plan_->find_resource(resource) : -1;
    if (r < 0) throw std::runtime_error("no resource '" + resource + "' in the current plan");
    return executor_->read_back(r, layer);
}

std::vector<Image> Renderer::read_visibility(const std::string& resource, int lights) const {
    std::vector<Image> layers, out;
    for (int l = 0; l * 4 < lights; ++l)
        layers.push_back(read(resource, l));
    for (int i = 0; i < lights; ++i) {
        const Image& src = layers[std::size_t(i / 4)];
        Image img;
        img.width = src.width;
        img.height = src.height;
        img.channels = 1;
        img.is_float = true;
        img.f32.resize(src.pixel_count());
        for (std::size_t p = 0; p < src.pixel_count(); ++p)
            img.f32[p] = src.f32[p * std::size_t(src.channels) + std::size_t(i % 4)];
        out.push_back(std::move(img));
    }
    return out;
}

}  // namespace facet::app::bench
