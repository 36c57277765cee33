// Tonemap: every operator × encoding against passes/tonemap_reference.h within 1/255, NaN/Inf
// handling and counting, the sRGB curve itself.
#include <cmath>
#include <limits>

#include <doctest/doctest.h>

#include "core/gl/debug.h"
#include "passes/registry.h"
#include "passes/tonemap.h"
#include "passes/tonemap_reference.h"
#include "tests/passes/pass_harness.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
namespace ref = facet::passes::reference;

namespace {

// A row of HDR colours covering the operators' interesting ranges (greys and colours).
std::vector<glm::vec3> hdr_samples() {
    std::vector<glm::vec3> v;
    for (float x : {0.0f, 0.0005f, 0.002f, 0.01f, 0.05f, 0.1f, 0.18f, 0.3f, 0.5f, 0.75f, 0.9f, 1.0f,
                    1.5f, 2.0f, 4.0f, 8.0f, 16.0f, 100.0f, 1000.0f})
        v.emplace_back(x);
    v.emplace_back(1.0f, 0.2f, 0.05f);
    v.emplace_back(0.02f, 0.5f, 3.0f);
    v.emplace_back(5.0f, 0.0f, 0.7f);
    v.emplace_back(0.07f, 0.09f, 0.06f);
    return v;
}

struct Frame {
    graph::FrameData frame;
};

}  // namespace

TEST_CASE("Tonemap: every operator and encoding matches the formula within 1/255") {
    test::GlErrorGuard guard;
    const auto samples = hdr_samples();
    const int w = int(samples.size());
    std::vector<float> rgba;
    for (const auto& c : samples) rgba.insert(rgba.end(), {c.r, c.g, c.b, 1.0f});
    auto hdr = test::make_float_texture(w, 1, rgba);

    const auto* type = passes::builtin_registry().find("Tonemap");
    REQUIRE(type);
    const auto& ops = type->find_param("operator")->choices;
    const auto& encs = type->find_param("encoding")->choices;
    REQUIRE(ops.size() == std::size(ref::kToneOperatorNames));
    REQUIRE(encs.size() == std::size(ref::kEncodingNames));

    test::PassHarness h("Tonemap");
    h.input("hdr", hdr.view);
    const auto& ldr = h.output("ldr", {graph::Format::RGBA8, w, 1, 1, 1});
    graph::FrameData frame;
    for (std::size_t o = 0; o < ops.size(); ++o) {
        REQUIRE(ops[o] == ref::kToneOperatorNames[o]);
        for (std::size_t e = 0; e < encs.size(); ++e) {
            REQUIRE(encs[e] == ref::kEncodingNames[e]);
            for (float exposure : {1.0f, 0.5f, 2.5f}) {
                h.set("operator", ops[o]);
                h.set("encoding", encs[e]);
                h.set("exposure", exposure);
                h.run(frame);
                const auto px = test::read_rgba(ldr);
                for (int i = 0; i < w; ++i) {
                    const glm::vec3 expect = ref::tonemap_pixel(ref::ToneOperator(o), ref::Encoding(e),
                                                                exposure, samples[std::size_t(i)]);
                    for (int c = 0; c < 3; ++c) {
                        const float got = px[std::size_t(i) * 4 + std::size_t(c)];
                        CAPTURE(ops[o]);
                        CAPTURE(encs[e]);
                        CAPTURE(exposure);
                        CAPTURE(samples[std::size_t(i)][c]);
                        CHECK(std::abs(got - expect[c]) * 255.0f <= 1.0f);
                    }
                }
            }
        }
    }
}

