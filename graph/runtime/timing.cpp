#include "graph/runtime/timing.h"

#include <algorithm>
#include <string>

#include <nlohmann/json.hpp>

#include "graph/runtime/executor.h"

namespace facet::graph {

void SampleWindow::reset(int capacity) {
    samples_.assign(std::size_t(std::max(1, capacity)), Sample{0, 0.0});
    next_ = size_ = 0;
}

void SampleWindow::push(std::uint64_t frame, double value) {
    if (samples_.empty()) reset(1);
    samples_[next_] = {frame, value};
    next_ = (next_ + 1) % samples_.size();
    size_ = std::min(size_ + 1, samples_.size());
}

double SampleWindow::median(std::uint64_t min_frame, int* count) const {
    std::vector<double> v;
    v.reserve(size_);
    for (std::size_t i = 0; i < size_; ++i)
        if (samples_[i].frame >= min_frame) v.push_back(samples_[i].value);
    if (count) *count = int(v.size());
    if (v.empty()) return 0.0;
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(mid), v.end());
    if (v.size() % 2) return v[mid];
    const double upper = v[mid];
    const double lower = *std::max_element(v.begin(), v.begin() + std::ptrdiff_t(mid));
    return 0.5 * (lower + upper);
}

void QueryRing::create(std::string_view label) {
    for (int i = 0; i < kQueryRing; ++i)
        queries_[std::size_t(i)] =
            gl::Query(GL_TIME_ELAPSED, std::string(label) + " timer " + std::to_string(i));
    pending_ = {};
}

void QueryRing::begin(std::uint64_t frame) {
    const auto slot = std::size_t(frame % kQueryRing);
    if (pending_[slot]) ++dropped_;  // still not available after kQueryRing frames: give it up
    glBeginQuery(GL_TIME_ELAPSED, queries_[slot].id());
    frame_[slot] = frame;
    pending_[slot] = true;
    active_ = int(slot);
}

void QueryRing::end() {
    if (active_ < 0) return;
    glEndQuery(GL_TIME_ELAPSED);
    active_ = -1;
}

void QueryRing::collect(SampleWindow& out, bool wait) {
    // Oldest first, so the window gets samples in frame order.
    std::array<std::size_t, kQueryRing> order{};
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return frame_[a] < frame_[b]; });
    for (std::size_t slot : order) {
        if (!pending_[slot] || int(slot) == active_) continue;
        GLint available = 0;
        if (!wait) glGetQueryObjectiv(queries_[slot].id(), GL_QUERY_RESULT_AVAILABLE, &available);
        if (!wait && !available) continue;
        GLuint64 ns = 0;
        glGetQueryObjectui64v(queries_[slot].id(), GL_QUERY_RESULT, &ns);
        out.push(frame_[slot], double(ns) * 1e-6);
        pending_[slot] = false;
    }
}

std::string FrameReport::to_json() const {
    nlohmann::ordered_json j;
    j["frames"] = frames;
    j["frame_cpu_ms"] = frame_cpu_ms;
    j["frame_gpu_ms"] = frame_gpu_ms;
    j["executor_overhead_ms"] = executor_overhead_ms;
    auto& list = j["passes"] = nlohmann::ordered_json::array();
    for (const auto& p : passes) {
        nlohmann::ordered_json e;
        e["pass"] = p.pass;
        e["type"] = p.type;
        e["gpu_ms"] = p.gpu_ms;
        e["cpu_ms"] = p.cpu_ms;
        e["gpu_samples"] = p.gpu_samples;
        e["cpu_samples"] = p.cpu_samples;
        list.push_back(std::move(e));
    }
    return j.dump(2) + "\n";
}

}  // namespace facet::graph
