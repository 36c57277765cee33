// Bloom: with threshold 0 it is an energy-conserving blur (a bright spot's sum is kept and it
// spreads radially symmetrically: mirror and transpose symmetric to the chain's half precision);
// below the threshold nothing changes (bit-exact), intensity 0 is a bit-exact copy; above it the
// glow reaches past the spot and the image keeps its energy up to the threshold's nonlinearity.
#include <cmath>

#include <doctest/doctest.h>

#include "tests/passes/pass_harness.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

// A black w × w image with a 2 × 2 block of `value` around the point (w/2, w/2), which is a texel
// corner of every level of the half-size chain: the setup is symmetric at every level.
std::vector<float> spot_image(int w, float value) {
    std::vector<float> v(std::size_t(w) * std::size_t(w) * 4, 0.0f);
    for (int y = w / 2 - 1; y <= w / 2; ++y)
        for (int x = w / 2 - 1; x <= w / 2; ++x)
            for (int c = 0; c < 3; ++c)
                v[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4 + std::size_t(c)] = value;
    for (std::size_t i = 3; i < v.size(); i += 4)
        v[i] = 1.0f;
    return v;
}

struct Bloomed {
    std::vector<float> in, out;
};

Bloomed bloom(int w, int h, const std::vector<float>& image, float threshold, float intensity,
              int levels) {
    auto src = test::make_float_texture(w, h, image, graph::Format::RGBA32F);
    test::PassHarness p("Bloom");
    p.set("threshold", threshold);
    p.set("intensity", intensity);
    p.set("levels", levels);
    p.input("hdr", src.view);
    const auto& dst = p.output("dst", {graph::Format::RGBA32F, w, h, 1, 1});
    graph::FrameData frame;
    p.run(frame);
    return {image, test::read_rgba(dst)};
}

double channel_sum(const std::vector<float>& px, int c) {
    double s = 0.0;
    for (std::size_t i = std::size_t(c); i < px.size(); i += 4)
        s += px[i];
    return s;
}

float red_at(const std::vector<float>& px, int w, int x, int y) {
    return px[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
}

}  // namespace

TEST_CASE("Bloom with threshold 0: a bright spot's energy is kept and it spreads symmetrically") {
    test::GlErrorGuard guard;
    const int w = 256;
    const auto r = bloom(w, w, spot_image(w, 100.0f), 0.0f, 1.0f, 4);
    // intensity 1, threshold 0: the output is the blur alone. Its sum is the spot's (400 per
    // channel) to 0.5 %: the filters are normalized and the glow stays clear of the borders.
    for (int c = 0; c < 3; ++c)
        CHECK(channel_sum(r.out, c) == doctest::Approx(400.0).epsilon(0.005));
    // Spread: the spot's own texels lose most of their light, pixels 10 and 30 away get some.
    CHECK(red_at(r.out, w, w / 2, w / 2) < 20.0f);
    CHECK(red_at(r.out, w, w / 2 + 10, w / 2) > 0.01f);
    CHECK(red_at(r.out, w, w / 2 + 30, w / 2) > 0.0005f);
    // Symmetric about (w/2, w/2): mirrored in x, in y, and transposed. Tolerance: relative
    // 4e-3 (two RGBA16F roundings of the chain, ~1e-3 each, accumulated over the levels) plus
    // 1e-6 absolute where the glow is nearly 0.
    int checked = 0;
    for (int y = w / 2 - 40; y < w / 2 + 40; y += 3)
        for (int x = w / 2 - 40; x < w / 2 + 40; x += 3) {
            const float v = red_at(r.out, w, x, y);
            const float tol = 4e-3f * v + 1e-6f;
            CHECK(std::abs(red_at(r.out, w, w - 1 - x, y) - v) <= tol);
            CHECK(std::abs(red_at(r.out, w, x, w - 1 - y) - v) <= tol);
            CHECK(std::abs(red_at(r.out, w, y, x) - v) <= tol);
            ++checked;
        }
    CHECK(checked > 600);
    // The glow falls off monotonically along a row from the spot.
    for (int d = 1; d < 60; ++d)
        CHECK(red_at(r.out, w, w / 2 + d, w / 2) <= red_at(r.out, w, w / 2 + d - 1, w / 2));
}

TEST_CASE("Bloom: below the threshold, and at intensity 0, the image is copied bit-exactly") {
    test::GlErrorGuard guard;
    const int w = 64, h = 40;
    std::vector<float> image(std::size_t(w) * h * 4);
    for (std::size_t i = 0; i < image.size(); ++i)
        image[i] = (i % 4 == 3) ? 1.0f : float((i * 37) % 101) / 200.0f;  // < 0.5
    const auto below =
        bloom(w, h, image, 1.0f, 1.0f, 6);  // the knee starts at 0.5: nothing scatters
    CHECK(below.out == image);
    auto bright = image;
    for (std::size_t i = 0; i < bright.size(); i += 4)
        bright[i] *= 40.0f;
    const auto off = bloom(w, h, bright, 1.0f, 0.0f, 6);
    CHECK(off.out == bright);
}

TEST_CASE(
    "Bloom above a threshold: the glow reaches past the spot and the image keeps its energy") {
    test::GlErrorGuard guard;
    const int w = 256;
    auto image = spot_image(w, 50.0f);
    // A dim floor under the threshold everywhere: it must come through untouched.
    for (std::size_t i = 0; i < image.size(); i += 4)
        if (image[i] == 0.0f) image[i] = image[i + 1] = image[i + 2] = 0.2f;
    const auto r = bloom(w, w, image, 1.0f, 0.3f, 5);
    CHECK(red_at(r.out, w, w / 2 + 8, w / 2) > 0.2f + 1e-3f);  // glow on the floor
    CHECK(red_at(r.out, w, 5, 5) ==
          doctest::Approx(0.2f).epsilon(1e-4));     // far corner: the floor only
    CHECK(red_at(r.out, w, w / 2, w / 2) < 50.0f);  // the spot gave light away
    // Energy: 30 % of the scattered light moved, none created; the threshold is applied to
    // bilinear taps in the chain and to texels here, so the sum is kept to 1 %.
    CHECK(channel_sum(r.out, 0) == doctest::Approx(channel_sum(image, 0)).epsilon(0.01));
}
