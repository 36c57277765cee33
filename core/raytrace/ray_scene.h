#pragma once
// The scene's triangles in an Intel Embree 3 BVH, for exact visibility on the CPU (the reference
// render, the stability suite). No GL. Built once from facet::Scene: every instance's mesh is
// flattened into world space (transform applied per vertex, like scene.vert does on the GPU), one
// Embree geometry per instance, so a hit's geometry id is the instance index.
//
// Which surfaces block light, and why (the same rule as ShadowDepth, so the reference differs
// from the real-time frame only where the shadow map approximates):
//  - OPAQUE: every triangle, from both sides (Embree has no back-face culling; a closed mesh
//    does not care, an open one such as the ground plane blocks light from below as a real
//    sheet would).
//  - MASK: an occlusion filter function evaluates the base-colour alpha at the hit (factor ×
//    texture alpha, bilinear at the full-resolution level, repeat wrap, KHR_texture_transform
//    applied) and lets the ray through where alpha < cutoff, as ShadowDepth's discard does.
//    (RaySceneOptions::alpha_mask = Ignore treats MASK as opaque: faster, for scenes without
//    cut-outs.) The GPU samples a mip level chosen by the footprint; the reference uses level 0,
//    the exact authored coverage.
//  - BLEND: does not cast (ShadowDepth skips blended draws: a full shadow would be wrong and a
//    partial one needs a translucency map).
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace facet::rt {

enum class AlphaMaskPolicy { Filter, Ignore };

struct RaySceneOptions {
    AlphaMaskPolicy alpha_mask = AlphaMaskPolicy::Filter;
    int threads = 2;  // Embree's build threads and the default for batched queries
};

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0, 0, -1};  // need not be normalized; t is in units of |direction|
    float tnear = 0.0f;
    float tfar = std::numeric_limits<float>::infinity();
};

struct Hit {
    float t = 0.0f;
    int instance = -1;            // index into Scene::instances
    int primitive = -1;           // triangle index within the instance's mesh
    glm::vec2 barycentric{0.0f};  // Embree's (u, v): p = (1-u-v) p0 + u p1 + v p2
    glm::vec3 geom_normal{0.0f};  // unit, world space, (p1-p0)×(p2-p0) orientation
};

class RayScene {
public:
    // Copies what it needs (world positions, and for MASK materials the uvs and alpha images),
    // so the Scene may change or go afterwards. Throws std::runtime_error if Embree fails.
    explicit RayScene(const Scene& scene, RaySceneOptions options = {});
    ~RayScene();
    RayScene(const RayScene&) = delete;
    RayScene& operator=(const RayScene&) = delete;

    // Single rays (tests, small probes).
    bool occluded(const Ray& ray) const;
    std::optional<Hit> intersect(const Ray& ray) const;

    // Batched occlusion: blocked[i] = 1 when ray i hits something in [tnear, tfar], else 0.
    // Split over `threads` std::threads (≤ 0: the options' count), each tracing streams of rays
    // with rtcOccluded1M (coherent flag: shadow rays towards one directional light are parallel).
    void occluded(std::span<const Ray> rays, std::span<std::uint8_t> blocked,
                  int threads = 0) const;

    std::size_t triangle_count() const { return triangles_; }
    int threads() const { return options_.threads; }
    const Bounds& bounds() const { return bounds_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    RaySceneOptions options_;
    std::size_t triangles_ = 0;
    Bounds bounds_;
};

// The offset along the surface normal that lifts a shadow ray's origin off its own triangle:
// relative to the scene's size and to the magnitude of the coordinates (float spacing grows
// with distance from the origin, so a scene 1e4 units out needs a larger absolute epsilon).
float shadow_ray_offset(const Bounds& scene_bounds);

}  // namespace facet::rt
