#include "app/camera_control.h"

#include <algorithm>
#include <cmath>

#include "app/scene_loader.h"

namespace facet::app {

namespace {
constexpr float kDegPerPixel = 0.3f;
constexpr float kMaxPitch = 89.0f;
}  // namespace

glm::vec3 orbit_direction(float yaw_deg, float pitch_deg) {
    const float y = glm::radians(yaw_deg), p = glm::radians(pitch_deg);
    return {std::sin(y) * std::cos(p), std::sin(p), std::cos(y) * std::cos(p)};
}

void CameraController::reset(const Camera& camera, const Bounds& bounds) {
    camera_ = camera;
    bounds_ = bounds;
    radius_ = bounds.valid() && bounds.radius() > 1e-6f ? bounds.radius() : 1.0f;
    target_ = camera.target;
    const glm::vec3 v = camera.position - camera.target;
    distance_ = glm::length(v);
    if (!(distance_ > 1e-6f)) {
        distance_ = radius_ * kDefaultOrbitDistance;
        yaw_ = 0;
        pitch_ = 0;
    } else {
        pitch_ = glm::degrees(std::asin(std::clamp(v.y / distance_, -1.0f, 1.0f)));
        yaw_ = glm::degrees(std::atan2(v.x, v.z));
    }
    // camera_ stays exactly as given until the first move.
}

void CameraController::set_mode(Mode mode) {
    if (mode == mode_) return;
    if (mode == Mode::Orbit) {
        // Orbit about the point the fly camera looks at, at the same distance.
        target_ = camera_.position - orbit_direction(yaw_, pitch_) * distance_;
    }
    mode_ = mode;
}

void CameraController::update() {
    pitch_ = std::clamp(pitch_, -kMaxPitch, kMaxPitch);
    if (yaw_ > 180.0f) yaw_ -= 360.0f;
    if (yaw_ < -180.0f) yaw_ += 360.0f;
    distance_ = std::clamp(distance_, radius_ * 1e-3f, radius_ * 1e3f);
    // In both modes the camera looks along -orbit_direction; orbit keeps the target fixed, fly
    // keeps the position fixed.
    const glm::vec3 dir = orbit_direction(yaw_, pitch_);
    if (mode_ == Mode::Orbit) {
        camera_.position = target_ + dir * distance_;
    } else {
        target_ = camera_.position - dir * distance_;
    }
    camera_.target = camera_.position - dir * distance_;
    camera_.up = {0, 1, 0};
    // Near/far around the scene's bounding sphere (as orbit_camera fits them).
    const glm::vec3 c = bounds_.valid() ? bounds_.center() : glm::vec3(0.0f);
    const float d = glm::dot(c - camera_.position, -dir);
    const float margin = radius_ * 1.05f + 1e-4f;
    const float far = std::max(d + margin, 1e-3f);
    camera_.znear = std::max(d - margin, far * 1e-4f);
    camera_.zfar = std::max(far, camera_.znear * 2.0f);
}

void CameraController::rotate(float dx, float dy) {
    yaw_ -= dx * kDegPerPixel;
    pitch_ += dy * kDegPerPixel;
    update();
}

void CameraController::pan(float dx, float dy, float viewport_h) {
    if (mode_ != Mode::Orbit) return;
    // World units per pixel at the target's depth.
    const float h = std::max(viewport_h, 1.0f);
    const float units = 2.0f * distance_ * std::tan(camera_.yfov * 0.5f) / h;
    const glm::vec3 fwd = -orbit_direction(yaw_, pitch_);
    const glm::vec3 right = glm::normalize(glm::cross(fwd, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, fwd);
    target_ += (-right * dx + up * dy) * units;
    update();
}

void CameraController::zoom(float steps) {
    if (mode_ == Mode::Fly) {
        scale_fly_speed(std::pow(1.25f, steps));
        return;
    }
    distance_ *= std::pow(0.9f, steps);
    update();
}

void CameraController::frame(const Bounds& bounds) {
    bounds_ = bounds;
    radius_ = bounds.valid() && bounds.radius() > 1e-6f ? bounds.radius() : 1.0f;
    mode_ = Mode::Orbit;
    target_ = bounds.valid() ? bounds.center() : glm::vec3(0.0f);
    distance_ = radius_ * kDefaultOrbitDistance;
    update();
}

void CameraController::fly(const glm::vec3& move, float dt, float look_dx, float look_dy) {
    if (mode_ != Mode::Fly) return;
    yaw_ -= look_dx * kDegPerPixel * 0.5f;
    pitch_ += look_dy * kDegPerPixel * 0.5f;
    pitch_ = std::clamp(pitch_, -kMaxPitch, kMaxPitch);
    const glm::vec3 fwd = -orbit_direction(yaw_, pitch_);
    const glm::vec3 right = glm::normalize(glm::cross(fwd, glm::vec3(0, 1, 0)));
    const glm::vec3 up(0, 1, 0);
    camera_.position += (right * move.x + up * move.y + fwd * move.z) * (fly_speed_ * radius_ * dt);
    update();
}

void CameraController::scale_fly_speed(float factor) {
    fly_speed_ = std::clamp(fly_speed_ * factor, 0.01f, 100.0f);
}

}  // namespace facet::app
