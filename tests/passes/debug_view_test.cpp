// DebugView: every view returns the expected channel for a quad of known flat material values;
// an sRGB texture of 0.5 reads back as 0.5 in the albedo view while linear maps are not
// decoded; the shadow views and the NaN/Inf finder show what they should.
#include <cmath>
#include <limits>

#include <doctest/doctest.h>

#include "tests/passes/test_scene.h"
#include "tests/support/brdf_reference.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tonemap_reference.h"

using namespace facet;
namespace ref = facet::passes::reference;

namespace {

constexpr int kSize = 48;

int add_texture(Scene& s, std::uint8_t r, std::uint8_t g, std::uint8_t b, bool srgb) {
    TextureData t;
    t.source = "<test texture>";
    t.srgb = srgb;
    t.image.width = t.image.height = 2;
    t.image.channels = 4;
    t.image.u8.resize(16);
    for (std::size_t i = 0; i < 16; i += 4) {
        t.image.u8[i] = r;
        t.image.u8[i + 1] = g;
        t.image.u8[i + 2] = b;
        t.image.u8[i + 3] = 255;
    }
    s.textures.push_back(std::move(t));
    return int(s.textures.size()) - 1;
}

// A quad facing the camera (normal +Z) 3 units away; near 1, far 11.
std::unique_ptr<test::TestFrame> quad_scene(Scene s, const Material& m) {
    test::add_object(s, test::make_quad(2.0f, 2.0f), m, glm::mat4(1.0f));
    return test::make_frame(
        std::move(s), test::look_camera({0, 0, 3}, {0, 0, 0}, 1.0f, 11.0f, 45.0f), {kSize, kSize});
}

// Runs DebugView with `view` and returns its RGBA8 output as floats (rows bottom-up).
struct DebugRun {
    std::vector<float> px;
    glm::vec3 at(int x, int y) const {
        const std::size_t i = (std::size_t(y) * kSize + std::size_t(x)) * 4;
        return {px[i], px[i + 1], px[i + 2]};
    }
};
DebugRun run_debug(test::TestFrame& tf, const std::string& view, int light = 0,
                   std::vector<graph::TextureView> maps = {},
                   const graph::TextureView* hdr = nullptr,
                   std::vector<graph::BufferView> views = {}) {
    test::PassHarness h("DebugView", "debug");
    h.set("view", view);
    h.set("light", light);
    h.input_array("shadow_maps", std::move(maps));
    h.input_buffers("shadow_views", std::move(views));
    if (hdr) h.input("hdr", *hdr);
    const auto& ldr = h.output("ldr", {graph::Format::RGBA8, kSize, kSize, 1, 1});
    h.output("depth", {graph::Format::Depth32F, kSize, kSize, 1, 1});
    h.run(tf.frame);
    return {test::read_rgba(ldr)};
}

void check_rgb(glm::vec3 got, glm::vec3 expect, float tol = 1.0f) {
    for (int c = 0; c < 3; ++c) {
        CAPTURE(c);
        CHECK(std::abs(got[c] - expect[c]) * 255.0f <= tol + 1e-3f);
    }
}

glm::vec3 srgb(glm::vec3 c) {
    return ref::encode(ref::Encoding::Srgb, c);
}

}  // namespace

TEST_CASE("DebugView: every material view returns the expected channel of a flat material") {
    test::GlErrorGuard guard;
    Scene s;
    Material m = test::flat_material({0.2f, 0.4f, 0.6f}, 0.3f, 0.7f);
    m.emissive_factor = {0.1f, 0.2f, 0.3f};
    m.occlusion.texture = add_texture(s, 204, 0, 0, false);  // 0.8
    DirectionalLight l;
    l.direction = glm::normalize(glm::vec3(0.3f, -0.2f, -1.0f));
    l.intensity = 2.0f;
    l.casts_shadow = false;
    s.lights = {l};
    auto tf = quad_scene(std::move(s), m);
    const int c = kSize / 2;
    const glm::vec3 bg(0.0f);  // DebugView's default clear_color

    check_rgb(run_debug(*tf, "albedo").at(c, c), srgb({0.2f, 0.4f, 0.6f}));
    check_rgb(run_debug(*tf, "metallic").at(c, c), glm::vec3(0.3f));
    check_rgb(run_debug(*tf, "roughness").at(c, c), glm::vec3(0.7f));
    check_rgb(run_debug(*tf, "normal").at(c, c), {0.5f, 0.5f, 1.0f});
    check_rgb(run_debug(*tf, "ao").at(c, c), glm::vec3(0.8f));
    check_rgb(run_debug(*tf, "emissive").at(c, c), srgb({0.1f, 0.2f, 0.3f}));
    // Linear view depth 3 between near 1 and far 11.
    check_rgb(run_debug(*tf, "depth").at(c, c), glm::vec3(0.2f));
    // Off the quad: the background.
    for (const char* v : {"albedo", "normal", "depth"})
        check_rgb(run_debug(*tf, v).at(1, 1), bg);

    // Lighting only: white albedo, the material's metallic/roughness, AO on the ambient.
    const DebugRun lit = run_debug(*tf, "lighting");
    const ref::BrdfInput white{glm::vec3(1.0f), 0.3f, 0.7f};
    const auto ray = test::pixel_ray(*tf, c, c);
    const glm::vec3 p = ray.origin + ray.dir * (-ray.origin.z / ray.dir.z);
    glm::vec3 e =
        ref::ambient(0.03f, glm::vec3(1.0f), 0.8f) +
        ref::directional_radiance(white, {0, 0, 1}, glm::normalize(glm::vec3(0, 0, 3) - p),
                                  l.direction, l.color, l.intensity);
    check_rgb(lit.at(c, c), srgb(e));

    // Wireframe: the quad's edges (and its diagonal) in the wire colour over the background,
    // the inside of the triangles empty.
    const DebugRun wire = run_debug(*tf, "wireframe");
    int wire_px = 0, other = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const glm::vec3 v = wire.at(x, y);
            if (std::abs(v.r - 0.9f) < 0.01f)
                ++wire_px;
            else if (v.r > 0.01f)
                ++other;
        }
    CHECK(wire_px > 3 * 20);
    CHECK(wire_px < kSize * kSize / 5);
    CHECK(other == 0);
    check_rgb(wire.at(c + 6, c - 6), bg);  // inside a triangle, off the diagonal
}