TEST_CASE("Tonemap: known values of the formulas") {
    // Hand-checked anchors, so the reference itself cannot drift unnoticed.
    CHECK(ref::tonemap_reinhard(glm::vec3(1.0f)).x == doctest::Approx(0.5f));
    CHECK(ref::tonemap_exposure(glm::vec3(1.0f)).x == doctest::Approx(1.0f - std::exp(-1.0f)));
    CHECK(ref::tonemap_aces_narkowicz(glm::vec3(0.0f)).x == doctest::Approx(0.0f));
    CHECK(ref::tonemap_aces_narkowicz(glm::vec3(1.0f)).x == doctest::Approx(2.54f / 3.16f));
    // Khronos PBR Neutral leaves low values nearly linear (offset only) and maps 1.0 below 1.
    CHECK(ref::tonemap_khronos_neutral(glm::vec3(0.5f)).x == doctest::Approx(0.46f));
    CHECK(ref::tonemap_khronos_neutral(glm::vec3(1.0f)).x < 1.0f);
    CHECK(ref::tonemap_aces_hill(glm::vec3(0.18f)).x == doctest::Approx(0.18f).epsilon(0.35));
    CHECK(ref::encode_srgb(0.0f) == 0.0f);
    CHECK(ref::encode_srgb(1.0f) == doctest::Approx(1.0f));
    CHECK(ref::encode_srgb(0.0031308f) == doctest::Approx(0.04045f).epsilon(1e-3));
    CHECK(ref::encode_srgb(0.18f) == doctest::Approx(0.46135f).epsilon(1e-4));
    for (int i = 0; i <= 255; ++i) {
        const float v = float(i) / 255.0f;
        CHECK(ref::encode_srgb(ref::decode_srgb(v)) == doctest::Approx(v).epsilon(1e-5));
    }
}

TEST_CASE("Tonemap: NaN and Inf are counted and do not spread") {
    test::GlErrorGuard guard;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const int w = 8, h = 4;
    std::vector<float> rgba(std::size_t(w * h * 4), 0.25f);
    auto put = [&](int x, int y, glm::vec4 c) {
        for (int k = 0; k < 4; ++k) rgba[std::size_t((y * w + x) * 4 + k)] = c[k];
    };
    put(1, 1, {nan, 0.25f, 0.25f, 1});
    put(5, 2, {inf, inf, inf, 1});
    put(6, 3, {-inf, 0.25f, nan, 1});
    auto hdr = test::make_float_texture(w, h, rgba);
    test::PassHarness ht("Tonemap", "tonemap_nan");
    ht.set("operator", std::string("reinhard"));
    ht.input("hdr", hdr.view);
    const auto& ldr = ht.output("ldr", {graph::Format::RGBA8, w, h, 1, 1});
    graph::FrameData frame;
    ht.run(frame);
    const auto px = test::read_rgba(ldr);
    const float normal = ref::tonemap_pixel(ref::ToneOperator::Reinhard, ref::Encoding::Srgb, 1.0f,
                                            glm::vec3(0.25f)).x;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool special = (x == 1 && y == 1) || (x == 5 && y == 2) || (x == 6 && y == 3);
            for (int c = 0; c < 3; ++c) {
                const float v = px[std::size_t((y * w + x) * 4 + c)];
                REQUIRE(std::isfinite(v));
                if (!special) CHECK(std::abs(v - normal) * 255.0f <= 1.0f);
            }
        }
    // NaN → 0 in its channel, +Inf → white, −Inf → 0.
    CHECK(px[std::size_t((1 * w + 1) * 4 + 0)] == 0.0f);
    CHECK(px[std::size_t((2 * w + 5) * 4 + 0)] >= 254.0f / 255.0f);
    CHECK(px[std::size_t((3 * w + 6) * 4 + 0)] == 0.0f);
    CHECK(px[std::size_t((3 * w + 6) * 4 + 2)] == 0.0f);
    const auto count = passes::tonemap_nonfinite_pixels("tonemap_nan");
    REQUIRE(count.has_value());
    CHECK(*count == 3u);
    CHECK_FALSE(passes::tonemap_nonfinite_pixels("no_such_pass").has_value());
}
