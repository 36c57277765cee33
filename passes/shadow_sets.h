#pragma once
// The repeat sets of the shadow passes, registered with the pass types (passes/registry.cpp):
//   "shadow_lights"        directional and spot lights that cast shadows, a directional light
//                          once per cascade (Light::shadow_cascades) (ShadowDepth, 2D maps in
//                          one array texture, one layer each)
//   "point_shadow_lights"  point lights that cast shadows (PointShadowDepth, one cube each)
// An element is the scene light's index (Scene::lights; ShadowViewRecord::light), with the cascade
// in the bits above kShadowCascadeShift: cascade 0 is the light index itself, so a scene
// without cascades has exactly the elements it always had. A light's cascades are consecutive
// elements, hence consecutive layers of the array (PBRForward adds the cascade to the layer).
#include <vector>

#include "core/scene/scene.h"
#include "graph/pass_registry.h"

namespace facet::passes {

inline constexpr const char* kShadowLightsSet = "shadow_lights";
inline constexpr const char* kPointShadowLightsSet = "point_shadow_lights";

inline constexpr int kShadowCascadeShift = 16;  // scene lights < 65536
inline constexpr int shadow_element(int light, int cascade) {
    return light | (cascade << kShadowCascadeShift);
}
inline constexpr int element_light(int element) {
    return element & ((1 << kShadowCascadeShift) - 1);
}
inline constexpr int element_cascade(int element) {
    return element >> kShadowCascadeShift;
}

// A directional light's cascade count, clamped to 1..kMaxShadowCascades (1 for other kinds).
int cascade_count(const Light& light);

// Elements that render a 2D shadow map: directional casters (once per cascade) and spot
// casters, in scene order.
std::vector<int> map_shadow_lights(const Scene* scene);
// Scene lights that render a cube shadow map: point casters, in order.
std::vector<int> cube_shadow_lights(const Scene* scene);

std::vector<graph::RepeatSet> shadow_repeat_sets();

}  // namespace facet::passes
