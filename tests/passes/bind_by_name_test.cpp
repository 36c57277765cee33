// Binding textures by the sampler names the shaders declare (program introspection): a name
// the program does not have, or an active sampler the pass feeds nothing, is an error naming
// it — never a texture silently read from the wrong unit.
#include <doctest/doctest.h>

#include "core/gl/program_reflect.h"
#include "passes/fullscreen_draw.h"
#include "passes/pass_common.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {
gl::ProgramDesc downsample_desc() {
    return {
        "test/box",
        {{GL_VERTEX_SHADER, "common/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "downsample/box.frag"}},
        {}};
}
}  // namespace

TEST_CASE("program_samplers lists the active samplers by name, with their locations") {
    test::GlErrorGuard guard;
    std::vector<std::filesystem::path> watched;
    const gl::Program p = passes::build_named_program("test", downsample_desc(), watched);
    const auto samplers = gl::program_samplers(p.id());
    REQUIRE(samplers.size() == 1);
    CHECK(samplers[0].name == "u_src");
    CHECK(samplers[0].location >= 0);
    CHECK(samplers[0].type == GL_SAMPLER_2D);
}

TEST_CASE("set_sampler_unit sets the named sampler and refuses a name the program lacks") {
    test::GlErrorGuard guard;
    std::vector<std::filesystem::path> watched;
    const gl::Program p = passes::build_named_program("test", downsample_desc(), watched);
    passes::set_sampler_unit(p.id(), "u_src", 11);
    GLint unit = -1;
    glGetUniformiv(p.id(), gl::program_samplers(p.id())[0].location, &unit);
    CHECK(unit == 11);
    CHECK_THROWS_WITH_AS(
        passes::set_sampler_unit(p.id(), "u_scr", 8),
        ("program " + std::to_string(p.id()) + " has no active sampler 'u_scr'").c_str(),
        std::logic_error);
}

TEST_CASE("a fullscreen draw refuses a misspelt input and an active sampler it does not feed") {
    test::GlErrorGuard guard;
    passes::FullscreenProgram draw;
    draw.rebuild("test", downsample_desc());
    CHECK_THROWS_WITH_AS(draw.draw({{"u_scr", 0}}),
                         "test/box: the shaders have no active sampler 'u_scr' (they have: u_src)",
                         std::logic_error);
    CHECK_THROWS_WITH_AS(draw.draw({}),
                         "test/box: sampler 'u_src' is read by the shaders but the pass binds "
                         "nothing to it",
                         std::logic_error);
}