TEST_CASE("DebugView: the layered materials' views (clearcoat, sheen, specular, ior)") {
    test::GlErrorGuard guard;
    Scene s;
    Material m = test::flat_material({0.2f, 0.4f, 0.6f}, 0.0f, 0.7f);
    m.clearcoat_factor = 0.6f;
    m.clearcoat_roughness = 0.3f;
    m.clearcoat_texture.texture = add_texture(s, 128, 0, 0, false);  // R 0.502
    m.sheen_color = {0.9f, 0.5f, 0.1f};
    m.sheen_roughness = 0.4f;
    m.ior = 2.0f;
    m.specular_strength = 0.5f;
    m.specular_color = {1.0f, 2.0f, 0.5f};
    auto tf = quad_scene(std::move(s), m);
    const int c = kSize / 2;
    check_rgb(run_debug(*tf, "clearcoat").at(c, c), glm::vec3(0.6f * 128.0f / 255.0f));
    check_rgb(run_debug(*tf, "clearcoat_roughness").at(c, c), glm::vec3(0.3f));
    check_rgb(run_debug(*tf, "sheen_color").at(c, c), srgb({0.9f, 0.5f, 0.1f}));
    check_rgb(run_debug(*tf, "sheen_roughness").at(c, c), glm::vec3(0.4f));
    // F0 at ior 2 is 1/9, × the colour (clamped to 1), × the weight 0.5.
    const float f0 = 1.0f / 9.0f;
    check_rgb(run_debug(*tf, "specular").at(c, c),
              srgb(glm::vec3(f0, 2.0f * f0, 0.5f * f0) * 0.5f));
    check_rgb(run_debug(*tf, "ior").at(c, c), glm::vec3(0.5f));
    // A plain material reads the extensions' defaults: no coat, no sheen, F0 0.04, ior 1.5.
    auto plain = quad_scene(Scene{}, test::flat_material({0.2f, 0.4f, 0.6f}, 0.0f, 0.7f));
    check_rgb(run_debug(*plain, "clearcoat").at(c, c), glm::vec3(0.0f));
    check_rgb(run_debug(*plain, "sheen_color").at(c, c), glm::vec3(0.0f));
    check_rgb(run_debug(*plain, "specular").at(c, c), srgb(glm::vec3(0.04f)));
    check_rgb(run_debug(*plain, "ior").at(c, c), glm::vec3(0.25f));
}

TEST_CASE(
    "DebugView: an sRGB texture of 0.5 shows 0.5 in the albedo view; linear maps are not decoded") {
    test::GlErrorGuard guard;
    Scene s;
    Material m = test::flat_material(glm::vec3(1.0f), 1.0f, 1.0f);
    m.base_color.texture = add_texture(s, 128, 128, 128, true);
    m.metallic_roughness.texture = add_texture(s, 0, 128, 64, false);  // G roughness, B metallic
    auto tf = quad_scene(std::move(s), m);
    const int c = kSize / 2;
    check_rgb(run_debug(*tf, "albedo").at(c, c), glm::vec3(128.0f / 255.0f));
    // A decoded 128 would read 55/255 here.
    check_rgb(run_debug(*tf, "roughness").at(c, c), glm::vec3(128.0f / 255.0f));
    check_rgb(run_debug(*tf, "metallic").at(c, c), glm::vec3(64.0f / 255.0f));
}

