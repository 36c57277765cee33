#include "passes/shadow_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace facet::passes {

glm::vec3 shadow_up_vector(const glm::vec3& forward) {
    const glm::vec3 f = glm::normalize(forward);
    return std::abs(f.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
}

ShadowFit fit_directional_shadow(const Bounds& world_bounds, const glm::vec3& direction,
                                 int resolution) {
    ShadowFit fit;
    glm::vec3 dir = direction;
    if (!(glm::dot(dir, dir) > 1e-20f)) dir = glm::vec3(0, -1, 0);
    dir = glm::normalize(dir);
    Bounds b = world_bounds;
    if (!b.valid()) {
        b.min = glm::vec3(-1.0f);
        b.max = glm::vec3(1.0f);
    }
    const glm::vec3 center = b.center();
    const float radius = std::max(b.radius(), 1e-3f);
    // Eye on the light side of the bounds; the box below is what matters, not the eye.
    fit.view = glm::lookAt(center - dir * (2.0f * radius), center, shadow_up_vector(dir));

    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                               (i & 4) ? b.max.z : b.min.z);
        const glm::vec3 p = glm::vec3(fit.view * glm::vec4(corner, 1.0f));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // Never a zero-size box (a flat plane seen edge-on, a single point).
    const float min_size = radius * 1e-3f;
    for (int a = 0; a < 3; ++a) {
        if (hi[a] - lo[a] < min_size) {
            const float mid = 0.5f * (hi[a] + lo[a]);
            lo[a] = mid - 0.5f * min_size;
            hi[a] = mid + 0.5f * min_size;
        }
    }
    const int res = std::max(resolution, 1);
    // One texel of margin on each side in x/y (the size grows by 2 texels of the final size).
    const glm::vec2 size(hi.x - lo.x, hi.y - lo.y);
    const glm::vec2 margin = size / float(std::max(res - 2, 1));
    lo.x -= margin.x;
    hi.x += margin.x;
    lo.y -= margin.y;
    hi.y += margin.y;
    const float zpad = 0.01f * (hi.z - lo.z) + 1e-4f * radius;
    lo.z -= zpad;
    hi.z += zpad;
    // View space looks down -z: near = -hi.z, far = -lo.z.
    fit.projection = glm::ortho(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z);
    fit.view_proj = fit.projection * fit.view;
    fit.extent = glm::vec2(hi.x - lo.x, hi.y - lo.y);
    fit.texel_world = std::max(fit.extent.x, fit.extent.y) / float(res);
    fit.depth_range = hi.z - lo.z;
    return fit;
}

}  // namespace facet::passes
