#pragma once
// Exact ambient occlusion for a set of surface samples (a G-buffer), by ray tracing: the
// cosine-weighted fraction of the hemisphere about each normal that is open within a distance.
// The reference that screen-space AO (passes/ssao.cpp) is measured against. No GL.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/raytrace/ray_scene.h"

namespace facet::rt {

struct OcclusionScratch {
    std::vector<Ray> rays;
    std::vector<std::uint8_t> blocked;
};

// positions[i].xyz world, .w > 0.5 where a surface was drawn (else out[i] = 1). normals[i].xyz:
// the geometric normal on the viewer's side. out[i] = the share of `samples` rays from
// p + offset·N, cosine-distributed about N (stratified: a samples-point Hammersley set on the
// disk, lifted to the hemisphere — Malley's method — rotated per sample by a hash of i so that
// neighbours do not share their error), that hit nothing within `radius`. Returns rays traced.
std::size_t ambient_occlusion(const RayScene& scene, std::span<const glm::vec4> positions,
                              std::span<const glm::vec4> normals, float radius, float offset,
                              int samples, std::span<float> out, OcclusionScratch& scratch,
                              int threads = 0);

}  // namespace facet::rt
