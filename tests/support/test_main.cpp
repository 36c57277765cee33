// The doctest main of every test executable.
//
// The shared GL context is destroyed here, before main returns, not by a static destructor during
// exit: the driver then shuts down and joins its worker threads while the process is still
// ordinary. Done during exit, that shutdown ran alongside LeakSanitizer's exit-time check, whose
// tracer now and then crashed suspending a thread on its way out ("Tracer caught signal 11",
// 1 sanitizer run of the suite in 4, always at the end of a test that had passed).
//
// Skips (tests/support/gl_fixture.h, test::skip): doctest 2.4 has no run-time skip and would
// count such a case as passed, so main lists the skipped cases after doctest's summary and exits
// kSkipExitCode when nothing failed. CMake declares that code as every test's SKIP_RETURN_CODE;
// each ctest entry runs one case, so ctest reports exactly the skipped cases as skipped.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>

#include "tests/support/gl_fixture.h"

namespace {
constexpr int kSkipExitCode = 77;  // tests/CMakeLists.txt: SKIP_RETURN_CODE
}

int main(int argc, char** argv) {
    doctest::Context context(argc, argv);
    const int rc = context.run();
    facet::test::release_gl_context();
    const auto& skipped = facet::test::skipped_cases();
    if (context.shouldExit() || skipped.empty()) return rc;
    std::printf("[facet] %zu test case(s) SKIPPED (not passed):\n", skipped.size());
    for (const auto& name : skipped)
        std::printf("[facet]   %s\n", name.c_str());
    return rc != 0 ? rc : kSkipExitCode;
}
