#pragma once
// The viewer's camera: an orbit camera (rotate, pan, zoom about a target; F frames the scene)
// and a fly camera (WASD + mouse look). Pure math on facet::Camera, so it is testable without
// a window. Until the user moves it, camera() returns the camera it was reset to, exactly: the
// window's first frames match `facet render` with the same options.
#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace facet::app {

class CameraController {
public:
    enum class Mode { Orbit, Fly };

    // Starts from `camera` (orbiting its target) around a scene with `bounds`.
    void reset(const Camera& camera, const Bounds& bounds);
    const Camera& camera() const { return camera_; }
    Mode mode() const { return mode_; }
    void set_mode(Mode mode);

    // Orbit: drag in pixels (left button). 0.3 degrees per pixel.
    void rotate(float dx_px, float dy_px);
    // Orbit: drag in pixels (right button or shift + left); moves the target in the view plane
    // so that the point under the cursor follows it.
    void pan(float dx_px, float dy_px, float viewport_height_px);
    // Orbit: wheel steps (positive = closer); each step scales the distance by 0.9.
    void zoom(float steps);
    // Orbit: looks at the bounds from the current direction, at the framing distance.
    void frame(const Bounds& bounds);
    // Fly: `move` is (right, up, forward) in -1..1 per axis, seconds elapsed; look in pixels.
    void fly(const glm::vec3& move, float dt_seconds, float look_dx_px, float look_dy_px);
    // Fly speed in scene radii per second (the wheel changes it in fly mode).
    void scale_fly_speed(float factor);

    float yaw_deg() const { return yaw_; }
    float pitch_deg() const { return pitch_; }
    float distance() const { return distance_; }
    const glm::vec3& target() const { return target_; }

private:
    void update();  // camera_ from yaw/pitch/distance/target, near/far fitted to the bounds
    Camera camera_;
    Bounds bounds_;
    Mode mode_ = Mode::Orbit;
    glm::vec3 target_{0.0f};
    float yaw_ = 0, pitch_ = 0, distance_ = 1;
    float radius_ = 1;
    float fly_speed_ = 0.5f;  // radii per second
};

// Direction from the target towards the camera for yaw/pitch in degrees (yaw 0 = +Z, 90 = +X).
glm::vec3 orbit_direction(float yaw_deg, float pitch_deg);

}  // namespace facet::app
