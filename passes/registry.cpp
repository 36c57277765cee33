// The list of built-in pass types. Adding a pass type: its source file (which defines
// `graph::PassType declare_<Name>()`), its shaders, and one line below.
#include "passes/registry.h"

namespace facet::passes {

#define FACET_PASS_LIST(X) /* X(ShadowDepth) X(PBRForward) ... added as passes land */

#define FACET_DECLARE(Name) graph::PassType declare_##Name();
FACET_PASS_LIST(FACET_DECLARE)
#undef FACET_DECLARE

const graph::PassRegistry& builtin_registry() {
    static const graph::PassRegistry registry = [] {
        graph::PassRegistry r;
#define FACET_ADD(Name) r.add(declare_##Name());
        FACET_PASS_LIST(FACET_ADD)
#undef FACET_ADD
        return r;
    }();
    return registry;
}

}  // namespace facet::passes
