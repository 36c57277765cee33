// HDR inputs 0, 1e6, +Inf, -Inf, NaN and a negative value through Tonemap, for every operator:
// the output is finite and as shaders/tonemap/tonemap.frag documents it — NaN, −Inf and
// negatives become 0 (black), +Inf the largest half float (white under every operator), 1e6
// white, 0 black.
#include <limits>

#include <doctest/doctest.h>

#include "tests/stability/stability_util.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
using namespace facet::app::bench;

TEST_CASE("Tonemap: 0, 1e6, +Inf, -Inf, NaN and -1 give finite, documented output") {
    test::GlErrorGuard guard;
    BenchScene bs = builtin_scene();
    Renderer r(bs.scene, bs.camera);
    const float inf = std::numeric_limits<float>::infinity(),
                nan = std::numeric_limits<float>::quiet_NaN();
    const float in[6] = {0.0f, 1e6f, inf, -inf, nan, -1.0f};
    const float expect[6] = {0.0f, 1.0f, 1.0f, 0.0f, 0.0f, 0.0f};
    std::vector<float> texels;
    for (float v : in)
        texels.insert(texels.end(), {v, v, v, 1.0f});
    GLuint tex = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &tex);
    glTextureStorage2D(tex, 1, GL_RGBA32F, 6, 1);
    glTextureSubImage2D(tex, 0, 0, 0, 6, 1, GL_RGBA, GL_FLOAT, texels.data());
    for (const char* op :
         {"none", "reinhard", "exposure", "aces", "aces_narkowicz", "khronos_neutral"})
        for (const char* enc : {"srgb", "linear"}) {
            CAPTURE(op);
            CAPTURE(enc);
            auto desc = parse_desc(R"({"pipeline": "tm", "resources": {
                    "hdr": {"imported": true, "format": "rgba32f", "size": [6, 1]}},
                "passes": [{"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hdr"},
                            "outputs": {"ldr": "ldr"}}],
                "output": "ldr"})",
                                   "<tm>");
            set(desc, std::string("tonemap.operator=") + op);
            set(desc, std::string("tonemap.encoding=") + enc);
            r.use(desc, {6, 1});
            r.executor().import_texture("hdr", tex);
            r.render();
            const Image ldr = r.read("ldr");
            REQUIRE(ldr.width == 6);
            REQUIRE(stability::all_finite(ldr));
            for (int i = 0; i < 6; ++i) {
                CAPTURE(in[i]);
                // Black or white in the 8-bit target: 0 or 255, or the neighbouring code where
                // the operator gives 1 − ε (Reinhard of 65504), as GL 4.5 §2.3.5.2 allows either
                // nearest code. One code (was epsilon(0.004): ±0.008 at 1, two codes).
                for (int c = 0; c < 3; ++c)
                    CHECK_ABS(ldr.f32[std::size_t(i * 4 + c)], expect[i], 1.0 / 255.0);
            }
        }
    r.executor().import_texture("hdr", 0);
    glDeleteTextures(1, &tex);
}
