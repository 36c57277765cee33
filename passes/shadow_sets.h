#pragma once
// The repeat sets of the shadow passes, registered with the pass types (passes/registry.cpp):
//   "shadow_lights"        directional and spot lights that cast shadows (ShadowDepth, 2D maps
//                          in one array texture, one layer each)
//   "point_shadow_lights"  point lights that cast shadows (PointShadowDepth, one cube each)
// An element is the scene light's index (Scene::lights, FrameData::shadows).
#include <vector>

#include "core/scene/scene.h"
#include "graph/pass_registry.h"

namespace facet::passes {

inline constexpr const char* kShadowLightsSet = "shadow_lights";
inline constexpr const char* kPointShadowLightsSet = "point_shadow_lights";

// Scene lights (indices) that render a 2D shadow map: directional and spot casters, in order.
std::vector<int> map_shadow_lights(const Scene* scene);
// Scene lights that render a cube shadow map: point casters, in order.
std::vector<int> cube_shadow_lights(const Scene* scene);

std::vector<graph::RepeatSet> shadow_repeat_sets();

}  // namespace facet::passes
