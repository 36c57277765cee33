// The windowed context without a display: a clear ContextError that points at `facet render`.
#include <cstdlib>
#include <string>

#include <doctest/doctest.h>

#include "core/gl/context.h"

using namespace facet;

namespace {
struct EnvUnset {
    std::string name, saved;
    bool had = false;
    explicit EnvUnset(std::string n) : name(std::move(n)) {
        if (const char* v = std::getenv(name.c_str())) {
            saved = v;
            had = true;
        }
        unsetenv(name.c_str());
    }
    ~EnvUnset() {
        if (had) setenv(name.c_str(), saved.c_str(), 1);
    }
};
}  // namespace

TEST_CASE("WindowContext without a display throws a ContextError suggesting `facet render`") {
    EnvUnset display("DISPLAY"), wayland("WAYLAND_DISPLAY");
    gl::WindowOptions options;
    options.width = 64;
    options.height = 48;
    options.visible = false;
    try {
        gl::WindowContext window(options);
        FAIL("a window opened without a display");
    } catch (const gl::ContextError& e) {
        const std::string what = e.what();
        CHECK(what.find("facet render") != std::string::npos);
        CHECK(what.find("display") != std::string::npos);
        CHECK(what.find('\n') == std::string::npos);  // one line for the user
    }
}
