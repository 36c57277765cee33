// Which glTF min filters get anisotropic filtering (sampler_anisotropy), and that it reaches the
// pixels: a floor seen at a grazing angle, textured with stripes across u and nothing along v,
// its v repeated 16 times so the footprint is long along v only. An isotropic lookup picks its
// mip from the long axis and greys the stripes out; a 16x anisotropic one keeps them. The
// Khronos glTF Sample Renderer filters NEAREST_MIPMAP_LINEAR (TextureSettingsTest's filter)
// anisotropically, and so must Facet: 33.3 dB against it without, 36.4 with.
#include <algorithm>
#include <cstdlib>

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/scene/gltf_json.h"
#include "core/scene/gpu_scene.h"
#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

constexpr int kSize = 96;
constexpr int kTex = 64;

// 64x64, stripes 16 texels wide across u (black, white, black, white), constant along v.
int add_stripe_texture(Scene& s) {
    TextureData t;
    t.source = "<u stripes>";
    t.image.width = t.image.height = kTex;
    t.image.channels = 4;
    for (int y = 0; y < kTex; ++y)
        for (int x = 0; x < kTex; ++x) {
            const std::uint8_t v = (x / 16) % 2 ? 255 : 0;
            for (std::uint8_t c : {v, v, v, std::uint8_t(255)})
                t.image.u8.push_back(c);
        }
    s.textures.push_back(std::move(t));
    return int(s.textures.size()) - 1;
}

// The albedo's contrast (max - min of red) along a screen row just above the middle (the floor
// about 5.7 units away: ~90 texels a pixel along v, ~1.4 along u), over the
// floor's pixels only (the background is cleared to a negative marker by the DebugView pass).
float stripe_contrast(TextureFilter min_filter, float anisotropy_cap = 16.0f) {
    Scene s;
    Material m;
    m.name = "stripes";
    m.metallic_factor = 0.0f;
    m.base_color.texture = add_stripe_texture(s);
    m.base_color.uv_transform = texture_transform_matrix({0.0f, 0.0f}, 0.0f, {1.0f, 16.0f});
    m.base_color.sampler.mag_filter = TextureFilter::Linear;
    m.base_color.sampler.min_filter = min_filter;
    // The XY quad laid flat (facing +Y), 2 wide, 8 deep.
    const glm::mat4 flat = glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0));
    test::add_object(s, test::make_quad(2.0f, 8.0f), m, flat);
    auto tf = test::make_frame(std::move(s),
                               test::look_camera({0, 0.35f, 4.2f}, {0, 0, 0}, 0.05f, 20.0f, 40.0f),
                               {kSize, kSize});
    tf->gpu->cap_anisotropy(anisotropy_cap);
    test::PassHarness h("DebugView", "debug");
    h.set("view", std::string("albedo"));
    const auto& ldr = h.output("ldr", {graph::Format::RGBA8, kSize, kSize, 1, 1});
    h.output("depth", {graph::Format::Depth32F, kSize, kSize, 1, 1});
    h.run(tf->frame);
    const std::vector<float> px = test::read_rgba(ldr);
    const int y = kSize / 2 + 3;
    float lo = 1.0f, hi = 0.0f;
    int covered = 0;
    for (int x = 0; x < kSize; ++x) {
        const test::Ray ray = test::pixel_ray(*tf, x, y);
        if (!(ray.dir.y < 0.0f)) continue;
        const float t = -ray.origin.y / ray.dir.y;
        const glm::vec3 hit = ray.origin + ray.dir * t;
        if (std::abs(hit.x) > 0.9f || std::abs(hit.z) > 3.9f)
            continue;  // off the floor or at its edge
        const float r = px[(std::size_t(y) * kSize + std::size_t(x)) * 4];
        lo = std::min(lo, r);
        hi = std::max(hi, r);
        ++covered;
    }
    MESSAGE("min filter " << int(min_filter) << ": " << covered << " floor pixels, red " << lo
                          << " .. " << hi);
    REQUIRE(covered > 12);  // the row crosses the floor
    return hi - lo;
}

}  // namespace

