#pragma once
// Helpers for the host's tests: run the CLI in-process and capture its streams, read PNGs,
// and measure images.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "core/image/image.h"
#include "tests/support/gl_fixture.h"

namespace facet::test {

struct CliRun {
    int code = -1;
    std::string out, err;
};

inline CliRun run_facet(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    CliRun r;
    r.code = app::run_cli(args, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
}

// Renders in-process share the test binary's headless context (see set_headless_context_provider).
inline void use_test_context() {
    app::set_headless_context_provider([]() -> gl::Context& { return gl_context(); });
}

inline double mean_luminance(const Image& img) {
    double sum = 0.0;
    const std::size_t n = img.pixel_count();
    for (std::size_t i = 0; i < n; ++i) {
        const auto* p = &img.u8[i * std::size_t(img.channels)];
        sum += 0.2126 * p[0] + 0.7152 * p[1 % img.channels] + 0.0722 * p[2 % img.channels];
    }
    return n ? sum / double(n) : 0.0;
}

inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f << text;
}

inline std::filesystem::path source_root() {
    return FACET_SOURCE_ROOT;
}

}  // namespace facet::test
