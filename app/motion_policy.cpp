#include "app/motion_policy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace facet::app {

const std::vector<float>& motion_scale_steps() {
    // Pixel shares 1, 0.56, 0.25, 0.14, 0.063, 0.035, 0.016.
    static const std::vector<float> steps{1.0f, 0.75f, 0.5f, 0.375f, 0.25f, 0.1875f, 0.125f};
    return steps;
}

bool camera_moved(const Camera& a, const Camera& b) {
    return a.position != b.position || a.target != b.target || a.up != b.up || a.yfov != b.yfov ||
           a.znear != b.znear || a.zfar != b.zfar;
}

std::size_t MotionGovernor::step_for(double full_ms) const {
    const auto& steps = motion_scale_steps();
    std::size_t i = 1;  // moving always costs at least one step: the frame must get cheaper
    while (i + 1 < steps.size() && steps[i + 1] >= policy_.min_scale &&
           full_ms * double(steps[i]) * double(steps[i]) > policy_.target_ms)
        ++i;
    return i;
}

MotionState MotionGovernor::update(const Camera& camera, double now, double last_frame_ms) {
    // The previous frame's time belongs to the state it was rendered with.
    if (!was_reduced_ && last_frame_ms > 0.0) full_ms_ = last_frame_ms;
    const bool moved = have_camera_ && camera_moved(camera, last_camera_);
    last_camera_ = camera;
    have_camera_ = true;
    if (moved) last_move_ = now;

    const bool moving = policy_.enabled && now - last_move_ < policy_.settle_s;
    // A full frame already under the target needs nothing cheaper.
    const bool cheap_enough = full_ms_ > 0.0 && full_ms_ <= policy_.target_ms;
    if (!moving || cheap_enough || full_ms_ <= 0.0) {
        state_ = {};
    } else if (!state_.reduced) {
        step_ = step_for(full_ms_);
        state_ = {true, motion_scale_steps()[step_], policy_.anisotropy};
    } else if (was_reduced_ && last_frame_ms > 0.0) {
        // Adjust one step at a time, with a dead band so the size does not flicker (each change
        // reallocates the plan's textures).
        const auto& steps = motion_scale_steps();
        if (last_frame_ms > 1.5 * policy_.target_ms && step_ + 1 < steps.size() &&
            steps[step_ + 1] >= policy_.min_scale)
            ++step_;
        else if (last_frame_ms < 0.4 * policy_.target_ms && step_ > 1)
            --step_;
        state_ = {true, steps[step_], policy_.anisotropy};
    }
    was_reduced_ = state_.reduced;
    return state_;
}

void MotionTimings::add(const MotionState& state, double ms) {
    if (state.reduced) {
        moving_ms_.push_back(ms);
        min_scale_ = std::min(min_scale_, state.scale);
        max_scale_ = std::max(max_scale_, state.scale);
    } else {
        full_ms_.push_back(ms);
    }
}

namespace {

std::string median_range(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const double median =
        v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    char buf[96];
    std::snprintf(buf, sizeof buf, "median %.0f ms (%.0f-%.0f)", median, v.front(), v.back());
    return buf;
}

}  // namespace

std::string MotionTimings::summary() const {
    std::string s =
        "view: " + std::to_string(moving_ms_.size() + full_ms_.size()) + " frames timed";
    if (!moving_ms_.empty()) {
        char buf[96];
        std::snprintf(buf, sizeof buf, ": %zu moving at %.0f-%.0f %% resolution, ",
                      moving_ms_.size(), double(min_scale_) * 100.0, double(max_scale_) * 100.0);
        s += buf + median_range(moving_ms_);
    }
    if (!full_ms_.empty())
        s += (moving_ms_.empty() ? ": " : "; ") + std::to_string(full_ms_.size()) + " full, " +
             median_range(full_ms_);
    return s;
}

}  // namespace facet::app
