#include "passes/shadow_sets.h"

namespace facet::passes {
namespace {

template <typename Keep> std::vector<int> casters(const Scene* scene, Keep keep) {
    std::vector<int> out;
    if (!scene) return out;
    for (std::size_t i = 0; i < scene->lights.size(); ++i)
        if (scene->lights[i].casts_shadow && keep(scene->lights[i].type)) out.push_back(int(i));
    return out;
}

}  // namespace

std::vector<int> map_shadow_lights(const Scene* scene) {
    return casters(scene, [](LightType t) { return t != LightType::Point; });
}

std::vector<int> cube_shadow_lights(const Scene* scene) {
    return casters(scene, [](LightType t) { return t == LightType::Point; });
}

std::vector<graph::RepeatSet> shadow_repeat_sets() {
    return {
        {kShadowLightsSet, "directional and spot lights that cast shadows (a scene light each)",
         map_shadow_lights},
        {kPointShadowLightsSet, "point lights that cast shadows (a scene light each)",
         cube_shadow_lights},
    };
}

}  // namespace facet::passes
