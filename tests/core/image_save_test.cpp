// Saving images: PNG (8 and 16 bit) read back with stb, EXR round trips exactly through
// tinyexr (values above 1 and below 0 included), vertical flips.
#include <cmath>
#include <limits>

#include <doctest/doctest.h>
#include <stb_image.h>

#include "core/image/image.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {
Image float_image(int w, int h, int c) {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = c;
    img.is_float = true;
    img.f32.resize(std::size_t(w * h * c));
    for (std::size_t i = 0; i < img.f32.size(); ++i)
        img.f32[i] = float(i) * 0.37f - 3.0f;
    return img;
}
}  // namespace

TEST_CASE("EXR round trip is exact for 1 to 4 channels") {
    const fs::path dir = test::temp_dir("image-exr");
    for (int c = 1; c <= 4; ++c) {
        Image img = float_image(5, 3, c);
        img.f32[0] = 1.0e6f;
        img.f32[1 % img.f32.size()] = -0.0f;
        std::string name = "c";
        name += std::to_string(c);
        name += ".exr";
        const fs::path p = dir / name;
        save_exr(p, img);
        const Image back = load_exr(p);
        CHECK(back.width == 5);
        CHECK(back.height == 3);
        CHECK(back.channels == c);
        REQUIRE(back.f32.size() == img.f32.size());
        for (std::size_t i = 0; i < img.f32.size(); ++i)
            REQUIRE(back.f32[i] == img.f32[i]);
    }
}

TEST_CASE("save_exr from 8-bit data stores k/255") {
    const fs::path p = test::temp_dir("image-exr8") / "u8.exr";
    Image img;
    img.width = 2;
    img.height = 1;
    img.channels = 4;
    img.u8 = {0, 51, 255, 128, 1, 2, 3, 4};
    save_exr(p, img);
    const Image back = load_exr(p);
    REQUIRE(back.channels == 4);
    CHECK(back.f32[1] == 51.0f / 255.0f);
    CHECK(back.f32[7] == 4.0f / 255.0f);
}

TEST_CASE("save_png writes 8-bit data exactly and quantizes floats with clamping") {
    const fs::path dir = test::temp_dir("image-png");
    Image img;
    img.width = 3;
    img.height = 2;
    img.channels = 3;
    for (int i = 0; i < 18; ++i)
        img.u8.push_back(std::uint8_t(i * 14));
    save_png(dir / "u8.png", img);
    int w, h, n;
    unsigned char* data = stbi_load((dir / "u8.png").string().c_str(), &w, &h, &n, 0);
    REQUIRE(data);
    CHECK(w == 3);
    CHECK(h == 2);
    CHECK(n == 3);
    for (int i = 0; i < 18; ++i)
        CHECK(data[i] == img.u8[std::size_t(i)]);
    stbi_image_free(data);

    Image f;
    f.width = 4;
    f.height = 1;
    f.channels = 1;
    f.is_float = true;
    f.f32 = {-1.0f, 0.2f, 2.0f, std::numeric_limits<float>::quiet_NaN()};
    save_png(dir / "f.png", f);
    data = stbi_load((dir / "f.png").string().c_str(), &w, &h, &n, 0);
    REQUIRE(data);
    CHECK(n == 1);
    CHECK(data[0] == 0);
    CHECK(data[1] == 51);
    CHECK(data[2] == 255);
    CHECK(data[3] == 0);
    stbi_image_free(data);
}

TEST_CASE("save_png16 writes a 16-bit grayscale PNG that stb reads back exactly") {
    const fs::path p = test::temp_dir("image-png16") / "g.png";
    const int w = 300, h = 250;  // > 64 KiB of pixel data: several stored deflate blocks
    std::vector<std::uint16_t> gray(std::size_t(w * h));
    for (std::size_t i = 0; i < gray.size(); ++i)
        gray[i] = std::uint16_t((i * 2654435761u) >> 16);
    save_png16(p, w, h, gray);
    int rw, rh, n;
    stbi_us* data = stbi_load_16(p.string().c_str(), &rw, &rh, &n, 0);
    REQUIRE(data);
    CHECK(stbi_is_16_bit(p.string().c_str()));
    CHECK(rw == w);
    CHECK(rh == h);
    CHECK(n == 1);
    bool same = true;
    for (std::size_t i = 0; i < gray.size(); ++i)
        same = same && data[i] == gray[i];
    CHECK(same);
    stbi_image_free(data);
    CHECK_THROWS_AS(save_png16(p, 2, 2, std::span<const std::uint16_t>(gray.data(), 3)),
                    ImageError);
}

TEST_CASE("save errors are ImageErrors naming the file") {
    Image img;
    img.width = 1;
    img.height = 1;
    img.channels = 4;
    img.u8 = {1, 2, 3, 4};
    CHECK_THROWS_WITH_AS(save_png("/nonexistent-dir/x.png", img),
                         doctest::Contains("/nonexistent-dir/x.png"), ImageError);
    CHECK_THROWS_AS(save_exr("/nonexistent-dir/x.exr", img), ImageError);
    CHECK_THROWS_AS(load_exr("/nonexistent-dir/x.exr"), ImageError);
    img.u8.pop_back();
    CHECK_THROWS_AS(save_png(test::temp_dir("image-bad") / "x.png", img), ImageError);
}

TEST_CASE("flip_vertical swaps rows, for 8-bit and float images") {
    Image f = float_image(2, 3, 1);
    const std::vector<float> before = f.f32;
    flip_vertical(f);
    CHECK(f.f32[0] == before[4]);
    CHECK(f.f32[2] == before[2]);
    CHECK(f.f32[5] == before[1]);
    Image u;
    u.width = 1;
    u.height = 2;
    u.channels = 2;
    u.u8 = {1, 2, 3, 4};
    flip_vertical(u);
    CHECK(u.u8 == std::vector<std::uint8_t>{3, 4, 1, 2});
}
