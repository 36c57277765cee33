#pragma once
// Per-vertex tangent frames for indexed triangle meshes, in the spirit of MikkTSpace: per-face
// tangents projected into each vertex's tangent plane, angle-weighted, with vertices split where
// faces of opposite handedness (mirrored UVs) meet, and a finite orthonormal fallback wherever
// the UVs are degenerate. Normals that are missing, zero or not finite are repaired first.
#include "core/scene/scene.h"

namespace facet {

// Replaces non-finite / zero normals by the area-weighted face normal (or +Y) and normalizes.
// Returns how many normals were repaired.
std::size_t repair_normals(MeshData& mesh);

// Computes tangent (xyz + handedness w) for every vertex from positions, normals and `uv_set`
// (0 or 1). May append vertices (handedness splits) and rewrite indices. Returns the number of
// vertices that got the fallback frame (no usable uv gradient).
std::size_t generate_tangents(MeshData& mesh, int uv_set = 0);

// Makes existing tangents usable: orthogonal to the normal, unit length, w = ±1; a tangent that
// is zero, parallel to the normal or not finite gets the fallback frame. Returns how many.
std::size_t repair_tangents(MeshData& mesh);

// Any unit vector perpendicular to n (n unit length).
glm::vec3 any_perpendicular(const glm::vec3& n);

}  // namespace facet
