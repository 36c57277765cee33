#pragma once
// The repeat set of the sheen environment (passes/registry.cpp registers it):
//   "sheen_scene"  one element (0) when some material of the scene has a sheen
//                  (KHR_materials_sheen: Material::uses_sheen()), else none.
// The shipped IBL pipelines repeat their SheenPrefilter over it, so a scene without sheen
// compiles without it (culled: no bake, no cube memory) and PBRForward's `sheen_prefiltered`
// input takes its fallback (which only sheen draws would read).
#include <vector>

#include "core/scene/scene.h"
#include "graph/pass_registry.h"

namespace facet::passes {

inline constexpr const char* kSheenSceneSet = "sheen_scene";

std::vector<int> sheen_scene(const Scene* scene);

graph::RepeatSet sheen_repeat_set();

}  // namespace facet::passes
