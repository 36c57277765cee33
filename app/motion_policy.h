#pragma once
// `facet view` on slow GL (llvmpipe: one full frame of the helmet takes a second or more):
// while the camera moves, the viewer renders a cheaper frame — fewer pixels (dynamic
// resolution, scaled up by the blit to the window) and, optionally, some passes switched off —
// and once the camera has rested for `settle_s` it renders the full frame again. The choice is
// pure logic on the camera and the measured frame times (no GL), so it is tested on its own;
// the Host applies it (Host::set_motion_state).
#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace facet::app {

struct MotionPolicy {
    bool enabled = true;
    // A moving frame aims at this many milliseconds (about 15 frames a second).
    double target_ms = 66.0;
    // The resolution never drops below this factor per axis (1/8: 160x90 of 1280x720).
    float min_scale = 0.125f;
    // The full frame comes back once the camera has not moved for this long.
    double settle_s = 0.3;
    // Anisotropic filtering is capped at this while moving (1: trilinear; 16: no cap).
    float anisotropy = 1.0f;
    // Passes switched off while moving (by name, as --disable), e.g. "bloom" or "ssao".
    std::vector<std::string> disable;
};

// What the Host renders now.
struct MotionState {
    bool reduced = false;      // true while moving (and the policy is on)
    float scale = 1.0f;        // per-axis resolution factor; 1 when not reduced
    float anisotropy = 16.0f;  // the textures' anisotropic filtering cap (16: as uploaded)
    bool operator==(const MotionState&) const = default;
};

// The resolution steps: each costs about half the pixels of the one before.
const std::vector<float>& motion_scale_steps();

class MotionGovernor {
public:
    explicit MotionGovernor(MotionPolicy policy = {}) : policy_(std::move(policy)) {}

    // Called once per frame, before rendering it: `camera` is this frame's camera, `now` the time
    // in seconds, `last_frame_ms` how long the previous frame took (render + present). Returns
    // the state to render this frame with.
    MotionState update(const Camera& camera, double now, double last_frame_ms);

    const MotionPolicy& policy() const { return policy_; }
    MotionPolicy& policy() { return policy_; }
    const MotionState& state() const { return state_; }

private:
    // The step whose pixel share brings `full_ms` (the cost at scale 1) to the target.
    std::size_t step_for(double full_ms) const;

    MotionPolicy policy_;
    MotionState state_;
    bool have_camera_ = false;
    Camera last_camera_;
    double last_move_ = -1e30;
    double full_ms_ = 0.0;      // the last full frame's time
    std::size_t step_ = 0;      // index into motion_scale_steps() while reduced
    bool was_reduced_ = false;  // the frame before this one was rendered reduced
};

// The frames of a `facet view --frames N` run by state, for its closing line.
class MotionTimings {
public:
    void add(const MotionState& state, double ms);
    // "view: 29 frames timed: 24 moving at 25-38 % resolution, median 71 ms (64-95);
    //  5 full, median 1450 ms (1390-1510)"
    std::string summary() const;

private:
    std::vector<double> moving_ms_, full_ms_;
    float min_scale_ = 1.0f, max_scale_ = 0.0f;
};

// True when the two cameras give different images (pose, lens or clip planes).
bool camera_moved(const Camera& a, const Camera& b);

}  // namespace facet::app
