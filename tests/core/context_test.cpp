#include <doctest/doctest.h>

#include "core/gl/context.h"
#include "core/gl/debug.h"
#include "core/gl/objects.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

TEST_CASE("headless context is GL 4.5 core and clears a texture to exact values") {
    test::GlErrorGuard guard;
    const auto& info = test::gl_context().info();
    MESSAGE("GL: " << info.platform << " | " << info.renderer << " | " << info.version);
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    CHECK(major * 10 + minor >= 45);

    gl::Texture tex(GL_TEXTURE_2D, "test/clear");
    glTextureStorage2D(tex.id(), 1, GL_RGBA32F, 4, 4);
    gl::Framebuffer fbo("test/fbo");
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, tex.id(), 0);
    REQUIRE(glCheckNamedFramebufferStatus(fbo.id(), GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
    const float value[4] = {0.25f, 0.5f, 2.0f, 1.0f};
    glClearNamedFramebufferfv(fbo.id(), GL_COLOR, 0, value);
    float pixels[16 * 4];
    glGetTextureImage(tex.id(), 0, GL_RGBA, GL_FLOAT, sizeof(pixels), pixels);
    for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 4; ++c)
            CHECK(pixels[i * 4 + c] == value[c]);
}

TEST_CASE("a GL error is counted and tagged with the debug group") {
    test::gl_context();
    const auto before = gl::error_count();
    {
        gl::DebugGroup group("bad_pass");
        glEnable(0xFFFF);  // GL_INVALID_ENUM
    }
    CHECK(gl::error_count() == before + 1);
    auto errors = gl::recent_errors();
    REQUIRE(!errors.empty());
    CHECK(errors.back().scope == "bad_pass");
    gl::reset_error_count();
}
