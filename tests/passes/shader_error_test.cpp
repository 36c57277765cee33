// A pass whose shader does not compile fails prepare() with a message that names the pass
// instance, its type, the file and the line.
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include <doctest/doctest.h>

#include "core/gl/shader.h"
#include "tests/passes/pass_harness.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
namespace fs = std::filesystem;

TEST_CASE("a shader compile error names the pass, the file and the line") {
    test::gl_context();
    // A copy of shaders/ with one error in common/tonemap.glsl (included by the Tonemap shader).
    const fs::path root = test::temp_dir("broken-shaders");
    fs::copy(fs::path(FACET_SOURCE_ROOT) / "shaders", root / "shaders",
             fs::copy_options::recursive);
    const fs::path broken = root / "shaders" / "common" / "tonemap.glsl";
    std::string text;
    {
        std::ifstream in(broken);
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::string anchor = "vec3 tonemap_reinhard(vec3 x) { return x / (vec3(1.0) + x); }";
    const auto pos = text.find(anchor);
    REQUIRE(pos != std::string::npos);
    const int line = 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(pos), '\n'));
    text.replace(pos, anchor.size(),
                 "vec3 tonemap_reinhard(vec3 x) { return x / (vec3(1.0) + undefined_y); }");
    std::ofstream(broken) << text;

    const char* old = std::getenv("FACET_ROOT");
    const std::string saved = old ? old : "";
    ::setenv("FACET_ROOT", root.c_str(), 1);
    std::string message;
    try {
        test::PassHarness h("Tonemap", "my_tonemap");
        auto hdr = test::make_float_texture(1, 1, {0, 0, 0, 1});
        h.input("hdr", hdr.view);
        h.output("ldr", {graph::Format::RGBA8, 1, 1, 1, 1});
        graph::FrameData frame;
        h.run(frame);
    } catch (const gl::ShaderError& e) {
        message = e.what();
    }
    if (old)
        ::setenv("FACET_ROOT", saved.c_str(), 1);
    else
        ::unsetenv("FACET_ROOT");
    INFO(message);
    REQUIRE(!message.empty());
    CHECK(message.find("my_tonemap") != std::string::npos);
    CHECK(message.find("Tonemap") != std::string::npos);
    CHECK(message.find("tonemap.glsl:" + std::to_string(line)) != std::string::npos);
    CHECK(message.find("undefined_y") != std::string::npos);
}
