// The executor on hand-built plans: exact values, orientation, inputs and fallbacks, imported
// textures, labels, the poison fill, per-light instances, prepare failures, GL errors.
#include <cmath>

#include <doctest/doctest.h>

#include "core/gl/debug.h"
#include "graph/runtime/executor.h"
#include "tests/runtime/runtime_support.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
using namespace facet::graph;
using namespace facet::test::rt;

namespace {

std::string object_label(GLenum identifier, GLuint name) {
    char buf[256] = {};
    GLsizei len = 0;
    glGetObjectLabel(identifier, name, sizeof buf, &len, buf);
    return std::string(buf, std::size_t(len));
}

const float* px(const Image& img, int x, int y) {
    return &img.f32[(std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * 4];
}

}  // namespace

TEST_CASE("a Fill pipeline reads back exact values in every colour format") {
    test::GlErrorGuard guard;
    PlanBuilder b("fill", {5, 3});
    const int r8 = b.resource("ldr", Format::RGBA8);
    const int f32 = b.resource("hdr32", Format::RGBA32F);
    const int f16 = b.resource("hdr16", Format::RGBA16F);
    const int rf = b.resource("mask", Format::R32F);
    const int rg = b.resource("motion", Format::RG16F);
    const int p0 = b.pass("fill8", fill_type(), fill_params({0.2f, 0.4f, 0.6f}, 1.0f));
    b.output(p0, "out", {r8});
    const int p1 = b.pass("fill32", fill_type(), fill_params({0.25f, -3.5f, 1.0e4f}, 0.5f));
    b.output(p1, "out", {f32});
    const int p2 = b.pass("fill16", fill_type(), fill_params({0.5f, 2.0f, -1.0f}, 0.25f));
    b.output(p2, "out", {f16});
    const int p3 = b.pass("fillr", fill_type(), fill_params({7.25f, 9.0f, 9.0f}));
    b.output(p3, "out", {rf});
    const int p4 = b.pass("fillrg", fill_type(), fill_params({-0.5f, 0.125f, 9.0f}));
    b.output(p4, "out", {rg});
    b.set_output(r8);

    Executor ex;
    ex.set_plan(b.build(), nullptr);
    FrameData frame;
    ex.execute(frame);

    auto check_all = [](const Image& img, glm::vec4 want) {
        REQUIRE(img.is_float);
        REQUIRE(img.channels == 4);
        for (std::size_t i = 0; i < img.pixel_count(); ++i)
            for (int c = 0; c < 4; ++c)
                REQUIRE(img.f32[i * 4 + std::size_t(c)] == want[c]);
    };
    const Image a = ex.read_back(r8);
    CHECK(a.width == 5);
    CHECK(a.height == 3);
    check_all(a, {51 / 255.0f, 102 / 255.0f, 153 / 255.0f, 1.0f});
    check_all(ex.read_back(f32), {0.25f, -3.5f, 1.0e4f, 0.5f});
    check_all(ex.read_back(f16), {0.5f, 2.0f, -1.0f, 0.25f});
    check_all(ex.read_back(rf), {7.25f, 0.0f, 0.0f, 1.0f});
    check_all(ex.read_back(rg), {-0.5f, 0.125f, 0.0f, 1.0f});
}

TEST_CASE(
    "load actions: Clear uses clear_color / clear_depth, sRGB attachments store encoded values") {
    test::GlErrorGuard guard;
    PlanBuilder b("clear", {4, 4});
    const int c = b.resource("c", Format::RGBA16F);
    const int s = b.resource("s", Format::SRGBA8);
    const int d = b.resource("d", Format::Depth32F);
    const int p0 = b.pass("clear", nothing_type());
    auto& oc = b.output(p0, "out", {c}, LoadOp::Clear);
    oc.clear_color = {1.5f, -2.0f, 0.25f, 1.0f};
    auto& os = b.output(p0, "srgb", {s}, LoadOp::Clear);
    os.clear_color = {0.5f, 0.0f, 1.0f, 1.0f};
    auto& od = b.output(p0, "depth", {d}, LoadOp::Clear);
    od.clear_depth = 0.75f;
    b.set_output(c);

    Executor ex;
    ex.set_plan(b.build(), nullptr);
    FrameData frame;
    ex.execute(frame);
    const Image ci = ex.read_back(c);
    CHECK(px(ci, 2, 2)[0] == 1.5f);
    CHECK(px(ci, 2, 2)[1] == -2.0f);
    CHECK(px(ci, 2, 2)[2] == 0.25f);
    const Image si = ex.read_back(s);
    // linear 0.5 → sRGB 0.7354 → 188 (±1 for the driver's rounding)
    CHECK(std::abs(px(si, 0, 0)[0] * 255.0f - 188.0f) <= 1.0f);
    CHECK(px(si, 0, 0)[1] == 0.0f);
    CHECK(px(si, 0, 0)[2] == 1.0f);
    const Image di = ex.read_back(d);
    CHECK(px(di, 3, 1)[0] == 0.75f);
    CHECK(px(di, 3, 1)[3] == 1.0f);
}

TEST_CASE("read_back rows run top to bottom") {
    test::GlErrorGuard guard;
    PlanBuilder b("gradient", {4, 2});
    const int g = b.resource("g", Format::RGBA32F);
    const int p = b.pass("gradient", gradient_type());
    b.output(p, "out", {g});
    Executor ex;
    ex.set_plan(b.build(), nullptr);
    FrameData frame;
    ex.execute(frame);
    const Image img = ex.read_back(g);
    // GL's y = 1 (upper row, v = 0.75) is the image's first row.
    // RGBA32F: the shader's float rounding, a few ulps (as before: epsilon(1e-6) was ~1.8e-6).
    CHECK_ABS(px(img, 0, 0)[1], 0.75, 1e-6);
    CHECK_ABS(px(img, 0, 1)[1], 0.25, 1e-6);
    CHECK_ABS(px(img, 3, 0)[0], 0.875, 1e-6);
}

TEST_CASE(
    "inputs are bound to units in declaration order; a missing optional input is a fallback") {
    test::GlErrorGuard guard;
    PlanBuilder b("add", {3, 3});
    const int x = b.resource("x", Format::RGBA32F);
    const int y = b.resource("y", Format::RGBA32F);
    const int s1 = b.resource("sum", Format::RGBA32F);
    const int s2 = b.resource("only_a", Format::RGBA32F);
    b.output(b.pass("fx", fill_type(), fill_params({1, 2, 3}, 4)), "out", {x});
    b.output(b.pass("fy", fill_type(), fill_params({0.5f, 0.25f, 0.125f}, 1)), "out", {y});
    const int add = b.pass("add", add_type());
    b.input(add, "a", {x});  // bound before "b", declared after it
    b.input(add, "b", {y});
    b.output(add, "out", {s1});
    const int add2 = b.pass("add_fallback", add_type());
    b.input(add2, "a", {x});
    b.fallback(add2, "b");
    b.output(add2, "out", {s2});
    const int add3 = b.pass("add_unbound", add_type());  // "b" not in the plan at all
    b.input(add3, "a", {y});
    const int s3 = b.resource("only_y", Format::RGBA32F);
    b.output(add3, "out", {s3});
    b.set_output(s1);

    Executor ex;
    ex.set_plan(b.build(false), nullptr);
    FrameData frame;
    counters().add_units.clear();
    ex.execute(frame);
    // "b" is declared first: unit 8; "a" unit 9, whether "b" is bound, a fallback or absent.
    const int first = int(PassContext::kFirstInputUnit);
    CHECK(counters().add_units == std::vector<std::pair<int, int>>{
                                      {first + 1, first}, {first + 1, first}, {first + 1, first}});
    CHECK(px(ex.read_back(s3), 0, 0)[0] == 0.5f);
    const Image sum = ex.read_back(s1);
    CHECK(px(sum, 1, 1)[0] == 1.5f);
    CHECK(px(sum, 1, 1)[1] == 2.25f);
    CHECK(px(sum, 1, 1)[2] == 3.125f);
    CHECK(px(sum, 1, 1)[3] == 5.0f);
    const Image only = ex.read_back(s2);
    CHECK(px(only, 2, 0)[0] == 1.0f);
    CHECK(px(only, 2, 0)[3] == 4.0f);
}

TEST_CASE("textures are labelled with their resources, framebuffers with their pass") {
    test::GlErrorGuard guard;
    PlanBuilder b("labels", {4, 4});
    const int a = b.resource("a", Format::RGBA16F);
    const int t = b.resource("t", Format::RGBA16F);
    const int c = b.resource("c", Format::RGBA16F);
    const int out = b.resource("out", Format::RGBA16F);
    b.output(b.pass("fa", fill_type(), fill_params({1, 0, 0})), "out", {a});
    const int p1 = b.pass("copy1", add_type());
    b.input(p1, "a", {a});
    b.fallback(p1, "b");
    b.output(p1, "out", {t});
    const int p2 = b.pass("copy2", add_type());
    b.input(p2, "a", {t});
    b.fallback(p2, "b");
    b.output(p2, "out", {c});
    const int p3 = b.pass("copy3", add_type());
    b.input(p3, "a", {c});
    b.fallback(p3, "b");
    b.output(p3, "out", {out});
    b.set_output(out);
    const CompiledGraph g = b.build(true);
    REQUIRE(g.resources[std::size_t(a)].physical == g.resources[std::size_t(c)].physical);

    Executor ex;
    ex.set_plan(g, nullptr);
    CHECK(object_label(GL_TEXTURE, ex.view(a).texture) == "a / c");
    CHECK(ex.view(a).texture == ex.view(c).texture);
    CHECK(ex.view(a).texture != ex.view(t).texture);
    FrameData frame;
    ex.execute(frame);
    GLint fbo = 0;
    // Each pass's framebuffer carries the pass name: find copy2's through its attachment.
    bool found = false;
    for (GLuint name = 1; name < 4096 && !found; ++name) {
        if (!glIsFramebuffer(name)) continue;
        if (object_label(GL_FRAMEBUFFER, name) != "copy2") continue;
        glGetNamedFramebufferAttachmentParameteriv(name, GL_COLOR_ATTACHMENT0,
                                                   GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &fbo);
        found = true;
    }
    CHECK(found);
    CHECK(GLuint(fbo) == ex.view(c).texture);
    CHECK(px(ex.read_back(out), 0, 0)[0] == 1.0f);
}

TEST_CASE("imported resources: a host texture is written and read in place") {
    test::GlErrorGuard guard;
    PlanBuilder b("import", {4, 4});
    const int hist = b.imported("history", Format::RGBA32F);
    const int out = b.resource("out", Format::RGBA32F);
    b.output(b.pass("write_history", fill_type(), fill_params({0.5f, 1.5f, 2.5f}, 1)), "out",
             {hist});
    const int p = b.pass("read_history", add_type());
    b.input(p, "a", {hist});
    b.fallback(p, "b");
    b.output(p, "out", {out});
    b.set_output(out);

    gl::Texture host(GL_TEXTURE_2D, "host history");
    glTextureStorage2D(host.id(), 1, GL_RGBA32F, 4, 4);
    Executor ex;
    ex.set_plan(b.build(), nullptr);
    ex.import_texture("history", host.id());
    CHECK(ex.view(hist).texture == host.id());
    FrameData frame;
    ex.execute(frame);  // passes see the import from this frame on
    float texel[4] = {};
    glGetTextureSubImage(host.id(), 0, 1, 1, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, sizeof texel, texel);
    CHECK(texel[1] == 1.5f);
    CHECK(px(ex.read_back(out), 3, 3)[2] == 2.5f);
}

TEST_CASE("persistent textures keep their contents across frames and recompiles") {
    test::GlErrorGuard guard;
    PlanBuilder b("persist", {4, 4});
    const int lut = b.persistent("lut", Format::RGBA16F, 2, 2);
    const int out = b.resource("out", Format::RGBA16F);
    b.output(b.pass("bake", once_type()), "out", {lut}, LoadOp::Clear).clear_color = {0.75f, 0, 0,
                                                                                      1};
    const int p = b.pass("use", add_type());
    b.input(p, "a", {lut});
    b.fallback(p, "b");
    b.output(p, "out", {out});
    b.set_output(out);

    Executor ex;
    const CompiledGraph g = b.build();
    ex.set_plan(g, nullptr);
    FrameData frame;
    ex.execute(frame);
    ex.execute(frame);  // "bake" does not run again: the lut must still hold its value
    CHECK(px(ex.read_back(lut), 1, 1)[0] == 0.75f);
    const GLuint before = ex.view(lut).texture;
    ex.set_plan(g, nullptr);  // same plan again: the texture and the pass object survive
    CHECK(ex.view(lut).texture == before);
    CHECK(ex.realize_stats().textures_created == 0);
    ex.execute(frame);
    CHECK(px(ex.read_back(lut), 0, 0)[0] == 0.75f);
}

TEST_CASE(
    "poison_transients fills a transient with NaN (float) or magenta (8-bit) when first acquired") {
    test::GlErrorGuard guard;
    PlanBuilder b("poison", {4, 4});
    const int f = b.resource("f", Format::RGBA16F);
    const int u = b.resource("u", Format::RGBA8);
    const int p = b.pass("untouched", nothing_type());
    b.output(p, "out", {f});
    b.output(p, "out8", {u});
    CompiledGraph g = b.build(false);
    g.options.poison_transients = true;

    Executor ex;
    ex.set_plan(g, nullptr);
    FrameData frame;
    ex.execute(frame);
    const Image fi = ex.read_back(f);
    for (std::size_t i = 0; i < fi.f32.size(); ++i)
        REQUIRE(std::isnan(fi.f32[i]));
    const Image ui = ex.read_back(u);
    CHECK(px(ui, 2, 3)[0] == 1.0f);
    CHECK(px(ui, 2, 3)[1] == 0.0f);
    CHECK(px(ui, 2, 3)[2] == 1.0f);
}

TEST_CASE("repeated per-light passes see the scene light they render") {
    test::GlErrorGuard guard;
    Scene scene;
    scene.lights.resize(3);
    scene.lights[1].casts_shadow = false;  // shadow lights: 0 and 2
    REQUIRE(scene.shadow_light_indices() == std::vector<int>{0, 2});

    PlanBuilder b("lights", {4, 4});
    const int m0 = b.resource("shadow_map[0]", Format::Depth32F, 8, 8);
    const int m1 = b.resource("shadow_map[1]", Format::Depth32F, 8, 8);
    b.output(b.instance("shadow", 0, shadowish_type()), "depth", {m0}, LoadOp::Clear);
    b.output(b.instance("shadow", 1, shadowish_type()), "depth", {m1}, LoadOp::Clear);
    b.output(b.pass("plain", shadowish_type()), "depth", {b.resource("d", Format::Depth24)},
             LoadOp::Clear);

    Executor ex;
    ex.set_plan(b.build(), &scene);
    counters().lights_seen.clear();
    FrameData frame;
    frame.scene = &scene;
    ex.execute(frame);
    CHECK(counters().lights_seen == std::vector<int>{0, 2, -1});
}

TEST_CASE("a prepare() failure keeps the last good plan running and rethrows") {
    test::GlErrorGuard guard;
    PlanBuilder good("good", {4, 4});
    const int o = good.resource("out", Format::RGBA32F);
    good.output(good.pass("fill", fill_type(), fill_params({0.5f, 0, 0})), "out", {o});
    Executor ex;
    ex.set_plan(good.build(), nullptr);

    PlanBuilder bad("bad", {4, 4});
    const int o2 = bad.resource("out", Format::RGBA32F);
    bad.output(bad.pass("fill", fill_type(), fill_params({0.25f, 0, 0})), "out", {o2});
    bad.output(bad.pass("broken", fail_prepare_type()), "out", {bad.resource("x", Format::RGBA8)});
    CHECK_THROWS_WITH_AS(ex.set_plan(bad.build(), nullptr), "FailPrepare: refused",
                         std::runtime_error);
    CHECK(ex.plan().pipeline_name == "good");
    FrameData frame;
    ex.execute(frame);
    CHECK(px(ex.read_back(o), 0, 0)[0] == 0.5f);
}

TEST_CASE("a GL error inside a pass is reported with the pass name, and the frame goes on") {
    test::gl_context();
    PlanBuilder b("errors", {4, 4});
    const int x = b.resource("x", Format::RGBA8);
    const int y = b.resource("y", Format::RGBA32F);
    b.output(b.pass("culprit", bad_gl_type()), "out", {x});
    b.output(b.pass("after", fill_type(), fill_params({0.125f, 0, 0})), "out", {y});
    b.set_output(y);
    Executor ex;
    ex.set_plan(b.build(), nullptr);
    const auto before = gl::error_count();
    FrameData frame;
    ex.execute(frame);
    CHECK(gl::error_count() == before + 1);
    const auto errors = gl::recent_errors();
    REQUIRE(!errors.empty());
    CHECK(errors.back().scope == "culprit");
    CHECK(px(ex.read_back(y), 0, 0)[0] == 0.125f);
    gl::reset_error_count();
}

TEST_CASE("execute() and plan() before set_plan() are errors, not crashes") {
    Executor ex;
    FrameData frame;
    CHECK_FALSE(ex.has_plan());
    CHECK_THROWS_AS(ex.execute(frame), std::logic_error);
    CHECK_THROWS_AS((void)ex.plan(), std::logic_error);
}
