// Plain uniforms and sampler/image units by the names the shaders declare (gl::ProgramUniforms,
// FullscreenProgram::uniform): a misspelt name, or a sampler or image the pass feeds nothing, is
// an error naming it, never a value written to location -1 or a texture read from unit 0.
#include <doctest/doctest.h>

#include <algorithm>

#include "core/gl/program_uniforms.h"
#include "passes/fullscreen_draw.h"
#include "passes/pass_common.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

gl::Program build(const gl::ProgramDesc& desc) {
    std::vector<std::filesystem::path> watched;
    return passes::build_named_program("test", desc, watched);
}

gl::ProgramDesc box_desc() {  // u_src (sampler2D) and u_factor (int)
    return {
        "test/box",
        {{GL_VERTEX_SHADER, "common/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "downsample/box.frag"}},
        {}};
}

gl::ProgramDesc lut_desc() {  // u_out (image2D), u_size, u_samples
    return {"test/brdf_lut", {{GL_COMPUTE_SHADER, "ibl/brdf_lut.comp"}}, {}};
}

const gl::ActiveUniform* find(const std::vector<gl::ActiveUniform>& all, const char* name) {
    auto it = std::find_if(all.begin(), all.end(), [&](const auto& u) { return u.name == name; });
    return it == all.end() ? nullptr : &*it;
}

}  // namespace

TEST_CASE("program_uniforms lists plain, sampler and image uniforms, arrays by their bare name") {
    test::GlErrorGuard guard;
    const gl::Program floor = build(
        {"test/floor",
         {{GL_VERTEX_SHADER, "common/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "bench/floor.frag"}},
         {}});
    const auto all = gl::program_uniforms(floor.id());
    const gl::ActiveUniform* dirs = find(all, "u_light_dir");
    REQUIRE(dirs);
    CHECK(dirs->type == GL_FLOAT_VEC3);
    CHECK(dirs->location == glGetUniformLocation(floor.id(), "u_light_dir[0]"));
    const gl::ActiveUniform* shadow = find(all, "u_shadow");
    REQUIRE(shadow);
    CHECK(shadow->type == GL_SAMPLER_2D_ARRAY_SHADOW);

    const gl::Program lut = build(lut_desc());
    const auto lut_uniforms = gl::program_uniforms(lut.id());
    const gl::ActiveUniform* out = find(lut_uniforms, "u_out");
    REQUIRE(out);
    CHECK(out->type == GL_IMAGE_2D);
    CHECK(gl::is_image_type(out->type));
    CHECK_FALSE(gl::is_image_type(GL_SAMPLER_2D));
    CHECK(find(lut_uniforms, "u_size"));
    CHECK(find(lut_uniforms, "u_samples"));
}

TEST_CASE("ProgramUniforms::location finds a plain uniform and refuses a name the shaders lack") {
    test::GlErrorGuard guard;
    const gl::Program p = build(box_desc());
    const gl::ProgramUniforms u(p.id(), "test/box");
    CHECK(u.location("u_factor") == glGetUniformLocation(p.id(), "u_factor"));
    CHECK(u.location("u_factor") >= 0);
    CHECK_THROWS_WITH_AS(u.location("u_fator"),
                         "test/box: the shaders have no active uniform 'u_fator' (they have: "
                         "u_factor)",
                         std::logic_error);
    // A sampler is bound through bind_units, not written as a plain value.
    CHECK_THROWS_WITH_AS(u.location("u_src"),
                         "test/box: the shaders have no active uniform 'u_src' (they have: "
                         "u_factor)",
                         std::logic_error);
    CHECK(u.optional_location("u_fator") == -1);
    CHECK(u.optional_location("u_factor") == u.location("u_factor"));
}

TEST_CASE("ProgramUniforms::bind_units sets samplers and images, and refuses a gap or a typo") {
    test::GlErrorGuard guard;
    const gl::Program box = build(box_desc());
    const gl::ProgramUniforms u(box.id(), "test/box");
    u.bind_units({{"u_src", 9}});
    GLint unit = -1;
    glGetUniformiv(box.id(), glGetUniformLocation(box.id(), "u_src"), &unit);
    CHECK(unit == 9);
    CHECK_THROWS_WITH_AS(u.bind_units({{"u_scr", 3}}),
                         "test/box: the shaders have no active sampler or image 'u_scr' (they "
                         "have: u_src)",
                         std::logic_error);
    CHECK_THROWS_WITH_AS(u.bind_units({}),
                         "test/box: sampler 'u_src' is used by the shaders but the pass binds "
                         "nothing to it",
                         std::logic_error);
    // Nothing was set by the refused calls.
    glGetUniformiv(box.id(), glGetUniformLocation(box.id(), "u_src"), &unit);
    CHECK(unit == 9);

    const gl::Program lut = build(lut_desc());
    const gl::ProgramUniforms l(lut.id(), "test/brdf_lut");
    CHECK_THROWS_WITH_AS(l.bind_units({}),
                         "test/brdf_lut: image 'u_out' is used by the shaders but the pass binds "
                         "nothing to it",
                         std::logic_error);
    l.bind_units({{"u_out", 2}});
    glGetUniformiv(lut.id(), glGetUniformLocation(lut.id(), "u_out"), &unit);
    CHECK(unit == 2);
}

TEST_CASE("FullscreenProgram::uniform looks a uniform up by name once per link") {
    test::GlErrorGuard guard;
    passes::FullscreenProgram draw;
    draw.rebuild("test", box_desc());
    CHECK(draw.uniform("u_factor") == glGetUniformLocation(draw.id(), "u_factor"));
    CHECK_THROWS_WITH_AS(draw.uniform("u_fator"),
                         "test/box: the shaders have no active uniform 'u_fator' (they have: "
                         "u_factor)",
                         std::logic_error);
}
