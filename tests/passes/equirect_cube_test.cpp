// EnvironmentCubemap's CPU resampling of an equirectangular .hdr into cube faces
// (passes/equirect_cube.h): GL's face orientation, the longitude/latitude mapping, bilinear
// filtering with u wrapping and v clamped, and the box-filtered level a small face reads.
#include <doctest/doctest.h>

#include "passes/equirect_cube.h"

using namespace facet;
using namespace facet::passes;

namespace {

// A w × h RGBA float image whose texel (i, j) holds ((i + 0.5) / w, (j + 0.5) / h, c, 1): bilinear
// filtering reproduces u and v exactly between texel centres (a linear function).
Image uv_image(int w, int h, float c = 0.0f) {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = 4;
    img.is_float = true;
    img.f32.resize(std::size_t(w) * std::size_t(h) * 4);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            float* p = &img.f32[(std::size_t(j) * std::size_t(w) + std::size_t(i)) * 4];
            p[0] = (float(i) + 0.5f) / float(w);
            p[1] = (float(j) + 0.5f) / float(h);
            p[2] = c;
            p[3] = 1.0f;
        }
    return img;
}

}  // namespace

TEST_CASE("cube texel directions follow GL's face table") {
    // Face centres (an even face: the four centre texels average to the axis).
    const int n = 2;
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int face = 0; face < 6; ++face) {
        CAPTURE(face);
        glm::vec3 sum(0.0f);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                sum += cube_texel_direction(face, x, y, n);
        const glm::vec3 mean = glm::normalize(sum);
        CHECK(glm::dot(mean, axes[face]) == doctest::Approx(1.0f).epsilon(1e-6));
    }
    // +X, texel (0, 0): s = t = -1/2 → (1, -t, -s) = (1, 0.5, 0.5) (GL 4.5 table 8.19).
    const glm::vec3 d = cube_texel_direction(0, 0, 0, 2);
    CHECK(d.x == doctest::Approx(1.0f / std::sqrt(1.5f)));
    CHECK(d.y == doctest::Approx(0.5f / std::sqrt(1.5f)));
    CHECK(d.z == doctest::Approx(0.5f / std::sqrt(1.5f)));
}

TEST_CASE("equirect lookups: u is the longitude from -Z, v is 0 at +Y") {
    const EquirectSampler s(uv_image(64, 32), 0.0f);
    // Bilinear of the (u, v) ramp gives u and v back away from the seam and the poles: within
    // float rounding (absolute 1e-5).
    struct Case {
        glm::vec3 d;
        float u, v;
    };
    const Case cases[] = {{{0, 0, -1}, 0.5f, 0.5f},
                          {{1, 0, 0}, 0.75f, 0.5f},
                          {{-1, 0, 0}, 0.25f, 0.5f},
                          {glm::normalize(glm::vec3(0, 1, -1)), 0.5f, 0.25f},
                          {glm::normalize(glm::vec3(0, -1, -1)), 0.5f, 0.75f}};
    for (const Case& c : cases) {
        CAPTURE(c.d.x);
        CAPTURE(c.d.y);
        CAPTURE(c.d.z);
        const glm::vec3 r = s.sample(c.d);
        CHECK(r.r == doctest::Approx(c.u).epsilon(1e-5));
        CHECK(r.g == doctest::Approx(c.v).epsilon(1e-5));
    }
    // Across the seam (+Z: u = 1 ≡ 0) the last and the first column are blended half and half:
    // (63.5/64 + 0.5/64) / 2 = 0.5.
    CHECK(s.sample({0, 0, 1}).r == doctest::Approx(0.5f).epsilon(1e-5));
    // At the pole rows v clamps to the edge texels' centre (0.5 / 32).
    CHECK(s.sample({0, 1, 0}).g == doctest::Approx(0.5f / 32.0f).epsilon(1e-5));
}

TEST_CASE("equirect lookups: a face smaller than the image reads the box-filtered level") {
    // A column checkerboard of 0 and 1: level 1 (2×2 box) is 0.5 everywhere, level 0 is not.
    Image img = uv_image(64, 32);
    for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width; ++i)
            img.f32[(std::size_t(j) * 64 + std::size_t(i)) * 4] = float(i % 2);
    CHECK(equirect_lod(64, 8) == doctest::Approx(1.0f));  // 64 / (4 · 8) = 2: one level down
    CHECK(equirect_lod(64, 32) == 0.0f);                  // never below the image
    const EquirectSampler one(img, 1.0f);
    const EquirectSampler half(img, 0.5f);
    const EquirectSampler zero(img, 0.0f);
    const glm::vec3 d = cube_texel_direction(4, 1, 1, 4);
    CHECK(one.sample(d).r == doctest::Approx(0.5f).epsilon(1e-6));
    // Trilinear: halfway between level 0 and level 1.
    CHECK(half.sample(d).r == doctest::Approx(0.5f * zero.sample(d).r + 0.25f).epsilon(1e-6));
    // A face holds the sampled radiance × intensity, alpha 1.
    const std::vector<float> face = equirect_face(one, 4, 4, 2.0f);
    REQUIRE(face.size() == 4u * 4u * 4u);
    CHECK(face[(1 * 4 + 1) * 4 + 0] == doctest::Approx(1.0f).epsilon(1e-6));
    CHECK(face[(1 * 4 + 1) * 4 + 3] == 1.0f);
}
