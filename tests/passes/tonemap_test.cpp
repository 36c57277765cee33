// Tonemap: every operator × encoding against tests/support/tonemap_reference.h within 1/255, both
// the CPU formulas and the GPU pass against values computed from the operators' publications,
// NaN/Inf handling and counting, the sRGB curve itself.
#include <cmath>
#include <limits>

#include <doctest/doctest.h>

#include "core/gl/debug.h"
#include "passes/registry.h"
#include "passes/tonemap.h"
#include "tests/passes/pass_harness.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"
#include "tests/support/tonemap_reference.h"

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
    for (const auto& c : samples)
        rgba.insert(rgba.end(), {c.r, c.g, c.b, 1.0f});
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
                    const glm::vec3 expect = ref::tonemap_pixel(
                        ref::ToneOperator(o), ref::Encoding(e), exposure, samples[std::size_t(i)]);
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

// Published values, computed in double precision (python3) from each operator's own
// publication, not from Facet's code ("none" is the clamp to [0, 1]):
//  - Reinhard et al. 2002, "Photographic Tone Reproduction for Digital Images", eq. 3: x/(1+x).
//  - exposure: 1 − e^(−x).
//  - Narkowicz 2016, "ACES Filmic Tone Mapping Curve" (knarkowicz.wordpress.com/2016/01/06):
//    saturate(x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14)); 1.0 → 2.54/3.16 ("1 maps to ~0.8").
//  - Hill's ACESFitted, TheRealMJP/BakingLab BakingLab/ACES.hlsl: mul(ACESOutputMat,
//    RRTAndODTFit(mul(ACESInputMat, x))), saturated. Mid-grey 0.18 → 0.10559.
//  - Khronos PBR Neutral, KhronosGroup/ToneMapping PBR_Neutral/README.md "PBR Neutral
//    Specification" (F90 = 0.04, Ks = 0.8 − F90, Kd = 0.15), evaluated from the spec's
//    formulas: f = x − x²/(4 F90) or F90, p_n = 1 − (1 − Ks)²/(p + 1 − 2 Ks),
//    g = 1/(Kd (p − p_n) + 1), c_out = (c − f) (p_n/p) g + p_n (1 − g).
namespace {

struct Published {
    ref::ToneOperator op;
    glm::vec3 in, out;
};
// clang-format off
const Published kPublished[] = {
    {ref::ToneOperator::None, glm::vec3(0.5f), glm::vec3(0.5f)},  // clamp(x, 0, 1)
    {ref::ToneOperator::None, {2.0f, 0.3f, 0.0f}, {1.0f, 0.3f, 0.0f}},
    {ref::ToneOperator::Reinhard, glm::vec3(0.18f), glm::vec3(0.152542373f)},
    {ref::ToneOperator::Reinhard, glm::vec3(1.0f), glm::vec3(0.5f)},
    {ref::ToneOperator::Reinhard, glm::vec3(4.0f), glm::vec3(0.8f)},
    {ref::ToneOperator::Exposure, glm::vec3(0.18f), glm::vec3(0.164729789f)},
    {ref::ToneOperator::Exposure, glm::vec3(1.0f), glm::vec3(0.632120559f)},
    {ref::ToneOperator::Exposure, glm::vec3(4.0f), glm::vec3(0.981684361f)},
    {ref::ToneOperator::AcesNarkowicz, glm::vec3(0.18f), glm::vec3(0.266898920f)},
    {ref::ToneOperator::AcesNarkowicz, glm::vec3(0.5f), glm::vec3(0.616306954f)},
    {ref::ToneOperator::AcesNarkowicz, glm::vec3(1.0f), glm::vec3(0.803797468f)},
    {ref::ToneOperator::AcesNarkowicz, glm::vec3(2.0f), glm::vec3(0.914855072f)},
    {ref::ToneOperator::AcesNarkowicz, glm::vec3(4.0f), glm::vec3(0.973417110f)},
    {ref::ToneOperator::Aces, glm::vec3(0.18f), {0.105591247f, 0.105591247f, 0.105590191f}},
    {ref::ToneOperator::Aces, glm::vec3(1.0f), {0.619115427f, 0.619115427f, 0.619109236f}},
    {ref::ToneOperator::Aces, glm::vec3(4.0f), {0.909013768f, 0.909013768f, 0.909004678f}},
    {ref::ToneOperator::Aces, {1.0f, 0.2f, 0.05f}, {0.674068103f, 0.145507893f, 0.029203032f}},
    {ref::ToneOperator::Aces, {0.02f, 0.5f, 3.0f}, {0.127468147f, 0.386919848f, 0.886779007f}},
    {ref::ToneOperator::KhronosNeutral, glm::vec3(0.05f), glm::vec3(0.015625f)},
    {ref::ToneOperator::KhronosNeutral, glm::vec3(0.18f), glm::vec3(0.14f)},
    {ref::ToneOperator::KhronosNeutral, glm::vec3(0.5f), glm::vec3(0.46f)},
    {ref::ToneOperator::KhronosNeutral, glm::vec3(1.0f), glm::vec3(0.869090909f)},
    {ref::ToneOperator::KhronosNeutral, glm::vec3(4.0f), glm::vec3(0.983255814f)},
    {ref::ToneOperator::KhronosNeutral, {1.0f, 0.2f, 0.05f}, {0.870743338f, 0.159473765f, 0.026110720f}},
    {ref::ToneOperator::KhronosNeutral, {0.02f, 0.5f, 3.0f}, {0.226510897f, 0.347332090f, 0.976609137f}},
};
// clang-format on

// sRGB encoding, IEC 61966-2-1:1999 (12.92 x below 0.0031308, else 1.055 x^(1/2.4) − 0.055),
// and the gamma 2.2 option, evaluated in double.
struct EncodePoint {
    ref::Encoding enc;
    float in, out;
};
const EncodePoint kEncodePoints[] = {
    {ref::Encoding::Srgb, 0.001f, 0.01292f},          // linear segment
    {ref::Encoding::Srgb, 0.0031308f, 0.040449936f},  // the breakpoint (both segments agree)
    {ref::Encoding::Srgb, 0.18f, 0.461356130f},
    {ref::Encoding::Srgb, 0.214041140f, 0.5f},  // decode(0.5)
    {ref::Encoding::Srgb, 0.5f, 0.735356983f},
    {ref::Encoding::Srgb, 1.0f, 1.0f},
    {ref::Encoding::Gamma, 0.18f, 0.458656447f},
    {ref::Encoding::Gamma, 0.5f, 0.729740053f},
};

}  // namespace

