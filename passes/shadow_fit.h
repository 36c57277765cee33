#pragma once
// The light frustum of a directional shadow map. Plain math (no GL).
//  - fit_directional_shadow: an orthographic box around all 8 corners of the world bounds in
//    light space, so the map spends its texels on the scene and its depth range on the scene's
//    depth only (the "scene" fit).
//  - fit_directional_shadow_to_view: the box covers only the receivers the camera can see (its
//    frustum from near up to a shadow distance, clipped to the scene bounds) and keeps the whole
//    scene's depth range towards the light (every caster that can shadow them), texel-snapped
//    so that shadow edges stay put while the camera moves (the "view" fit).
//  - fit_cascades: K such boxes over consecutive depth slices of the view (cascaded maps).
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace facet::passes {

struct ShadowFit {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 view_proj{1.0f};  // world → light clip space ([-1,1]^3)
    float texel_world = 0.0f;   // world size of one texel (the larger of the two axes)
    float depth_range = 0.0f;   // far - near (world units)
    glm::vec2 extent{0.0f};     // world width and height of the box
};

// An up vector for a view looking along `forward` that is never parallel to it: world +Y,
// unless the light is within ~8° of vertical, then world +Z (a light straight down still gets a
// well-defined basis, unlike lookAt with a fixed +Y up).
glm::vec3 shadow_up_vector(const glm::vec3& forward);

// `direction`: where the light travels (normalized or not). `resolution`: map size in texels.
// A margin of one texel in x/y and 1% of the depth range keeps geometry on the bounds inside
// the box. Degenerate (flat or empty) bounds still give an invertible box.
ShadowFit fit_directional_shadow(const Bounds& world_bounds, const glm::vec3& direction,
                                 int resolution);

// What the camera sees, as the view fit needs it: a symmetric perspective frustum.
struct ViewVolume {
    glm::vec3 position{0.0f};
    glm::vec3 forward{0, 0, -1};  // normalized or not
    float tan_half_fov_y = 0.41421356f;
    float aspect = 1.0f;  // width / height
    float znear = 0.1f, zfar = 100.0f;
};
ViewVolume view_volume(const Camera& camera, float aspect);

// The bounding sphere of the camera frustum between view depths `near` and `far`. Computed from
// the frustum's shape only (not from its rotated corners), so its radius is exactly the same
// for every camera orientation: the map's texel size does not change while the camera turns.
struct SliceSphere {
    glm::vec3 center{0.0f};
    float radius = 0.0f;
};
SliceSphere slice_bounding_sphere(const ViewVolume& v, float near, float far);

// The view fit of one slice [near, far] of the view (far not beyond near, or beyond zfar: zfar).
//
// In light space (a rotation only: a fixed world point has fixed light-space coordinates), the
// receivers are the slice's bounding sphere ∩ the scene's box. When the scene's box lies inside
// the sphere's square (a small scene), the result is fit_directional_shadow exactly: the scene
// bounds are the limit and nothing is lost. Otherwise the box has, per axis, the size
// min(sphere diameter, scene extent), which depends on neither the camera's position nor its
// orientation, and its origin is snapped to whole texels of that size: as the camera moves,
// the box moves by whole texels, so every texel covers the same piece of the world from frame
// to frame (no shimmering edges). Depth: the scene's whole light-space range plus 1 %, so every
// caster between the light and a receiver is in the map.
ShadowFit fit_directional_shadow_to_view(const Bounds& world_bounds, const glm::vec3& direction,
                                         const ViewVolume& view, float near, float far,
                                         int resolution);

// Cascaded maps: `count` (clamped to 1..4) slices of [view.znear, shadow_distance] (≤ 0 or
// beyond zfar: zfar) by the practical split scheme (Zhang et al. 2006):
//   split_i = λ · n (f/n)^(i/K) + (1 − λ) · (n + (f − n) i/K),  λ in [0, 1]
// (λ = 1 logarithmic, 0 uniform). splits has count + 1 view depths, splits[0] = n and
// splits[count] = f; boxes[i] fits [splits[i], splits[i+1]] with fit_directional_shadow_to_view.
struct CascadeFit {
    std::vector<float> splits;
    std::vector<ShadowFit> boxes;
};
std::vector<float> cascade_splits(float near, float far, int count, float lambda);
CascadeFit fit_cascades(const Bounds& world_bounds, const glm::vec3& direction,
                        const ViewVolume& view, float shadow_distance, int count, float lambda,
                        int resolution);

// A shadow map size that follows the output: the next power of two of max(width, height),
// clamped to [lo, hi] (320×180 → 512, 1280×720 → 2048, 3840×2160 → 4096). ShadowDepth's
// resolution_mode auto is this (graph SizeSpec::Kind::ScreenPow2 with the same clamp).
inline constexpr int kAutoShadowMin = 256, kAutoShadowMax = 4096;
int auto_shadow_resolution(int width, int height, int lo = kAutoShadowMin, int hi = kAutoShadowMax);

}  // namespace facet::passes
