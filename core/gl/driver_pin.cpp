#include "core/gl/driver_pin.h"

#include <dlfcn.h>

#include <initializer_list>

namespace facet::gl {

#ifdef __SANITIZE_ADDRESS__
void pin_driver_for_leak_checks() {
    static const bool pinned = [] {
        // A library that is absent is simply not pinned: the context creation that follows
        // reports a missing driver itself.
        for (const char* lib : {"/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so", "libEGL_mesa.so.0",
                                "libGLX_mesa.so.0"})
            dlopen(lib, RTLD_NOW | RTLD_NODELETE);
        return true;
    }();
    (void)pinned;
}
#else
void pin_driver_for_leak_checks() {}
#endif

}  // namespace facet::gl
