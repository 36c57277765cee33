// FXAA: a flat image is unchanged; a hard diagonal edge gets intermediate values along the edge
// and nowhere else (every pixel whose 4-neighbourhood is uniform is bit-exact).
#include <cstdint>

#include <doctest/doctest.h>

#include "tests/passes/pass_harness.h"
#include "tests/support/gl_fixture.h"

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

}  // namespace

TEST_CASE("FXAA: a flat image is unchanged, for every preset") {
    test::GlErrorGuard guard;
    const int w = 24, h = 16;
    std::vector<std::uint8_t> bytes;
    for (int i = 0; i < w * h; ++i)
        bytes.insert(bytes.end(), {200, 90, 30, 255});
    auto src = make_rgba8(w, h, bytes);
    const auto* type = test::PassHarness("FXAA").pass().type;
    REQUIRE(type);
    for (const auto& preset : type->find_param("preset")->choices) {
        CAPTURE(preset);
        test::PassHarness p("FXAA");
        p.input("src", src.view);
        const auto& dst = p.output("dst", {graph::Format::RGBA8, w, h, 1, 1});
        p.set("preset", preset);
        graph::FrameData frame;
        p.run(frame);
        CHECK(read_bytes(dst) == bytes);
    }
}

TEST_CASE("FXAA: a hard diagonal edge gets intermediate values along the edge only") {
    test::GlErrorGuard guard;
    const int w = 64, h = 48;
    // White above the line y = 0.4 x + 8 (through pixel centres), black below: a staircase.
    auto inside = [](int x, int y) { return float(y) + 0.5f > 0.4f * (float(x) + 0.5f) + 8.0f; };
    std::vector<std::uint8_t> bytes;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint8_t v = inside(x, y) ? 255 : 0;
            bytes.insert(bytes.end(), {v, v, v, 255});
        }
    auto src = make_rgba8(w, h, bytes);
    test::PassHarness p("FXAA");
    p.input("src", src.view);
    const auto& dst = p.output("dst", {graph::Format::RGBA8, w, h, 1, 1});
    graph::FrameData frame;
    p.run(frame);
    const auto out = read_bytes(dst);
    int edge_pixels = 0, intermediate = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = (std::size_t(y) * w + std::size_t(x)) * 4;
            const bool c = inside(x, y);
            const bool uniform =
                inside(std::max(x - 1, 0), y) == c && inside(std::min(x + 1, w - 1), y) == c &&
                inside(x, std::max(y - 1, 0)) == c && inside(x, std::min(y + 1, h - 1)) == c;
            CAPTURE(x);
            CAPTURE(y);
            if (uniform) {
                CHECK(out[i] == bytes[i]);
                continue;
            }
            ++edge_pixels;
            intermediate += out[i] > 0 && out[i] < 255;
            // Grey in, grey out (the pass blends whole colours).
            CHECK(out[i + 1] == out[i]);
        }
    REQUIRE(edge_pixels > 0);
    MESSAGE(intermediate << " of " << edge_pixels << " edge pixels blended");
    // Most pixels along the staircase are blended (the ones FXAA leaves are where the blend
    // offset rounds to the pixel itself: the middle of each step).
    CHECK(intermediate * 2 > edge_pixels);
}
