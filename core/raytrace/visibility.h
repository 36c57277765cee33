#pragma once
// Exact visibility of lights for a set of surface samples (a G-buffer): one shadow ray per
// sample towards the light (along a direction for directional lights, to a position for point
// and spot lights), traced in batches with RayScene. No GL.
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

// The same for a light at a position (point and spot lights): the ray runs from p + offset·N to
// `light_pos` and stops short of it (tfar = 1 − 1e-4 in units of the segment, so geometry at
// the light itself, e.g. a lamp's bulb mesh around it, does not hide it only by touching it).
// N·L uses the direction to the light from each sample. A sample at the light's position is
// lit. The spot cone and range attenuate radiance; they are shading, not visibility, and are
// not applied here.
std::size_t position_visibility(const RayScene& scene, std::span<const glm::vec4> positions,
                                std::span<const glm::vec4> normals, glm::vec3 light_pos,
                                float offset, std::span<std::uint8_t> out,
                                VisibilityScratch& scratch, int threads = 0);

}  // namespace facet::rt
