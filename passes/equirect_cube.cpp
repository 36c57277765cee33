#include "passes/equirect_cube.h"

#include <algorithm>
#include <cmath>

namespace facet::passes {
namespace {

constexpr float kPi = 3.14159265358979323846f;

}  // namespace

glm::vec3 cube_texel_direction(int face, int x, int y, int n) {
    const float sc = (float(x) + 0.5f) / float(n) * 2.0f - 1.0f;
    const float tc = (float(y) + 0.5f) / float(n) * 2.0f - 1.0f;
    glm::vec3 d;
    switch (face) {
    case 0:
        d = {1.0f, -tc, -sc};
        break;
    case 1:
        d = {-1.0f, -tc, sc};
        break;
    case 2:
        d = {sc, 1.0f, tc};
        break;
    case 3:
        d = {sc, -1.0f, -tc};
        break;
    case 4:
        d = {sc, -tc, 1.0f};
        break;
    default:
        d = {-sc, -tc, -1.0f};
        break;
    }
    return glm::normalize(d);
}

float equirect_lod(int equirect_width, int face_size) {
    return std::max(0.0f, std::log2(float(equirect_width) / (4.0f * float(face_size))));
}

EquirectSampler::EquirectSampler(const Image& image, float lod) : lod_(std::max(lod, 0.0f)) {
    Level base;
    base.width = image.width;
    base.height = image.height;
    base.texels.resize(image.pixel_count());
    const int c = std::max(image.channels, 1);
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
        const float* p = &image.f32[i * std::size_t(c)];
        base.texels[i] = glm::vec3(p[0], c > 1 ? p[1] : p[0], c > 2 ? p[2] : p[0]);
    }
    levels_.push_back(std::move(base));
    // The levels trilinear filtering at `lod` reads, each the 2×2 box average of the one above
    // (an odd edge repeats its last texel), as glGenerateMipmap makes them.
    const int needed = int(std::ceil(lod_));
    while (int(levels_.size()) <= needed) {
        const Level& up = levels_.back();
        if (up.width == 1 && up.height == 1) break;
        Level down;
        down.width = std::max(1, up.width / 2);
        down.height = std::max(1, up.height / 2);
        down.texels.resize(std::size_t(down.width) * std::size_t(down.height));
        for (int y = 0; y < down.height; ++y)
            for (int x = 0; x < down.width; ++x) {
                glm::vec3 sum(0.0f);
                for (int dy = 0; dy < 2; ++dy)
                    for (int dx = 0; dx < 2; ++dx) {
                        const int sx = std::min(2 * x + dx, up.width - 1);
                        const int sy = std::min(2 * y + dy, up.height - 1);
                        sum += up.texels[std::size_t(sy) * std::size_t(up.width) + std::size_t(sx)];
                    }
                down.texels[std::size_t(y) * std::size_t(down.width) + std::size_t(x)] =
                    sum * 0.25f;
            }
        levels_.push_back(std::move(down));
    }
}

glm::vec3 EquirectSampler::bilinear(const Level& level, float u, float v) const {
    // Texel centres at (i + 0.5) / width; u repeats (longitude), v clamps to the edge rows.
    const float x = u * float(level.width) - 0.5f;
    const float y = v * float(level.height) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float ax = x - fx, ay = y - fy;
    auto texel = [&](int i, int j) {
        i = ((i % level.width) + level.width) % level.width;
        j = std::clamp(j, 0, level.height - 1);
        return level.texels[std::size_t(j) * std::size_t(level.width) + std::size_t(i)];
    };
    const int i0 = int(fx), j0 = int(fy);
    const glm::vec3 top = glm::mix(texel(i0, j0), texel(i0 + 1, j0), ax);
    const glm::vec3 bottom = glm::mix(texel(i0, j0 + 1), texel(i0 + 1, j0 + 1), ax);
    return glm::mix(top, bottom, ay);
}

glm::vec3 EquirectSampler::sample(const glm::vec3& d) const {
    const float u = std::atan2(d.x, -d.z) / (2.0f * kPi) + 0.5f;
    const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi;
    const int last = int(levels_.size()) - 1;
    const float lod = std::min(lod_, float(last));
    const int l0 = int(std::floor(lod));
    const int l1 = std::min(l0 + 1, last);
    const glm::vec3 a = bilinear(levels_[std::size_t(l0)], u, v);
    if (l1 == l0 || lod == float(l0)) return a;
    return glm::mix(a, bilinear(levels_[std::size_t(l1)], u, v), lod - float(l0));
}

std::vector<float> equirect_face(const EquirectSampler& sampler, int face, int n, float intensity) {
    std::vector<float> out(std::size_t(n) * std::size_t(n) * 4);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const glm::vec3 c = sampler.sample(cube_texel_direction(face, x, y, n)) * intensity;
            float* o = &out[(std::size_t(y) * std::size_t(n) + std::size_t(x)) * 4];
            o[0] = c.r;
            o[1] = c.g;
            o[2] = c.b;
            o[3] = 1.0f;
        }
    return out;
}

}  // namespace facet::passes
