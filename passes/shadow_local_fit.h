#pragma once
// Shadow frusta of the local lights (plain math, no GL): a spot light's perspective map and a
// point light's six cube faces, with near and far fitted to the scene bounds (and the light's
// range). Directional maps are passes/shadow_fit.h.
#include <array>

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace facet::passes {

struct LocalShadowFit {
    glm::mat4 view_proj{1.0f};  // spot: world → clip; point: unused (see cube_face_view_proj)
    float near = 0.01f, far = 1.0f;
    // World size of one texel at unit distance from the light along the map's axis.
    float texel_per_distance = 0.0f;
};

// Near and far along directions from `position` that hold the scene bounds (and at most
// `range` when range > 0); near > 0 and far > near always.
glm::vec2 local_depth_range(const Bounds& bounds, const glm::vec3& position, float range);

// A spot light's perspective frustum: the cone (outer angle, a little margin) from its position
// along its direction, square, `resolution` texels wide.
LocalShadowFit fit_spot_shadow(const Bounds& bounds, const Light& light, int resolution);

// A point light's cube: 90° faces from its position.
LocalShadowFit fit_point_shadow(const Bounds& bounds, const Light& light, int resolution);

// World → clip of cube face `face` (GL order +X, -X, +Y, -Y, +Z, -Z) for a lookup with the
// direction from the light (samplerCube convention).
glm::mat4 cube_face_view_proj(const glm::vec3& position, int face, float near, float far);

}  // namespace facet::passes
