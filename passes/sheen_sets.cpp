#include "passes/sheen_sets.h"

namespace facet::passes {

std::vector<int> sheen_scene(const Scene* scene) {
    if (scene)
        for (const Material& m : scene->materials)
            if (m.uses_sheen()) return {0};
    return {};
}

graph::RepeatSet sheen_repeat_set() {
    return {kSheenSceneSet,
            "one element when some material has a sheen (KHR_materials_sheen), else none",
            sheen_scene};
}

}  // namespace facet::passes