TEST_CASE("DebugView: shadow map and shadow mask of light N") {
    test::GlErrorGuard guard;
    const DirectionalLight a = light_from_angles(0.0f, 45.0f, 3.0f);   // box shadow towards -z
    const DirectionalLight b = light_from_angles(90.0f, 45.0f, 2.0f);  // towards -x
    auto tf = test::make_frame(
        test::plane_and_box_scene({a, b}),
        test::look_camera({2.0f, 9.0f, 2.5f}, {0.0f, 0.0f, -0.3f}, 1.0f, 30.0f, 50.0f),
        {kSize, kSize});
    test::ForwardOptions opt;
    opt.shadow_params = {{"resolution", kSize}};  // one map texel per view pixel
    test::ForwardRun run(*tf, opt);
    const auto maps = run.shadow_maps();
    REQUIRE(maps.size() == 2);

    for (int light = 0; light < 2; ++light) {
        CAPTURE(light);
        const auto depth = test::read_depth(maps[std::size_t(light)]);
        const DebugRun view =
            run_debug(*tf, "shadow_map", light, maps, nullptr, run.shadow_views());
        int compared = 0;
        for (int y = 0; y < kSize; y += 3)
            for (int x = 0; x < kSize; x += 3) {
                const float d = depth[std::size_t(y) * kSize + std::size_t(x)];
                CHECK(std::abs(view.at(x, y).r - d) * 255.0f <= 1.0f);
                ++compared;
            }
        CHECK(compared > 100);
    }
    // Ground points in one light's shadow only (maps at the default resolution).
    test::ForwardRun sharp(*tf, {});
    const auto hires = sharp.shadow_maps();
    const glm::vec3 pa(0.0f, 0.0f, -1.0f), pb(-1.0f, 0.0f, 0.0f);
    const auto sa = test::project(*tf, pa), sb = test::project(*tf, pb),
               sl = test::project(*tf, {2.5f, 0, 2.0f});
    REQUIRE(sa);
    REQUIRE(sb);
    REQUIRE(sl);
    const DebugRun mask0 = run_debug(*tf, "shadow_mask", 0, hires, nullptr, sharp.shadow_views()),
                   mask1 = run_debug(*tf, "shadow_mask", 1, hires, nullptr, sharp.shadow_views());
    check_rgb(mask0.at(sa->x, sa->y), glm::vec3(0.0f));
    check_rgb(mask0.at(sb->x, sb->y), glm::vec3(1.0f));
    check_rgb(mask1.at(sa->x, sa->y), glm::vec3(1.0f));
    check_rgb(mask1.at(sb->x, sb->y), glm::vec3(0.0f));
    check_rgb(mask0.at(sl->x, sl->y), glm::vec3(1.0f));
    // Without the shadow maps (ShadowDepth disabled) nothing is shadowed.
    check_rgb(run_debug(*tf, "shadow_mask", 0, {}).at(sa->x, sa->y), glm::vec3(1.0f));
}

TEST_CASE("DebugView: the NaN/Inf finder marks exactly the non-finite pixels") {
    test::GlErrorGuard guard;
    const float nan = std::numeric_limits<float>::quiet_NaN(),
                inf = std::numeric_limits<float>::infinity();
    std::vector<float> rgba(std::size_t(kSize * kSize * 4), 0.5f);
    auto put = [&](int x, int y, glm::vec4 v) {
        for (int k = 0; k < 4; ++k)
            rgba[std::size_t((y * kSize + x) * 4 + k)] = v[k];
    };
    put(3, 4, {nan, 0, 0, 1});
    put(10, 4, {0, inf, 0, 1});
    put(20, 30, {0, 0, -inf, 1});
    auto hdr = test::make_float_texture(kSize, kSize, rgba);
    Scene s;
    auto tf =
        test::make_frame(std::move(s), test::look_camera({0, 0, 3}, {0, 0, 0}), {kSize, kSize});
    const DebugRun v = run_debug(*tf, "nonfinite", 0, {}, &hdr.view);
    check_rgb(v.at(3, 4), {1, 0, 1});
    check_rgb(v.at(10, 4), {1, 1, 0});
    check_rgb(v.at(20, 30), {0, 1, 1});
    const float y = 0.5f;  // luminance of (0.5, 0.5, 0.5)
    const glm::vec3 grey(0.25f * ref::encode_srgb(y / (1.0f + y)));
    int finite_ok = 0;
    for (int yy = 0; yy < kSize; ++yy)
        for (int x = 0; x < kSize; ++x) {
            if ((x == 3 && yy == 4) || (x == 10 && yy == 4) || (x == 20 && yy == 30)) continue;
            const glm::vec3 got = v.at(x, yy);
            finite_ok += std::abs(got.r - grey.r) * 255.0f <= 1.0f &&
                         std::abs(got.g - grey.g) * 255.0f <= 1.0f;
        }
    CHECK(finite_ok == kSize * kSize - 3);
}
