#include "passes/shadow_local_fit.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "passes/shadow_fit.h"

namespace facet::passes {

glm::vec2 local_depth_range(const Bounds& bounds, const glm::vec3& position, float range) {
    Bounds b = bounds;
    if (!b.valid()) {
        b.min = glm::vec3(-1.0f);
        b.max = glm::vec3(1.0f);
    }
    // The farthest corner bounds every distance to the scene; 0.1 % of it (at least 1e-4 of
    // the scene size) keeps depth precision without clipping what touches the light.
    float far = 0.0f;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                               (i & 4) ? b.max.z : b.min.z);
        far = std::max(far, glm::length(corner - position));
    }
    far = std::max(far * 1.01f, 1e-3f);
    if (range > 0.0f) far = std::min(far, range);
    const float near = std::max(far * 1e-3f, 1e-4f * std::max(b.radius(), 1e-3f));
    return {near, std::max(far, near * 2.0f)};
}

LocalShadowFit fit_spot_shadow(const Bounds& bounds, const Light& light, int resolution) {
    LocalShadowFit fit;
    const glm::vec2 nf = local_depth_range(bounds, light.position, light.range);
    fit.near = nf.x;
    fit.far = nf.y;
    glm::vec3 dir = light.direction;
    if (!(glm::dot(dir, dir) > 1e-20f)) dir = glm::vec3(0, -1, 0);
    dir = glm::normalize(dir);
    // The cone and one texel of margin each side, at most 170°.
    const int res = std::max(resolution, 4);
    const float half = std::clamp(light.outer_cone_angle, 1e-3f, 1.48f);
    const float tan_half = std::tan(half) * float(res) / float(res - 2);
    const float fov = std::min(2.0f * std::atan(tan_half), glm::radians(170.0f));
    const glm::mat4 view = glm::lookAt(light.position, light.position + dir, shadow_up_vector(dir));
    fit.view_proj = glm::perspective(fov, 1.0f, fit.near, fit.far) * view;
    fit.texel_per_distance = 2.0f * std::tan(fov * 0.5f) / float(res);
    return fit;
}

LocalShadowFit fit_point_shadow(const Bounds& bounds, const Light& light, int resolution) {
    LocalShadowFit fit;
    const glm::vec2 nf = local_depth_range(bounds, light.position, light.range);
    fit.near = nf.x;
    fit.far = nf.y;
    // A face spans [-1, 1] at unit distance: 2 / resolution per texel at its centre.
    fit.texel_per_distance = 2.0f / float(std::max(resolution, 1));
    return fit;
}

glm::mat4 cube_face_view_proj(const glm::vec3& position, int face, float near, float far) {
    static const glm::vec3 kForward[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                          {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    static const glm::vec3 kUp[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                     {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    const int f = std::clamp(face, 0, 5);
    const glm::mat4 view = glm::lookAt(position, position + kForward[f], kUp[f]);
    return glm::perspective(glm::radians(90.0f), 1.0f, near, far) * view;
}

}  // namespace facet::passes