TEST_CASE("Tonemap: the CPU formulas give the published values") {
    // Float arithmetic over a few dozen operations against double-precision literals: 2e-6
    // relative is ~30 float ulps, while a 2 % change of any published constant moves these
    // values by 1e-3 or more. (This replaces Approx checks such as Hill's mid-grey
    // Approx(0.18).epsilon(0.35), which allowed 0.106 ± 0.41 and could not fail.)
    for (const auto& p : kPublished)
        for (int c = 0; c < 3; ++c) {
            CAPTURE(ref::kToneOperatorNames[int(p.op)]);
            CAPTURE(p.in[c]);
            CHECK_REL(ref::tonemap_apply(p.op, p.in)[c], p.out[c], 2e-6);
        }
    // Exactly 0 in gives exactly 0 out (Hill's fit is slightly negative at 0, clamped).
    for (auto op : {ref::ToneOperator::Reinhard, ref::ToneOperator::Exposure,
                    ref::ToneOperator::AcesNarkowicz, ref::ToneOperator::Aces})
        CHECK(ref::tonemap_apply(op, glm::vec3(0.0f)) == glm::vec3(0.0f));
    // Khronos Neutral's offset is x − 6.25x² below 0.08, so 0 stays 0.
    CHECK(ref::tonemap_apply(ref::ToneOperator::KhronosNeutral, glm::vec3(0.0f)) ==
          glm::vec3(0.0f));
    // Exposure multiplies first: 0.4 × 2.5 = 1 → Reinhard 0.5.
    const glm::vec3 exposed = ref::tonemap_pixel(ref::ToneOperator::Reinhard, ref::Encoding::Linear,
                                                 2.5f, glm::vec3(0.4f));
    CHECK_REL(exposed.x, 0.5, 2e-6);
    for (const auto& e : kEncodePoints) {
        CAPTURE(e.in);
        CHECK_REL(ref::encode(e.enc, glm::vec3(e.in)).x, e.out, 2e-6);
    }
    CHECK(ref::encode_srgb(0.0f) == 0.0f);
    CHECK_REL(ref::decode_srgb(0.5f), 0.214041140, 2e-6);
    // Round trip through the 256 8-bit codes: two float pows, a few ulps of 1.
    for (int i = 0; i <= 255; ++i) {
        const float v = float(i) / 255.0f;
        CHECK_ABS(ref::encode_srgb(ref::decode_srgb(v)), v, 1e-6);
    }
}

