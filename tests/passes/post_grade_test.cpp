// PostGrade: identity settings are an exact copy; saturation 0 is Rec.709 luma grey; the
// vignette is radially symmetric; grain has the stated mean and deviation and changes per
// frame; chromatic aberration 0 is identity; sharpening a flat image leaves it flat; the grade
// matches its formula.
#include <cmath>
#include <cstdint>
#include <random>

#include <doctest/doctest.h>

#include "tests/passes/pass_harness.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

test::TestTexture make_rgba8(int w, int h, const std::vector<std::uint8_t>& bytes) {
    test::TestTexture t = test::make_texture({graph::Format::RGBA8, w, h, 1, 1}, "test/rgba8");
    glTextureSubImage2D(t.texture.id(), 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    return t;
}

std::vector<std::uint8_t> read_bytes(const graph::TextureView& v) {
    std::vector<std::uint8_t> px(std::size_t(v.desc.width) * std::size_t(v.desc.height) * 4);
    glGetTextureImage(v.texture, 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(px.size()), px.data());
    return px;
}

std::vector<std::uint8_t> random_bytes(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<std::uint8_t> b(std::size_t(w) * std::size_t(h) * 4);
    for (auto& x : b)
        x = std::uint8_t(rng() & 0xffu);
    return b;
}

std::vector<float> flat(int w, int h, glm::vec3 c) {
    std::vector<float> v;
    for (int i = 0; i < w * h; ++i)
        v.insert(v.end(), {c.r, c.g, c.b, 1.0f});
    return v;
}

float at(const std::vector<float>& px, int w, int x, int y, int c) {
    return px[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4 + std::size_t(c)];
}

}  // namespace

TEST_CASE("PostGrade: identity settings (and chromatic aberration 0) are a bit-exact copy") {
    test::GlErrorGuard guard;
    const int w = 37, h = 23;
    const auto bytes = random_bytes(w, h, 19);
    auto src = make_rgba8(w, h, bytes);
    test::PassHarness p("PostGrade");
    p.input("src", src.view);
    const auto& dst = p.output("dst", {graph::Format::RGBA8, w, h, 1, 1});
    graph::FrameData frame;
    p.run(frame);
    CHECK(read_bytes(dst) == bytes);
    // Every param written at its identity value explicitly, vignette shape params moved (they
    // mean nothing while vignette is 0): still a copy.
    p.set("chromatic_aberration", 0.0f);
    p.set("saturation", 1.0f);
    p.set("gamma", glm::vec3(1.0f));
    p.set("vignette_radius", 0.1f);
    p.set("vignette_softness", 1.5f);
    frame.frame_index = 7;
    p.run(frame);
    CHECK(read_bytes(dst) == bytes);
}

TEST_CASE("PostGrade: saturation 0 gives grey with Rec.709 luma") {
    test::GlErrorGuard guard;
    const int w = 16, h = 4;
    const auto bytes = random_bytes(w, h, 5);
    auto src = make_rgba8(w, h, bytes);
    test::PassHarness p("PostGrade");
    p.input("src", src.view);
    const auto& dst = p.output("dst", {graph::Format::RGBA32F, w, h, 1, 1});
    p.set("saturation", 0.0f);
    graph::FrameData frame;
    p.run(frame);
    const auto px = test::read_rgba(dst);
    for (int i = 0; i < w * h; ++i) {
        const double r = bytes[std::size_t(i) * 4] / 255.0,
                     g = bytes[std::size_t(i) * 4 + 1] / 255.0,
                     b = bytes[std::size_t(i) * 4 + 2] / 255.0;
        const double luma = 0.2126 * r + 0.7152 * g + 0.0722 * b;
        for (int c = 0; c < 3; ++c)
            CHECK_ABS(px[std::size_t(i) * 4 + std::size_t(c)], luma, 1e-6);
        // Alpha passes through.
        CHECK_ABS(px[std::size_t(i) * 4 + 3], bytes[std::size_t(i) * 4 + 3] / 255.0, 1e-6);
    }
}

