#pragma once
// Exact visibility of directional lights for a set of surface samples (a G-buffer): one shadow
// ray per sample towards the light, traced in batches with RayScene. No GL.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/raytrace/ray_scene.h"

namespace facet::rt {

// Encoded visibility values (an R8 texel: 255 ↔ 1.0).
inline constexpr std::uint8_t kLit = 255, kShadowed = 0;

// Reused between calls so that a steady frame allocates nothing.
struct VisibilityScratch {
    std::vector<Ray> rays;
    std::vector<std::uint32_t> sample;  // rays[k] belongs to sample sample[k]
    std::vector<std::uint8_t> blocked;
};

// positions[i].xyz: world position of sample i, .w > 0.5 where a surface was drawn (else the
// sample is background: kLit). normals[i].xyz: the geometric normal facing the viewer's side.
// `light_dir` is where the light travels. out[i] = kShadowed where the surface faces away from
// the light (N·L ≤ 0: no direct light whatever the occluders) or a ray from p + offset·N towards
// the light hits the scene, else kLit. Returns the number of rays traced.
std::size_t directional_visibility(const RayScene& scene, std::span<const glm::vec4> positions,
                                   std::span<const glm::vec4> normals, glm::vec3 light_dir,
                                   float offset, std::span<std::uint8_t> out,
                                   VisibilityScratch& scratch, int threads = 0);

}  // namespace facet::rt
