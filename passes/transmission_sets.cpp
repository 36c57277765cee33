#include "passes/transmission_sets.h"

namespace facet::passes {

std::vector<int> transmissive_scene(const Scene* scene) {
    if (scene)
        for (const Material& m : scene->materials)
            if (m.uses_transmission()) return {0};
    return {};
}

graph::RepeatSet transmission_repeat_set() {
    return {kTransmissiveSceneSet,
            "one element when some material transmits (KHR_materials_transmission), else none",
            transmissive_scene};
}

}  // namespace facet::passes
