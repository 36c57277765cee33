#pragma once
// The light frustum of a directional shadow map, fitted to the scene: an orthographic box
// around all 8 corners of the world bounds in light space, so the map spends its texels on
// the scene and its depth range on the scene's depth only. Plain math (no GL).
#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace facet::passes {

struct ShadowFit {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 view_proj{1.0f};  // world → light clip space ([-1,1]^3)
    float texel_world = 0.0f;   // world size of one texel (the larger of the two axes)
    float depth_range = 0.0f;   // far - near (world units)
    glm::vec2 extent{0.0f};     // world width and height of the box
};

// An up vector for a view looking along `forward` that is never parallel to it: world +Y,
// unless the light is within ~8° of vertical, then world +Z (a light straight down still gets a
// well-defined basis, unlike lookAt with a fixed +Y up).
glm::vec3 shadow_up_vector(const glm::vec3& forward);

// `direction`: where the light travels (normalized or not). `resolution`: map size in texels.
// A margin of one texel in x/y and 1% of the depth range keeps geometry on the bounds inside
// the box. Degenerate (flat or empty) bounds still give an invertible box.
ShadowFit fit_directional_shadow(const Bounds& world_bounds, const glm::vec3& direction,
                                 int resolution);

}  // namespace facet::passes
