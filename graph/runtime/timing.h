#pragma once
// Per-pass timing without stalls: a ring of GL_TIME_ELAPSED queries per pass (a result is read
// only once GL_QUERY_RESULT_AVAILABLE says so, a few frames later) and fixed-size windows of
// samples from which the report takes medians.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/gl/objects.h"

namespace facet::graph {

// Frames a query may stay pending before its slot is reused (its result is then dropped).
inline constexpr int kQueryRing = 4;

// The last `capacity` samples, each tagged with the frame it belongs to. No allocation after
// reset().
class SampleWindow {
public:
    void reset(int capacity);
    void push(std::uint64_t frame, double value);
    // Median of the samples from frames >= min_frame; 0 when there are none. `count` receives
    // how many samples that was.
    double median(std::uint64_t min_frame, int* count = nullptr) const;
    bool empty() const { return size_ == 0; }

private:
    struct Sample {
        std::uint64_t frame;
        double value;
    };
    std::vector<Sample> samples_;
    std::size_t next_ = 0, size_ = 0;
};

// One pass's ring of timer queries.
class QueryRing {
public:
    void create(std::string_view label);  // kQueryRing query objects (allocates once)
    bool created() const { return bool(queries_[0]); }
    void begin(std::uint64_t frame);
    void end();
    // Moves every available result into `out` (in nanoseconds → ms). Never waits unless `wait`.
    void collect(SampleWindow& out, bool wait);
    std::uint64_t dropped() const { return dropped_; }

private:
    std::array<gl::Query, kQueryRing> queries_;
    std::array<std::uint64_t, kQueryRing> frame_{};
    std::array<bool, kQueryRing> pending_{};
    int active_ = -1;
    std::uint64_t dropped_ = 0;
};

}  // namespace facet::graph
