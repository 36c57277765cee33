#include "core/raytrace/visibility.h"

#include <cmath>
#include <stdexcept>

namespace facet::rt {

std::size_t directional_visibility(const RayScene& scene, std::span<const glm::vec4> positions,
                                   std::span<const glm::vec4> normals, glm::vec3 light_dir,
                                   float offset, std::span<std::uint8_t> out,
                                   VisibilityScratch& scratch, int threads) {
    const std::size_t n = positions.size();
    if (normals.size() < n || out.size() < n)
        throw std::invalid_argument("directional_visibility: spans of different sizes");
    const float len = glm::length(light_dir);
    const glm::vec3 to_light = len > 0.0f ? -light_dir / len : glm::vec3(0, 1, 0);
    scratch.rays.resize(n);  // capacity is kept: no allocation once the size is reached
    scratch.sample.resize(n);
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec4& p = positions[i];
        if (!(p.w > 0.5f)) {
            out[i] = kLit;
            continue;
        }
        const glm::vec3 nrm(normals[i]);
        // A degenerate normal (zero-length in the mesh) gives no offset direction: lift along
        // the light instead, which is what a surface facing the light would do.
        const float nl = glm::dot(nrm, nrm) > 1e-12f ? glm::dot(nrm, to_light) : 1.0f;
        if (!(nl > 0.0f)) {
            out[i] = kShadowed;
            continue;
        }
        const glm::vec3 lift = glm::dot(nrm, nrm) > 1e-12f ? glm::normalize(nrm) : to_light;
        Ray& r = scratch.rays[count];
        r.origin = glm::vec3(p) + lift * offset;
        r.direction = to_light;
        r.tnear = 0.0f;
        r.tfar = std::numeric_limits<float>::infinity();
        scratch.sample[count] = std::uint32_t(i);
        ++count;
    }
    scratch.blocked.resize(n);
    scene.occluded(std::span<const Ray>(scratch.rays.data(), count),
                   std::span<std::uint8_t>(scratch.blocked.data(), count), threads);
    for (std::size_t k = 0; k < count; ++k)
        out[scratch.sample[k]] = scratch.blocked[k] ? kShadowed : kLit;
    return count;
}

std::size_t position_visibility(const RayScene& scene, std::span<const glm::vec4> positions,
                                std::span<const glm::vec4> normals, glm::vec3 light_pos,
                                float offset, std::span<std::uint8_t> out,
                                VisibilityScratch& scratch, int threads) {
    const std::size_t n = positions.size();
    if (normals.size() < n || out.size() < n)
        throw std::invalid_argument("position_visibility: spans of different sizes");
    scratch.rays.resize(n);
    scratch.sample.resize(n);
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec4& p = positions[i];
        if (!(p.w > 0.5f)) {
            out[i] = kLit;
            continue;
        }
        const glm::vec3 to = light_pos - glm::vec3(p);
        const float dist2 = glm::dot(to, to);
        if (!(dist2 > 0.0f)) {  // on the light: nothing can be in between
            out[i] = kLit;
            continue;
        }
        const glm::vec3 to_light = to / std::sqrt(dist2);
        const glm::vec3 nrm(normals[i]);
        const bool has_normal = glm::dot(nrm, nrm) > 1e-12f;
        if (has_normal && !(glm::dot(nrm, to_light) > 0.0f)) {
            out[i] = kShadowed;
            continue;
        }
        const glm::vec3 lift = has_normal ? glm::normalize(nrm) : to_light;
        Ray& r = scratch.rays[count];
        r.origin = glm::vec3(p) + lift * offset;
        r.direction = light_pos - r.origin;  // t = 1 at the light
        r.tnear = 0.0f;
        r.tfar = 1.0f - 1e-4f;
        scratch.sample[count] = std::uint32_t(i);
        ++count;
    }
    scratch.blocked.resize(n);
    scene.occluded(std::span<const Ray>(scratch.rays.data(), count),
                   std::span<std::uint8_t>(scratch.blocked.data(), count), threads);
    for (std::size_t k = 0; k < count; ++k)
        out[scratch.sample[k]] = scratch.blocked[k] ? kShadowed : kLit;
    return count;
}

}  // namespace facet::rt
