#pragma once
// The rest pose a glTF file defines, baked into vertices at import (Facet is a static renderer):
// morph targets blended by their default weights, and skins applied with the joints' node
// transforms. Both keep the shading frame valid: normals re-normalized, tangents
// re-orthogonalized against them (handedness kept).
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace facet {

// One morph target of a primitive: per-vertex displacements; an empty vector = the target does
// not move that attribute.
struct MorphTarget {
    std::vector<glm::vec3> position, normal, tangent;
};

// v += sum_t weights[t] * target_t (position, normal, tangent xyz); weights beyond the targets
// are ignored, missing ones are 0. Then normals and tangents are made unit and orthogonal again.
void apply_morph(std::vector<Vertex>& vertices, const std::vector<MorphTarget>& targets,
                 const std::vector<float>& weights);

// Each vertex under its own affine matrix (a skinned vertex's blended joint matrix): position by
// M, normal by M's inverse transpose, tangent xyz by M. A triangle whose matrices mirror (the
// determinant of the first vertex's matrix < 0) has its winding reversed, so front faces stay
// front faces. `matrices` holds one matrix per vertex.
void transform_vertices(MeshData& mesh, const std::vector<glm::mat4>& matrices);

// Normals unit length, tangents orthogonal to them and unit length (Gram-Schmidt), w = ±1.
// Degenerate ones are left for repair_normals / repair_tangents.
void reorthonormalize(std::vector<Vertex>& vertices);

}  // namespace facet
