#include "core/raytrace/occlusion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace facet::rt {
namespace {

// Van der Corput radical inverse in base 2 (the Hammersley set's second coordinate).
float radical_inverse(std::uint32_t bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return float(bits) * 2.3283064365386963e-10f;
}

std::uint32_t hash(std::uint32_t x) {  // lowbias32 (Chris Wellons)
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

// An orthonormal basis about unit n (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
void basis(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
    const float s = std::copysign(1.0f, n.z);
    const float a = -1.0f / (s + n.z);
    const float c = n.x * n.y * a;
    t = glm::vec3(1.0f + s * n.x * n.x * a, s * c, -s * n.x);
    b = glm::vec3(c, s + n.y * n.y * a, -n.y);
}

}  // namespace

std::size_t ambient_occlusion(const RayScene& scene, std::span<const glm::vec4> positions,
                              std::span<const glm::vec4> normals, float radius, float offset,
                              int samples, std::span<float> out, OcclusionScratch& scratch,
                              int threads) {
    const std::size_t n = positions.size();
    if (normals.size() < n || out.size() < n)
        throw std::invalid_argument("ambient_occlusion: spans of different sizes");
    samples = std::max(samples, 1);
    // Rays go in chunks of whole samples, so a large image does not hold all its rays at once.
    const std::size_t per_chunk =
        std::max<std::size_t>(1, (std::size_t(1) << 18) / std::size_t(samples));
    std::size_t traced = 0;
    std::vector<std::uint32_t> owner;  // sample of each ray in the chunk
    for (std::size_t begin = 0; begin < n; begin += per_chunk) {
        const std::size_t end = std::min(n, begin + per_chunk);
        scratch.rays.clear();
        owner.clear();
        for (std::size_t i = begin; i < end; ++i) {
            const glm::vec4& p = positions[i];
            out[i] = 1.0f;
            const glm::vec3 nrm(normals[i]);
            if (!(p.w > 0.5f) || !(glm::dot(nrm, nrm) > 1e-12f)) continue;
            const glm::vec3 N = glm::normalize(nrm);
            glm::vec3 T, B;
            basis(N, T, B);
            const glm::vec3 origin = glm::vec3(p) + N * offset;
            const std::uint32_t h = hash(std::uint32_t(i));
            const float rot = float(h) * 2.3283064365386963e-10f;  // Cranley-Patterson shift
            const float rot2 = float(hash(h)) * 2.3283064365386963e-10f;
            for (int k = 0; k < samples; ++k) {
                float u = (float(k) + 0.5f) / float(samples) + rot;
                float v = radical_inverse(std::uint32_t(k)) + rot2;
                u -= std::floor(u);
                v -= std::floor(v);
                // Malley: a uniform point on the unit disk, lifted: cosine-distributed.
                const float r = std::sqrt(u), phi = 6.2831853f * v;
                const float x = r * std::cos(phi), y = r * std::sin(phi);
                const float z = std::sqrt(std::max(0.0f, 1.0f - u));
                Ray ray;
                ray.origin = origin;
                ray.direction = T * x + B * y + N * z;
                ray.tnear = 0.0f;
                ray.tfar = radius;
                scratch.rays.push_back(ray);
                owner.push_back(std::uint32_t(i));
            }
        }
        scratch.blocked.resize(scratch.rays.size());
        scene.occluded(scratch.rays, scratch.blocked, threads);
        std::vector<int> open(end - begin, 0);
        std::vector<int> count(end - begin, 0);
        for (std::size_t k = 0; k < owner.size(); ++k) {
            ++count[owner[k] - begin];
            open[owner[k] - begin] += scratch.blocked[k] ? 0 : 1;
        }
        for (std::size_t i = begin; i < end; ++i)
            if (count[i - begin] > 0) out[i] = float(open[i - begin]) / float(count[i - begin]);
        traced += scratch.rays.size();
    }
    return traced;
}

}  // namespace facet::rt
