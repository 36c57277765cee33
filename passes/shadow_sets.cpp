#include "passes/shadow_sets.h"

#include <algorithm>

#include "core/log.h"

namespace facet::passes {

int cascade_count(const Light& light) {
    return light.type == LightType::Directional
               ? std::clamp(light.shadow_cascades, 1, kMaxShadowCascades)
               : 1;
}

std::vector<int> map_shadow_lights(const Scene* scene) {
    std::vector<int> out;
    if (!scene) return out;
    for (std::size_t i = 0; i < scene->lights.size(); ++i) {
        const Light& l = scene->lights[i];
        if (!l.casts_shadow || l.type == LightType::Point) continue;
        if (i >= (std::size_t(1) << kShadowCascadeShift)) {
            // The element keeps the light index in its low bits: past them it would name another.
            log::error("light {}: no shadow map, only scene lights 0..{} can cast a directional or "
                       "spot shadow",
                       i, (1 << kShadowCascadeShift) - 1);
            continue;
        }
        for (int c = 0; c < cascade_count(l); ++c)
            out.push_back(shadow_element(int(i), c));
    }
    return out;
}

std::vector<int> cube_shadow_lights(const Scene* scene) {
    std::vector<int> out;
    if (!scene) return out;
    for (std::size_t i = 0; i < scene->lights.size(); ++i)
        if (scene->lights[i].casts_shadow && scene->lights[i].type == LightType::Point)
            out.push_back(int(i));
    return out;
}

std::vector<graph::RepeatSet> shadow_repeat_sets() {
    return {
        {kShadowLightsSet,
         "directional and spot lights that cast shadows (a scene light each; a directional light "
         "once per cascade)",
         map_shadow_lights},
        {kPointShadowLightsSet, "point lights that cast shadows (a scene light each)",
         cube_shadow_lights},
    };
}

}  // namespace facet::passes
