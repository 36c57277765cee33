#pragma once
// Shared helpers for tests: one headless GL context per test binary, a guard that fails the
// test on any GL error, and the shared assets folder (tests skip with a message without it).
#include <filesystem>
#include <string>
#include <vector>

#include "core/build_paths.h"
#include "core/gl/context.h"

namespace facet::test {

// Compiled in from the build (generated test_paths.cpp): ../shared/assets beside the source tree,
// and the folder of the test executables.
const char* build_assets_dir();
const char* build_test_bin_dir();
#define FACET_TEST_BIN_DIR (::facet::test::build_test_bin_dir())

// The process-wide headless context (created on first use, made current). Fails the test
// (doctest REQUIRE) if no context can be made.
gl::Context& gl_context();
// Destroys that context now (test_main.cpp calls it when the tests are done), so the GL driver
// shuts down and joins its threads before exit rather than during it.
void release_gl_context();

// Construct at the top of a GL test: makes the context current, and at scope exit CHECKs that
// no GL error was reported since construction (printing the messages if any).
class GlErrorGuard {
public:
    GlErrorGuard();
    ~GlErrorGuard();

private:
    unsigned long long start_;
};

// Marks the running test case as skipped, with the reason; the caller then returns. A skip is
// never a pass: test_main.cpp lists the skipped cases and exits 77, which ctest (the suite's
// SKIP_RETURN_CODE) counts as "skipped" — each ctest entry runs one case.
void skip(const std::string& why);
// How many test cases of this process called skip(), and their names.
const std::vector<std::string>& skipped_cases();

// ../shared/assets relative to the source tree, or $FACET_ASSETS. Empty path if absent.
std::filesystem::path assets_dir();
// Path of a file under the assets dir. If it is absent: with FACET_REQUIRE_ASSETS=1 (CI sets it)
// the test fails naming the file; otherwise the test case is skipped (skip()). Either way the
// path returned is empty and the caller returns.
std::filesystem::path asset_or_skip(const std::string& relative);

// A fresh temporary directory for the test's outputs.
std::filesystem::path temp_dir(const std::string& name);

}  // namespace facet::test
