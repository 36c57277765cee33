// MSAAResolve: a multisampled target where half the samples of every pixel hold one colour
// and half another resolves to their mean, by blit (same format) and by shader (different
// format), and depth resolves too.
#include <doctest/doctest.h>

#include "core/gl/debug.h"
#include "tests/passes/pass_harness.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

GLuint compile(GLenum stage, const char* src) {
    GLuint s = glCreateShader(stage);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    REQUIRE(ok);
    return s;
}

// Fills samples selected by `mask` of a multisampled colour+depth target with `color`/`depth`.
void fill_samples(GLuint fbo, GLbitfield mask, glm::vec4 color, float depth, int w, int h) {
    static GLuint program = 0;
    static GLuint vao = 0;
    if (!program) {
        const GLuint vs = compile(GL_VERTEX_SHADER, R"(#version 450 core
            layout(location = 1) uniform float u_depth;
            void main() {
                vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
                gl_Position = vec4(p * 2.0 - 1.0, u_depth * 2.0 - 1.0, 1.0);
            })");
        const GLuint fs = compile(GL_FRAGMENT_SHADER, R"(#version 450 core
            layout(location = 0) uniform vec4 u_color;
            layout(location = 0) out vec4 o;
            void main() { o = u_color; })");
        program = glCreateProgram();
        glAttachShader(program, vs);
        glAttachShader(program, fs);
        glLinkProgram(program);
        glDeleteShader(vs);
        glDeleteShader(fs);
        glCreateVertexArrays(1, &vao);
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glViewport(0, 0, w, h);
    glEnable(GL_SAMPLE_MASK);
    glSampleMaski(0, mask);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glUseProgram(program);
    glProgramUniform4fv(program, 0, 1, &color[0]);
    glProgramUniform1f(program, 1, depth);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_SAMPLE_MASK);
    glSampleMaski(0, ~0u);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
}

}  // namespace

TEST_CASE("MSAAResolve averages the samples (blit and shader paths) and resolves depth") {
    test::GlErrorGuard guard;
    const int w = 8, h = 6;
    auto ms = test::make_texture({graph::Format::RGBA16F, w, h, 4, 1}, "test/ms_color");
    auto ms_depth = test::make_texture({graph::Format::Depth32F, w, h, 4, 1}, "test/ms_depth");
    gl::Framebuffer fbo("test/ms_fbo");
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, ms.view.texture, 0);
    glNamedFramebufferTexture(fbo.id(), GL_DEPTH_ATTACHMENT, ms_depth.view.texture, 0);
    REQUIRE(glCheckNamedFramebufferStatus(fbo.id(), GL_DRAW_FRAMEBUFFER) ==
            GL_FRAMEBUFFER_COMPLETE);
    fill_samples(fbo.id(), 0b0011, {1.0f, 0.0f, 0.5f, 1.0f}, 0.25f, w, h);
    fill_samples(fbo.id(), 0b1100, {0.0f, 1.0f, 0.5f, 1.0f}, 0.75f, w, h);

    for (graph::Format dst_format : {graph::Format::RGBA16F, graph::Format::RGBA32F}) {
        CAPTURE(graph::format_name(dst_format));
        test::PassHarness hr("MSAAResolve");
        hr.input("src", ms.view);
        hr.input("depth_src", ms_depth.view);
        const auto& dst = hr.output("dst", {dst_format, w, h, 1, 1});
        const auto& depth = hr.output("depth_dst", {graph::Format::Depth32F, w, h, 1, 1});
        graph::FrameData frame;
        hr.run(frame);
        const auto px = test::read_rgba(dst);
        // The mean of two samples of 1 and two of 0 (or of four 0.5) is 0.5, exact in half and
        // float: 1e-6 absolute for the average's rounding (was epsilon(1e-3): ±1.5e-3).
        for (int i = 0; i < w * h; ++i) {
            CHECK_ABS(px[std::size_t(i) * 4 + 0], 0.5, 1e-6);
            CHECK_ABS(px[std::size_t(i) * 4 + 1], 0.5, 1e-6);
            CHECK_ABS(px[std::size_t(i) * 4 + 2], 0.5, 1e-6);
        }
        // Depth: a blit keeps one of the samples; either is a real sample, never a blend. The
        // samples were written as 0.25 and 0.75 into Depth32F: 1e-6 absolute (was epsilon(1e-4),
        // ~1.5e-4, a blend of 0.25 ± 0.0001 would have passed).
        for (float d : test::read_depth(depth))
            CHECK((test::within_abs(d, 0.25, 1e-6) || test::within_abs(d, 0.75, 1e-6)));
    }
}

TEST_CASE("MSAAResolve copies a single-sample source") {
    test::GlErrorGuard guard;
    const int w = 4, h = 2;
    std::vector<float> rgba;
    for (int i = 0; i < w * h; ++i)
        rgba.insert(rgba.end(), {float(i) / 8.0f, 0.5f, 2.0f, 1.0f});
    auto src = test::make_float_texture(w, h, rgba, graph::Format::RGBA16F);
    test::PassHarness hr("MSAAResolve");
    hr.input("src", src.view);
    const auto& dst = hr.output("dst", {graph::Format::RGBA32F, w, h, 1, 1});
    graph::FrameData frame;
    hr.run(frame);
    const auto px = test::read_rgba(dst);
    // i/8, 0.5, 2 and 1 are exact in half float: the copy is bit-exact (was default Approx).
    for (std::size_t i = 0; i < rgba.size(); ++i)
        CHECK(px[i] == rgba[i]);
}