TEST_CASE("Tonemap: the GPU pass gives the published values") {
    // The pass writes into a float target here (linear encoding, then each encoding on its
    // own), so its output is compared with the published values unquantized. 1e-5 absolute
    // allows llvmpipe's exp/pow approximations (a few ulps); a 2 % change of a constant moves
    // these values by > 1e-3.
    test::GlErrorGuard guard;
    const int w = int(std::size(kPublished));
    std::vector<float> rgba;
    for (const auto& p : kPublished)
        rgba.insert(rgba.end(), {p.in.r, p.in.g, p.in.b, 1.0f});
    auto hdr = test::make_float_texture(w, 1, rgba);
    test::PassHarness h("Tonemap");
    h.input("hdr", hdr.view);
    const auto& out = h.output("ldr", {graph::Format::RGBA32F, w, 1, 1, 1});
    graph::FrameData frame;
    h.set("encoding", std::string("linear"));
    for (int o = 0; o < int(std::size(ref::kToneOperatorNames)); ++o) {
        h.set("operator", std::string(ref::kToneOperatorNames[o]));
        h.run(frame);
        const auto px = test::read_rgba(out);
        for (int i = 0; i < w; ++i) {
            if (int(kPublished[i].op) != o) continue;
            for (int c = 0; c < 3; ++c) {
                CAPTURE(ref::kToneOperatorNames[o]);
                CAPTURE(kPublished[i].in[c]);
                CHECK_ABS(px[std::size_t(i) * 4 + std::size_t(c)], kPublished[i].out[c], 1e-5);
            }
        }
    }

    const int we = int(std::size(kEncodePoints));
    std::vector<float> lin;
    for (const auto& e : kEncodePoints)
        lin.insert(lin.end(), {e.in, e.in, e.in, 1.0f});
    auto hdr_e = test::make_float_texture(we, 1, lin);
    test::PassHarness he("Tonemap");
    he.input("hdr", hdr_e.view);
    const auto& out_e = he.output("ldr", {graph::Format::RGBA32F, we, 1, 1, 1});
    he.set("operator", std::string("none"));
    for (int e = 0; e < int(std::size(ref::kEncodingNames)); ++e) {
        he.set("encoding", std::string(ref::kEncodingNames[e]));
        he.run(frame);
        const auto px = test::read_rgba(out_e);
        for (int i = 0; i < we; ++i) {
            if (int(kEncodePoints[i].enc) != e) continue;
            CAPTURE(ref::kEncodingNames[e]);
            CAPTURE(kEncodePoints[i].in);
            CHECK_ABS(px[std::size_t(i) * 4], kEncodePoints[i].out, 1e-5);
        }
    }

    // The shipped RGBA8 target: each published value lands on one of its two nearest 8-bit
    // codes (GL 4.5 §2.3.5.2 lets the float → UNORM conversion pick either; llvmpipe rounds
    // to nearest), i.e. within one code.
    test::PassHarness h8("Tonemap");
    h8.input("hdr", hdr.view);
    const auto& ldr = h8.output("ldr", {graph::Format::RGBA8, w, 1, 1, 1});
    h8.set("encoding", std::string("linear"));
    for (int o = 0; o < int(std::size(ref::kToneOperatorNames)); ++o) {
        h8.set("operator", std::string(ref::kToneOperatorNames[o]));
        h8.run(frame);
        const auto px = test::read_rgba(ldr);
        for (int i = 0; i < w; ++i) {
            if (int(kPublished[i].op) != o) continue;
            for (int c = 0; c < 3; ++c) {
                CAPTURE(ref::kToneOperatorNames[o]);
                CAPTURE(kPublished[i].in[c]);
                CHECK_ABS(px[std::size_t(i) * 4 + std::size_t(c)], kPublished[i].out[c],
                          1.0 / 255.0);
            }
        }
    }
}

TEST_CASE("Tonemap: NaN and Inf are counted and do not spread") {
    test::GlErrorGuard guard;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const int w = 8, h = 4;
    std::vector<float> rgba(std::size_t(w * h * 4), 0.25f);
    auto put = [&](int x, int y, glm::vec4 c) {
        for (int k = 0; k < 4; ++k)
            rgba[std::size_t((y * w + x) * 4 + k)] = c[k];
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
    const float normal =
        ref::tonemap_pixel(ref::ToneOperator::Reinhard, ref::Encoding::Srgb, 1.0f, glm::vec3(0.25f))
            .x;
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
    // The count went into the `stats` buffer output; the GPU wrote it: wait for the frame.
    glFinish();
    const auto* stats = ht.buffer_output("stats").as<passes::TonemapStats>();
    REQUIRE(stats);
    CHECK(stats->nonfinite_pixels == 3u);
}
