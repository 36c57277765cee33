#include "tests/support/gl_fixture.h"

#include <unistd.h>

#include <cstdlib>
#include <memory>

#include <doctest/doctest.h>

#include "core/gl/debug.h"

namespace facet::test {

namespace {
std::unique_ptr<gl::Context>& shared_context() {
    static std::unique_ptr<gl::Context> context;
    return context;
}
}  // namespace

void release_gl_context() {
    shared_context().reset();
}

gl::Context& gl_context() {
    auto& context = shared_context();
    if (!context) {
        try {
            context = gl::create_headless_context();
        } catch (const std::exception& e) {
            FAIL("cannot create a headless GL context: " << e.what());
        }
    }
    context->make_current();
    return *context;
}

GlErrorGuard::GlErrorGuard() {
    gl_context();
    start_ = gl::error_count();
}

GlErrorGuard::~GlErrorGuard() {
    const auto now = gl::error_count();
    if (now != start_) {
        std::string text;
        for (const auto& m : gl::recent_errors())
            text += "\n  [" + m.scope + "] " + m.text;
        CHECK_MESSAGE(now == start_, "GL errors during the test:" << text);
    }
}

std::filesystem::path assets_dir() {
    if (const char* env = std::getenv("FACET_ASSETS")) return env;
    std::filesystem::path p = build_assets_dir();
    if (std::filesystem::exists(p / "INDEX.txt")) return std::filesystem::weakly_canonical(p);
    return {};
}

namespace {
std::vector<std::string>& skipped_list() {
    static std::vector<std::string> list;
    return list;
}
}  // namespace

const std::vector<std::string>& skipped_cases() {
    return skipped_list();
}

void skip(const std::string& why) {
    const std::string name = doctest::getContextOptions()->currentTest
                                 ? doctest::getContextOptions()->currentTest->m_name
                                 : "?";
    MESSAGE("SKIPPED: " << why);
    auto& list = skipped_list();
    if (list.empty() || list.back() != name) list.push_back(name);
}

std::filesystem::path asset_or_skip(const std::string& relative) {
    const auto dir = assets_dir();
    if (dir.empty() || !std::filesystem::exists(dir / relative)) {
        const std::string where =
            dir.empty() ? std::string("no assets folder (../shared/assets or $FACET_ASSETS)")
                        : "not in " + dir.string();
        const char* required = std::getenv("FACET_REQUIRE_ASSETS");
        if (required && std::string(required) == "1") {
            FAIL_CHECK("shared asset '" << relative << "' is required (FACET_REQUIRE_ASSETS=1) but "
                                        << where);
        } else {
            skip("shared asset '" + relative + "' not found: " + where);
        }
        return {};
    }
    return dir / relative;
}

std::filesystem::path temp_dir(const std::string& name) {
    // Per process: two test runs at once (two build trees, ctest -j) must not share a folder.
    auto p = std::filesystem::temp_directory_path() /
             ("facet-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
}

}  // namespace facet::test
