#pragma once
// The built-in scene (`facet render` with no --scene, and most tests): a ground plane and two
// rows of spheres, roughness 0 → 1 left to right, dielectric in front and metal behind, lit by
// default_lights() so that both lights cast visible shadows on the ground.
#include "core/scene/scene.h"

namespace facet {

inline constexpr int kDefaultSceneSpheresPerRow = 6;
inline constexpr float kDefaultSceneSphereRadius = 0.4f;

// Sphere i of row r (r 0 dielectric at z = +0.7, 1 metal at z = -0.7; roughness i / 5) is mesh,
// material and instance r * kDefaultSceneSpheresPerRow + i (a unit sphere scaled to radius 0.4
// resting on y = 0). The last mesh / material / instance is the 10 x 7 ground plane at y = 0.
// 13 meshes, 13 materials, 13 instances, 2 lights (default_lights()), 1 camera ("default").
Scene make_default_scene();

// Geometry builders (analytic normals and tangents), also handy for tests.
MeshData make_uv_sphere(float radius, int segments, int rings);
MeshData make_ground_plane(float size_x, float size_z, float uv_scale);

}  // namespace facet