TEST_CASE("PostGrade: brightness, contrast, saturation and lift-gamma-gain follow their formulas") {
    test::GlErrorGuard guard;
    const int w = 32, h = 2;
    const auto bytes = random_bytes(w, h, 11);
    auto src = make_rgba8(w, h, bytes);
    test::PassHarness p("PostGrade");
    p.input("src", src.view);
    const auto& dst = p.output("dst", {graph::Format::RGBA32F, w, h, 1, 1});
    const float brightness = 0.05f, contrast = 1.3f, saturation = 1.4f;
    const glm::vec3 lift(0.1f, 0.0f, -0.05f), gamma(1.0f, 1.3f, 0.8f), gain(0.9f, 1.0f, 1.1f);
    p.set("brightness", brightness);
    p.set("contrast", contrast);
    p.set("saturation", saturation);
    p.set("lift", lift);
    p.set("gamma", gamma);
    p.set("gain", gain);
    graph::FrameData frame;
    p.run(frame);
    const auto px = test::read_rgba(dst);
    for (int i = 0; i < w * h; ++i) {
        glm::dvec3 c(bytes[std::size_t(i) * 4] / 255.0, bytes[std::size_t(i) * 4 + 1] / 255.0,
                     bytes[std::size_t(i) * 4 + 2] / 255.0);
        c = (c + double(brightness) - 0.5) * double(contrast) + 0.5;
        const double luma = glm::dot(c, glm::dvec3(0.2126, 0.7152, 0.0722));
        c = glm::dvec3(luma) + (c - glm::dvec3(luma)) * double(saturation);
        c = glm::clamp(c, 0.0, 1.0);
        for (int k = 0; k < 3; ++k) {
            double v = double(gain[k]) * (c[k] + double(lift[k]) * (1.0 - c[k]));
            v = std::pow(std::max(v, 0.0), 1.0 / double(gamma[k]));
            v = std::clamp(v, 0.0, 1.0);
            CAPTURE(i);
            CAPTURE(k);
            // float arithmetic and the GPU's pow (a few ulps of its log2/exp2).
            CHECK_ABS(px[std::size_t(i) * 4 + std::size_t(k)], v, 2e-5);
        }
    }
}

TEST_CASE("PostGrade: the vignette is radially symmetric and darkens outwards") {
    test::GlErrorGuard guard;
    const int w = 64, h = 40;
    auto src = test::make_float_texture(w, h, flat(w, h, glm::vec3(1.0f)), graph::Format::RGBA16F);
    test::PassHarness p("PostGrade");
    p.input("src", src.view);
    const auto& dst = p.output("dst", {graph::Format::RGBA32F, w, h, 1, 1});
    p.set("vignette", 0.8f);
    p.set("vignette_radius", 0.2f);
    p.set("vignette_softness", 0.8f);
    graph::FrameData frame;
    p.run(frame);
    const auto px = test::read_rgba(dst);
    // Pixel centres at offsets (±(i + 0.5), ±(j + 0.5)) from the image centre: the four mirror
    // images, and the transposed offset where it fits, are at the same radius.
    for (int j = 0; j < h / 2; ++j)
        for (int i = 0; i < w / 2; ++i) {
            const int x = w / 2 + i, y = h / 2 + j;
            const float v = at(px, w, x, y, 0);
            CAPTURE(i);
            CAPTURE(j);
            CHECK_ABS(at(px, w, w - 1 - x, y, 0), v, 1e-6);
            CHECK_ABS(at(px, w, x, h - 1 - y, 0), v, 1e-6);
            CHECK_ABS(at(px, w, w - 1 - x, h - 1 - y, 0), v, 1e-6);
            if (j < w / 2 && i < h / 2) CHECK_ABS(at(px, w, w / 2 + j, h / 2 + i, 0), v, 1e-6);
            // Grey: the vignette scales all channels alike.
            CHECK(at(px, w, x, y, 1) == v);
            // Darker (or equal) outwards along the row, and the falloff reaches 1 - 0.8 only
            // at the corner's radius (> 0.2 + 0.8 of the half-diagonal is not reached).
            if (i + 1 < w / 2) CHECK(at(px, w, x + 1, y, 0) <= v);
            CHECK(v >= 0.2f - 1e-6f);
        }
    CHECK(at(px, w, w / 2, h / 2, 0) == 1.0f);  // inside the radius: untouched
    CHECK(at(px, w, w - 1, h - 1, 0) < 0.3f);   // the corner: nearly the full 0.8
}

