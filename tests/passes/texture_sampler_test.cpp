// glTF samplers reach the GPU: one 4×1 texture (red, green, blue, white texels) on three quads
// whose slots sample it with REPEAT, CLAMP_TO_EDGE and MIRRORED_REPEAT (nearest magnification),
// with uv' = 2u − 0.5 so a quarter of each quad reads outside [0, 1]. The albedo view must show,
// pixel by pixel, the texel each wrap mode selects; and TextureSettingsTest imports its samplers.
#include <cmath>

#include <doctest/doctest.h>

#include "core/scene/gltf_json.h"
#include "core/scene/import.h"
#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

constexpr int kSize = 64;
const glm::vec3 kTexels[4] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};

int add_strip_texture(Scene& s) {
    TextureData t;
    t.source = "<4x1 strip>";
    t.image.width = 4;
    t.image.height = 1;
    t.image.channels = 4;
    for (const glm::vec3& c : kTexels)
        for (float v : {c.r, c.g, c.b, 1.0f})
            t.image.u8.push_back(std::uint8_t(v * 255.0f));
    s.textures.push_back(std::move(t));
    return int(s.textures.size()) - 1;
}

// The texel (of 4) a wrap mode picks for the normalized coordinate u.
int texel_for(TextureWrap wrap, double u) {
    double t = u;
    if (wrap == TextureWrap::ClampToEdge)
        t = std::clamp(u, 0.0, 0.999999);
    else if (wrap == TextureWrap::Repeat)
        t = u - std::floor(u);
    else {
        const double m = std::fmod(std::abs(u), 2.0);
        t = m < 1.0 ? m : 2.0 - m;
        t = std::min(t, 0.999999);
    }
    return int(t * 4.0);
}

}  // namespace

TEST_CASE(
    "glTF samplers: REPEAT, CLAMP_TO_EDGE and MIRRORED_REPEAT sample the same image differently") {
    test::GlErrorGuard guard;
    for (const TextureWrap wrap :
         {TextureWrap::Repeat, TextureWrap::ClampToEdge, TextureWrap::MirroredRepeat}) {
        CAPTURE(int(wrap));
        Scene s;
        const int tex = add_strip_texture(s);
        Material m;
        m.name = "strip";
        m.metallic_factor = 0.0f;
        m.base_color.texture = tex;
        m.base_color.uv_transform = texture_transform_matrix({-0.5f, 0.0f}, 0.0f, {2.0f, 1.0f});
        m.base_color.sampler.wrap_s = wrap;
        m.base_color.sampler.mag_filter = TextureFilter::Nearest;
        test::add_object(s, test::make_quad(2.0f, 2.0f), m, glm::mat4(1.0f));
        auto tf = test::make_frame(std::move(s),
                                   test::look_camera({0, 0, 3}, {0, 0, 0}, 1.0f, 11.0f, 45.0f),
                                   {kSize, kSize});
        test::PassHarness h("DebugView", "debug");
        h.set("view", std::string("albedo"));
        const auto& ldr = h.output("ldr", {graph::Format::RGBA8, kSize, kSize, 1, 1});
        h.output("depth", {graph::Format::Depth32F, kSize, kSize, 1, 1});
        h.run(tf->frame);
        const std::vector<float> px = test::read_rgba(ldr);

        int checked = 0, outside = 0, wrong = 0;
        const int y = kSize / 2;
        for (int x = 0; x < kSize; ++x) {
            const test::Ray ray = test::pixel_ray(*tf, x, y);
            const float hit_x = ray.origin.x + ray.dir.x * (-ray.origin.z / ray.dir.z);
            if (std::abs(hit_x) > 0.98f) continue;             // off the quad or at its edge
            const double u = 2.0 * (hit_x * 0.5 + 0.5) - 0.5;  // uv' of this pixel
            if (std::abs(u * 4.0 - std::round(u * 4.0)) < 0.15) continue;  // near a texel border
            const glm::vec3 want = kTexels[texel_for(wrap, u)];
            const std::size_t k = (std::size_t(y) * kSize + std::size_t(x)) * 4;
            const glm::vec3 got(px[k], px[k + 1], px[k + 2]);
            ++checked;
            if (u < 0.0 || u > 1.0) ++outside;
            if (glm::length(got - want) > 0.02f) {
                ++wrong;
                MESSAGE("x " << x << " u " << u << ": got " << got.r << "," << got.g << ","
                             << got.b);
            }
        }
        CHECK(checked > kSize / 2);
        CHECK(outside > kSize / 8);  // the test really reads outside [0, 1]
        CHECK(wrong == 0);
    }
}

TEST_CASE("glTF samplers: TextureSettingsTest's wrap modes reach the material slots") {
    const auto path =
        test::asset_or_skip("gltf_tests/TextureSettingsTest/glTF/TextureSettingsTest.gltf");
    if (path.empty()) return;
    const Scene s = import_scene(path);
    int clamp_t = 0, clamp_s = 0, mirror_t = 0, mirror_s = 0, plain = 0;
    for (const Material& m : s.materials) {
        if (!m.base_color.valid()) continue;
        const TextureSampler& sm = m.base_color.sampler;
        CHECK(sm.mag_filter == TextureFilter::Linear);               // 9729 in the file
        CHECK(sm.min_filter == TextureFilter::NearestMipmapLinear);  // 9986
        if (sm.wrap_s == TextureWrap::Repeat && sm.wrap_t == TextureWrap::ClampToEdge) ++clamp_t;
        if (sm.wrap_s == TextureWrap::ClampToEdge && sm.wrap_t == TextureWrap::Repeat) ++clamp_s;
        if (sm.wrap_s == TextureWrap::Repeat && sm.wrap_t == TextureWrap::MirroredRepeat)
            ++mirror_t;
        if (sm.wrap_s == TextureWrap::MirroredRepeat && sm.wrap_t == TextureWrap::Repeat)
            ++mirror_s;
        if (sm.wrap_s == TextureWrap::Repeat && sm.wrap_t == TextureWrap::Repeat) ++plain;
    }
    // The file's textures: clamp T twice (RepeatSClampT), clamp S twice, mirror T and S once each.
    CHECK(clamp_t >= 1);
    CHECK(clamp_s >= 1);
    CHECK(mirror_t == 1);
    CHECK(mirror_s == 1);
    CHECK(plain >= 1);
}
