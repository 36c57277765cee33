#pragma once
// Shared helpers for tests: one headless GL context per test binary, a guard that fails the
// test on any GL error, and the shared assets folder (tests skip with a message without it).
#include <filesystem>
#include <string>

#include "core/gl/context.h"

namespace facet::test {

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

// ../shared/assets relative to the source tree, or $FACET_ASSETS. Empty path if absent.
std::filesystem::path assets_dir();
// Path of a file under the assets dir, or empty (and a MESSAGE saying the test skips) if absent.
std::filesystem::path asset_or_skip(const std::string& relative);

// A fresh temporary directory for the test's outputs.
std::filesystem::path temp_dir(const std::string& name);

}  // namespace facet::test
