// The reference render's pieces: Downsample is an exact box filter, ShadowMask agrees with
// ReferenceShadow's exact visibility on the built-in scene except along shadow edges, and the
// reference pipeline shades shadowed ground darker than an unshadowed render.
#include <doctest/doctest.h>

#include "tests/stability/stability_util.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
using namespace facet::app::bench;

TEST_CASE("Downsample: each output pixel is the mean of its 4x4 block") {
    test::GlErrorGuard guard;
    BenchScene bs = builtin_scene();
    Renderer r(bs.scene, bs.camera);
    auto desc = parse_desc(R"({"pipeline": "box", "resources": {
            "src": {"imported": true, "format": "rgba32f", "size": [8, 4]},
            "dst": {"format": "rgba32f", "size": [2, 1]}},
        "passes": [{"name": "down", "type": "Downsample", "inputs": {"src": "src"}, "outputs": {"dst": "dst"},
                    "params": {"factor": 4}}],
        "output": "dst"})",
                           "<box>");
    r.use(desc, {8, 4});
    std::vector<float> texels(8 * 4 * 4);
    for (int i = 0; i < 8 * 4; ++i)
        for (int c = 0; c < 4; ++c)
            texels[std::size_t(i * 4 + c)] = float(i) + 100.0f * float(c);
    GLuint tex = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &tex);
    glTextureStorage2D(tex, 1, GL_RGBA32F, 8, 4);
    glTextureSubImage2D(tex, 0, 0, 0, 8, 4, GL_RGBA, GL_FLOAT, texels.data());
    r.executor().import_texture("src", tex);
    r.render();
    const Image out = r.read("dst");
    REQUIRE(out.width == 2);
    // Block x 0: texels i = y*8 + x, x 0..3, y 0..3: mean of x = 1.5, of y*8 = 12 → 13.5.
    // Means of 16 small integers: exact in float whatever the summation order; 1e-7 relative
    // (about one ulp) for a GPU that divides inexactly (was the default Approx, 1.2e-5 (1+|x|)).
    CHECK_REL(out.f32[0], 13.5, 1e-7);
    CHECK_REL(out.f32[1], 113.5, 1e-7);
    CHECK_REL(out.f32[4], 17.5, 1e-7);

    r.executor().import_texture("src", 0);
    glDeleteTextures(1, &tex);
}

TEST_CASE("ShadowMask against ReferenceShadow on the built-in scene: shadow edges only") {
    test::GlErrorGuard guard;
    BenchScene bs = builtin_scene();
    Renderer r(bs.scene, bs.camera);
    const graph::Extent size{192, 108};
    const auto ref = reference_visibility(r, size);
    REQUIRE(ref.size() == 2);
    // Both lights cast visible shadows, and the exact mask has lit and shadowed pixels.
    for (const auto& v : ref) {
        int shadowed = 0;
        for (std::size_t i = 0; i < v.pixel_count(); ++i)
            shadowed += metrics::lit(v, i) ? 0 : 1;
        CHECK(shadowed > int(v.pixel_count() / 50));
        CHECK(shadowed < int(v.pixel_count() * 9 / 10));
    }
    const auto m2048 = mask_mismatch(r, {2048, "pcf3", 1}, size, ref);
    MESSAGE("mismatch at 2048² PCF 3x3: " << m2048.percent << "%");
    CHECK(m2048.percent < 2.0);
    // A coarser map is worse: the mismatch measures shadow-map error, not noise.
    const auto m128 = mask_mismatch(r, {128, "hard", 1}, size, ref);
    CHECK(m128.percent > m2048.percent);
}

TEST_CASE("reference pipeline: 16 spp with exact visibility darkens exactly the shadowed ground") {
    test::GlErrorGuard guard;
    BenchScene bs = builtin_scene();
    Renderer r(bs.scene, bs.camera);
    const graph::Extent size{96, 54};
    const Reference ref = render_reference(r, size);
    REQUIRE(ref.hdr.width == size.width);
    CHECK(stability::all_finite(ref.hdr));
    // The same frame without shadows (ShadowDepth disabled: PBRForward's fallback is "no shadow").
    auto desc = point_desc(default_point());
    const auto diags = graph::apply_disable(desc, "shadow");
    REQUIRE(diags.empty());
    r.use(desc, size);
    r.render();
    const Image unshadowed = r.read("hdr");
    // Where both lights are exactly blocked at the pixel centre (shadowed ground, and surfaces
    // facing away from both lights, which only ambient reaches either way), the reference is
    // never brighter, and much darker for the shadowed ground.
    int both = 0, darker = 0, brighter = 0;
    for (std::size_t i = 0; i < ref.hdr.pixel_count(); ++i) {
        if (metrics::lit(ref.vis[0], i) || metrics::lit(ref.vis[1], i)) continue;
        ++both;
        const float a = ref.hdr.f32[i * 4 + 1], b = unshadowed.f32[i * 4 + 1];
        darker += a < 0.5f * b ? 1 : 0;
        brighter += a > 1.05f * b + 1e-3f ? 1 : 0;
    }
    REQUIRE(both > 20);
    CHECK(darker > both / 3);
    CHECK(brighter < both / 10);  // edge pixels, where 16 samples see lit parts
    // And it is close to the real-time default frame overall (RMSE in linear radiance).
    r.use(point_desc(default_point()), size);
    r.render();
    const auto e = metrics::rmse_rgb(r.read("hdr"), ref.hdr);
    const auto zero = metrics::rmse_rgb(Image{ref.hdr.width,
                                              ref.hdr.height,
                                              4,
                                              true,
                                              {},
                                              std::vector<float>(ref.hdr.f32.size(), 0.0f)},
                                        ref.hdr);
    MESSAGE("RMSE default vs reference at 96x54: " << e.rmse << " (RMS of the reference "
                                                   << zero.rmse << ")");
    // At this size edges dominate (4x MSAA against 16 spp); the error is still a small part of
    // the signal.
    CHECK(e.rmse < 0.4 * zero.rmse);
}
