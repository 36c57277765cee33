#include "passes/reference_passes.h"

#include "passes/registry.h"

namespace facet::passes {

const graph::PassRegistry& reference_registry() {
    static const graph::PassRegistry registry = [] {
        graph::PassRegistry r;
        for (const auto& t : builtin_registry().types()) r.add(t);
        for (auto declare : {declare_ReferenceShadow, declare_ShadowMask, declare_Downsample}) {
            graph::PassType t = declare();
            if (!r.find(t.name)) r.add(std::move(t));
        }
        return r;
    }();
    return registry;
}

}  // namespace facet::passes
