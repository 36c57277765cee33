// The doctest main of every test executable.
//
// The shared GL context is destroyed here, before main returns, not by a static destructor during
// exit: the driver then shuts down and joins its worker threads while the process is still
// ordinary. Done during exit, that shutdown ran alongside LeakSanitizer's exit-time check, whose
// tracer now and then crashed suspending a thread on its way out ("Tracer caught signal 11",
// 1 sanitizer run of the suite in 4, always at the end of a test that had passed).
//
// Sanitizer builds then wait for the driver's threads to end (wait_for_driver_threads says why).
//
// Skips (tests/support/gl_fixture.h, test::skip): doctest 2.4 has no run-time skip and would
// count such a case as passed, so main lists the skipped cases after doctest's summary and exits
// kSkipExitCode when nothing failed. CMake declares that code as every test's SKIP_RETURN_CODE;
// each ctest entry runs one case, so ctest reports exactly the skipped cases as skipped.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "tests/support/gl_fixture.h"

namespace {
constexpr int kSkipExitCode = 77;  // tests/CMakeLists.txt: SKIP_RETURN_CODE

#ifdef __SANITIZE_ADDRESS__
// The names of this process's threads other than the calling one (/proc/self/task/*/comm).
std::vector<std::string> other_threads() {
    std::vector<std::string> names;
    const std::string self = std::to_string(gettid());
    std::error_code ec;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
        if (task.path().filename() == self) continue;
        std::ifstream comm(task.path() / "comm");
        std::string name;
        std::getline(comm, name);
        names.push_back(name.empty() ? task.path().filename().string() : name);
    }
    return names;
}

// Sanitizer builds: LeakSanitizer's exit-time check stops every thread from a tracer, and that
// tracer has crashed ("Tracer caught signal 11") when a thread of the driver was still winding
// down as main returned. Wait (boundedly) until the driver's threads are gone, and name any that
// stay, so a crash that comes back says which thread was there.
void wait_for_driver_threads() {
    using namespace std::chrono;
    const auto deadline = steady_clock::now() + seconds(2);
    std::vector<std::string> left = other_threads();
    while (!left.empty() && steady_clock::now() < deadline) {
        std::this_thread::sleep_for(milliseconds(5));
        left = other_threads();
    }
    for (const auto& name : left)
        std::fprintf(stderr, "[facet] thread '%s' still running at exit\n", name.c_str());
}
#else
void wait_for_driver_threads() {}
#endif
}  // namespace

int main(int argc, char** argv) {
    doctest::Context context(argc, argv);
    const int rc = context.run();
    facet::test::release_gl_context();
    wait_for_driver_threads();
    const auto& skipped = facet::test::skipped_cases();
    if (context.shouldExit() || skipped.empty()) return rc;
    std::printf("[facet] %zu test case(s) SKIPPED (not passed):\n", skipped.size());
    for (const auto& name : skipped) std::printf("[facet]   %s\n", name.c_str());
    return rc != 0 ? rc : kSkipExitCode;
}
