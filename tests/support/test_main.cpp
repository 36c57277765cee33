// The doctest main of every test executable.
//
// The shared GL context is destroyed here, before main returns, not by a static destructor during
// exit: the driver then shuts down and joins its worker threads while the process is still
// ordinary. Done during exit, that shutdown ran alongside LeakSanitizer's exit-time check, whose
// tracer now and then crashed suspending a thread on its way out ("Tracer caught signal 11",
// 1 sanitizer run of the suite in 4, always at the end of a test that had passed).
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include "tests/support/gl_fixture.h"

int main(int argc, char** argv) {
    doctest::Context context(argc, argv);
    const int rc = context.run();
    facet::test::release_gl_context();
    return rc;
}