TEST_CASE("sampler_anisotropy: linear mip filters get the driver's anisotropy, NEAREST and "
          "unmipped ones none") {
    TextureSampler s;
    CHECK(sampler_anisotropy(s, 16.0f) == 16.0f);  // no sampler: LINEAR / LINEAR_MIPMAP_LINEAR
    for (TextureFilter f : {TextureFilter::LinearMipmapLinear, TextureFilter::NearestMipmapLinear,
                            TextureFilter::LinearMipmapNearest}) {
        CAPTURE(int(f));
        s.min_filter = f;
        s.mag_filter = TextureFilter::Linear;
        CHECK(sampler_anisotropy(s, 16.0f) == 16.0f);
        CHECK(sampler_anisotropy(s, 4.0f) == 4.0f);
        s.mag_filter = TextureFilter::Nearest;  // the file wants texels
        CHECK(sampler_anisotropy(s, 16.0f) == 1.0f);
    }
    s.mag_filter = TextureFilter::Linear;
    for (TextureFilter f :
         {TextureFilter::NearestMipmapNearest, TextureFilter::Linear, TextureFilter::Nearest}) {
        CAPTURE(int(f));
        s.min_filter = f;
        CHECK(sampler_anisotropy(s, 16.0f) == 1.0f);
    }
}

TEST_CASE("Anisotropic filtering: NEAREST_MIPMAP_LINEAR keeps stripes at a grazing angle that "
          "NEAREST_MIPMAP_NEAREST greys") {
    test::GlErrorGuard guard;
    GLfloat max_aniso = 1.0f;
    glGetFloatv(0x84FF, &max_aniso);  // GL_MAX_TEXTURE_MAX_ANISOTROPY
    if (max_aniso < 8.0f) {
        MESSAGE("driver offers anisotropy " << max_aniso << ": skipped");
        return;
    }
    const float isotropic = stripe_contrast(TextureFilter::NearestMipmapNearest);
    const float aniso = stripe_contrast(TextureFilter::NearestMipmapLinear);
    const float trilinear = stripe_contrast(TextureFilter::LinearMipmapLinear);
    CHECK(isotropic < 0.35f);  // a coarse mip: the stripes are (nearly) grey
    CHECK(aniso > 0.6f);
    CHECK(trilinear > 0.6f);
}

TEST_CASE("GpuScene::cap_anisotropy: capped at 1 the stripes grey as isotropic filtering does; "
          "the cap lifted, they come back") {
    test::GlErrorGuard guard;
    GLfloat max_aniso = 1.0f;
    glGetFloatv(0x84FF, &max_aniso);  // GL_MAX_TEXTURE_MAX_ANISOTROPY
    if (max_aniso < 8.0f) {
        MESSAGE("driver offers anisotropy " << max_aniso << ": skipped");
        return;
    }
    // Trilinear slots (the base textures) and NEAREST_MIPMAP_LINEAR ones (sampler views) alike.
    CHECK(stripe_contrast(TextureFilter::LinearMipmapLinear, 1.0f) < 0.35f);
    CHECK(stripe_contrast(TextureFilter::NearestMipmapLinear, 1.0f) < 0.35f);
    CHECK(stripe_contrast(TextureFilter::NearestMipmapLinear, 16.0f) > 0.6f);

    // Lifting the cap on the same GpuScene restores the upload's value on every texture.
    Scene s;
    Material m;
    m.base_color.texture = add_stripe_texture(s);
    m.base_color.sampler.min_filter = TextureFilter::NearestMipmapLinear;
    test::add_object(s, test::make_quad(1.0f, 1.0f), m, glm::mat4(1.0f));
    GpuScene gpu(s);
    auto aniso_of = [](GLuint tex) {
        GLfloat v = 0.0f;
        glGetTextureParameterfv(tex, 0x84FE, &v);  // GL_TEXTURE_MAX_ANISOTROPY
        return v;
    };
    CHECK(aniso_of(gpu.texture(0)) == gpu.max_anisotropy());
    gpu.cap_anisotropy(1.0f);
    CHECK(gpu.anisotropy_in_use() == 1.0f);
    CHECK(aniso_of(gpu.texture(0)) == 1.0f);
    gpu.cap_anisotropy(16.0f);
    CHECK(gpu.anisotropy_in_use() == gpu.max_anisotropy());
    CHECK(aniso_of(gpu.texture(0)) == gpu.max_anisotropy());
}

TEST_CASE("FACET_MAX_ANISOTROPY caps the anisotropy; a bad value is ignored") {
    ::unsetenv("FACET_MAX_ANISOTROPY");
    CHECK(anisotropy_limit() == 16.0f);
    ::setenv("FACET_MAX_ANISOTROPY", "4", 1);
    CHECK(anisotropy_limit() == 4.0f);
    ::setenv("FACET_MAX_ANISOTROPY", "1", 1);
    CHECK(anisotropy_limit() == 1.0f);
    for (const char* bad : {"0.5", "17", "abc", "4x"}) {
        ::setenv("FACET_MAX_ANISOTROPY", bad, 1);
        CHECK(anisotropy_limit() == 16.0f);
    }
    ::unsetenv("FACET_MAX_ANISOTROPY");
}
