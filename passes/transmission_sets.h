#pragma once
// The repeat set of the transmission passes (passes/registry.cpp registers it):
//   "transmissive_scene"  one element (0) when some material of the scene transmits
//                         (KHR_materials_transmission: Material::uses_transmission()), else none.
// The shipped pipelines repeat their opaque scene-colour pass and its mip chain over it, so a
// scene without transmission compiles without them (culled: no pass work, no scene-colour memory)
// and PBRForward's `scene_color` input takes its fallback (transmission shades as opaque).
#include <vector>

#include "core/scene/scene.h"
#include "graph/pass_registry.h"

namespace facet::passes {

inline constexpr const char* kTransmissiveSceneSet = "transmissive_scene";

std::vector<int> transmissive_scene(const Scene* scene);

graph::RepeatSet transmission_repeat_set();

}  // namespace facet::passes