TEST_CASE("PostGrade: grain has mean 0 and the stated deviation, and changes per frame") {
    test::GlErrorGuard guard;
    const int w = 256, h = 256;
    auto src = test::make_float_texture(w, h, flat(w, h, glm::vec3(0.5f)), graph::Format::RGBA16F);
    test::PassHarness p("PostGrade");
    p.input("src", src.view);
    const auto& dst = p.output("dst", {graph::Format::RGBA32F, w, h, 1, 1});
    const double sigma = 0.05;
    p.set("grain", float(sigma));
    graph::FrameData frame;
    frame.frame_index = 1;
    p.run(frame);
    const auto a = test::read_rgba(dst);
    double sum = 0, sum2 = 0;
    const double n = double(w) * h;
    for (int i = 0; i < w * h; ++i) {
        const double v = a[std::size_t(i) * 4] - 0.5;
        sum += v;
        sum2 += v * v;
        // Monochrome: the same offset in every channel.
        CHECK(a[std::size_t(i) * 4 + 1] == a[std::size_t(i) * 4]);
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    // Standard error of the mean: sigma / sqrt(n) = 2e-4; 5 of them. Of the deviation:
    // sigma / sqrt(2n) relative (0.3 %) for a normal, ~0.25 % for a uniform; 2 % allowed.
    CHECK_ABS(mean, 0.0, 5.0 * sigma / std::sqrt(n));
    CHECK_REL(sd, sigma, 0.02);
    // The same frame again: the same grain. The next frame: different in nearly every pixel.
    p.run(frame);
    CHECK(test::read_rgba(dst) == a);
    frame.frame_index = 2;
    p.run(frame);
    const auto b = test::read_rgba(dst);
    int same = 0;
    double corr = 0;
    for (int i = 0; i < w * h; ++i) {
        same += a[std::size_t(i) * 4] == b[std::size_t(i) * 4];
        corr += (a[std::size_t(i) * 4] - 0.5) * (b[std::size_t(i) * 4] - 0.5);
    }
    CHECK(same < w * h / 100);
    // Uncorrelated frames: the correlation coefficient's standard error is 1/sqrt(n) = 0.004.
    CHECK_ABS(corr / n / (sigma * sigma), 0.0, 0.02);
}

TEST_CASE("PostGrade: sharpening a flat image leaves it flat; an edge gets steeper") {
    test::GlErrorGuard guard;
    const int w = 16, h = 8;
    auto src = test::make_float_texture(w, h, flat(w, h, glm::vec3(0.3f, 0.6f, 0.1f)),
                                        graph::Format::RGBA16F);
    test::PassHarness p("PostGrade");
    p.input("src", src.view);
    const auto& dst = p.output("dst", {graph::Format::RGBA32F, w, h, 1, 1});
    p.set("sharpen", 2.0f);
    graph::FrameData frame;
    p.run(frame);
    const auto in = test::read_rgba(src.view);
    CHECK(test::read_rgba(dst) == in);

    // A vertical step 0.25 | 0.75: the sides of the edge overshoot away from each other.
    std::vector<float> step;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float v = x < w / 2 ? 0.25f : 0.75f;
            step.insert(step.end(), {v, v, v, 1.0f});
        }
    auto edge = test::make_float_texture(w, h, step, graph::Format::RGBA16F);
    test::PassHarness q("PostGrade");
    q.input("src", edge.view);
    const auto& out = q.output("dst", {graph::Format::RGBA32F, w, h, 1, 1});
    q.set("sharpen", 1.0f);
    q.run(frame);
    const auto px = test::read_rgba(out);
    CHECK_ABS(at(px, w, w / 2 - 1, 4, 0), 0.25 - 0.5 * 0.25, 1e-6);  // 0.25 + (0.25 - 0.75) / 4
    CHECK_ABS(at(px, w, w / 2, 4, 0), 0.75 + 0.5 * 0.25, 1e-6);
    CHECK_ABS(at(px, w, 2, 4, 0), 0.25, 1e-6);  // away from the edge: unchanged
}

TEST_CASE("PostGrade: chromatic aberration moves red and blue, never green") {
    test::GlErrorGuard guard;
    const int w = 48, h = 32;
    const auto bytes = random_bytes(w, h, 3);
    auto src = make_rgba8(w, h, bytes);
    test::PassHarness p("PostGrade");
    p.input("src", src.view);
    const auto& dst = p.output("dst", {graph::Format::RGBA8, w, h, 1, 1});
    p.set("chromatic_aberration", 0.05f);
    graph::FrameData frame;
    p.run(frame);
    const auto out = read_bytes(dst);
    int red_moved = 0;
    for (std::size_t i = 0; i < out.size(); i += 4) {
        CHECK(out[i + 1] == bytes[i + 1]);
        CHECK(out[i + 3] == bytes[i + 3]);
        red_moved += out[i] != bytes[i];
    }
    CHECK(red_moved > w * h / 2);
}
