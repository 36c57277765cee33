// The default 3/4 view: the tightest distance at which the instance boxes fit the image.
#include "core/scene/framing.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace facet {

namespace {

constexpr float kDefaultPitch = 20.0f, kFlatPitch = 45.0f;
constexpr float kFlatRatio = 0.35f;  // height / footprint below which the pitch rises

void add_corners(std::vector<glm::vec3>& out, const Bounds& b) {
    if (!b.valid()) return;
    for (int i = 0; i < 8; ++i)
        out.emplace_back((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                         (i & 4) ? b.max.z : b.min.z);
}

// The camera frame for a view direction (from the target towards the eye).
struct Basis {
    glm::vec3 back, right, up;  // back = towards the eye
};
Basis basis(float yaw_deg, float pitch_deg) {
    const float yaw = glm::radians(yaw_deg);
    const float pitch = glm::radians(std::clamp(pitch_deg, -89.0f, 89.0f));
    Basis b;
    b.back = glm::vec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                       std::cos(yaw) * std::cos(pitch));
    b.right = glm::normalize(glm::cross(-b.back, glm::vec3(0, 1, 0)));
    b.up = glm::cross(b.right, -b.back);
    return b;
}

// The smallest eye distance from `target` (along back) at which every point projects within
// tan_x / tan_y (the half-extents at unit depth, margin included). A point q off the target,
// at height z = dot(q, back) towards the eye, lies at depth D − z and needs
// |dot(q, right)| <= tan_x (D − z): D >= z + |x| / tan_x (the same for y). `min_gap` keeps the
// nearest point that far in front of the eye even when it sits on the axis.
float fit_distance(const std::vector<glm::vec3>& points, glm::vec3 target, const Basis& b,
                   float tan_x, float tan_y, float min_gap) {
    float d = -std::numeric_limits<float>::max();
    for (const auto& p : points) {
        const glm::vec3 q = p - target;
        const float z = glm::dot(q, b.back);
        const float need =
            std::max(std::abs(glm::dot(q, b.right)) / tan_x, std::abs(glm::dot(q, b.up)) / tan_y);
        d = std::max({d, z + need, z + min_gap});
    }
    return d;
}

// The centre of the points' projected extent, in NDC units of the fitted half-extents.
glm::vec2 projected_centre(const std::vector<glm::vec3>& points, glm::vec3 target, const Basis& b,
                           float dist, float tan_x, float tan_y) {
    glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const auto& p : points) {
        const glm::vec3 q = p - target;
        const float depth = dist - glm::dot(q, b.back);
        const glm::vec2 s(glm::dot(q, b.right) / (depth * tan_x),
                          glm::dot(q, b.up) / (depth * tan_y));
        lo = glm::min(lo, s);
        hi = glm::max(hi, s);
    }
    return (lo + hi) * 0.5f;
}

}  // namespace

float framing_pitch(const Bounds& bounds) {
    if (!bounds.valid()) return kDefaultPitch;
    const glm::vec3 e = bounds.extent();
    const float footprint = std::max(e.x, e.z);
    if (!(footprint > 0.0f) || !std::isfinite(footprint)) return kDefaultPitch;
    const float flatness = std::clamp((kFlatRatio - e.y / footprint) / kFlatRatio, 0.0f, 1.0f);
    return kDefaultPitch + (kFlatPitch - kDefaultPitch) * flatness;
}

std::vector<glm::vec3> framing_points(const Scene& scene) {
    std::vector<glm::vec3> points;
    points.reserve(scene.instances.size() * 8);
    for (const auto& inst : scene.instances)
        add_corners(points, scene.instance_bounds(inst));
    if (points.empty()) add_corners(points, scene.bounds);
    return points;
}

Camera frame_points(const std::vector<glm::vec3>& input, float aspect, const FramingOptions& o) {
    Bounds box;
    for (const auto& p : input)
        if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) box.extend(p);
    std::vector<glm::vec3> points;
    float size = box.valid() ? glm::length(box.extent()) : 0.0f;
    if (box.valid() && size > 1e-6f * std::max(1.0f, glm::length(box.center()))) {
        for (const auto& p : input)
            if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) points.push_back(p);
    } else {  // nothing, or a point: a unit box about it
        const glm::vec3 c = box.valid() ? box.center() : glm::vec3(0.0f);
        Bounds unit;
        unit.extend(c - glm::vec3(0.5f));
        unit.extend(c + glm::vec3(0.5f));
        add_corners(points, unit);
        box = unit;
        size = glm::length(unit.extent());
    }
    const float a = aspect > 0.0f && std::isfinite(aspect) ? aspect : 1.0f;
    const float pitch = o.pitch_deg < -90.0f ? kDefaultPitch : o.pitch_deg;
    const Basis b = basis(o.yaw_deg, pitch);
    const float fill = std::clamp(o.fill, 0.05f, 1.0f);
    const float tan_y = std::tan(o.yfov * 0.5f) * fill, tan_x = tan_y * a;
    const float min_gap = 1e-3f * size;

    // Aimed at the box centre, a perspective view of a 3/4 box is a little lopsided (the near
    // corners spread more): re-aim at the projected extent's centre a few times and keep the
    // aim that needs the shortest distance. The distance is exact for whichever aim is kept.
    glm::vec3 target = box.center(), best = target;
    float best_dist = fit_distance(points, target, b, tan_x, tan_y, min_gap);
    for (int i = 0; i < 4; ++i) {
        const float dist = fit_distance(points, target, b, tan_x, tan_y, min_gap);
        if (dist < best_dist) {
            best_dist = dist;
            best = target;
        }
        const glm::vec2 c = projected_centre(points, target, b, dist, tan_x, tan_y);
        if (std::abs(c.x) < 1e-4f && std::abs(c.y) < 1e-4f) break;
        target += b.right * (c.x * tan_x * dist) + b.up * (c.y * tan_y * dist);
    }
    {
        const float dist = fit_distance(points, target, b, tan_x, tan_y, min_gap);
        if (dist < best_dist) {
            best_dist = dist;
            best = target;
        }
    }

    Camera cam;
    cam.name = "framing";
    cam.target = best;
    cam.position = best + b.back * best_dist;
    cam.up = glm::vec3(0, 1, 0);
    cam.yfov = o.yfov;
    float near = std::numeric_limits<float>::max(), far = 0.0f;
    for (const auto& p : points) {
        const float depth = best_dist - glm::dot(p - best, b.back);
        near = std::min(near, depth);
        far = std::max(far, depth);
    }
    // Every point lies in front of the eye (min_gap); the planes leave a little room around them.
    cam.zfar = std::max(far * 1.05f, 1e-4f);
    cam.znear = std::max(near * 0.9f, cam.zfar * 1e-5f);
    return cam;
}

Camera framing_camera(const Scene& scene, float aspect, const FramingOptions& options) {
    FramingOptions o = options;
    if (o.pitch_deg < -90.0f) o.pitch_deg = framing_pitch(scene.bounds);
    return frame_points(framing_points(scene), aspect, o);
}

}  // namespace facet
