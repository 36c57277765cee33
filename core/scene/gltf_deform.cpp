// Morph targets and skins applied to vertices (the rest pose), keeping the tangent frame valid.
#include "core/scene/gltf_deform.h"

#include <cmath>

namespace facet {

void reorthonormalize(std::vector<Vertex>& vertices) {
    for (Vertex& v : vertices) {
        const float nl = glm::length(v.normal);
        if (nl > 0.0f && std::isfinite(nl)) v.normal /= nl;
        glm::vec3 t(v.tangent);
        t -= v.normal * glm::dot(v.normal, t);
        const float tl = glm::length(t);
        if (tl > 1e-12f && std::isfinite(tl))
            v.tangent = glm::vec4(t / tl, v.tangent.w < 0.0f ? -1.0f : 1.0f);
    }
}

void apply_morph(std::vector<Vertex>& vertices, const std::vector<MorphTarget>& targets,
                 const std::vector<float>& weights) {
    bool moved = false;
    for (std::size_t t = 0; t < targets.size() && t < weights.size(); ++t) {
        const float w = weights[t];
        if (w == 0.0f || !std::isfinite(w)) continue;
        const MorphTarget& m = targets[t];
        for (std::size_t i = 0; i < vertices.size(); ++i) {
            Vertex& v = vertices[i];
            if (i < m.position.size()) v.position += w * m.position[i];
            if (i < m.normal.size()) v.normal += w * m.normal[i];
            if (i < m.tangent.size()) v.tangent += glm::vec4(w * m.tangent[i], 0.0f);
        }
        moved = true;
    }
    if (moved) reorthonormalize(vertices);
}

void transform_vertices(MeshData& mesh, const std::vector<glm::mat4>& matrices) {
    std::vector<char> mirrored(mesh.vertices.size(), 0);
    for (std::size_t i = 0; i < mesh.vertices.size() && i < matrices.size(); ++i) {
        Vertex& v = mesh.vertices[i];
        const glm::mat4& m = matrices[i];
        const glm::mat3 l(m);
        const float det = glm::determinant(l);
        mirrored[i] = det < 0.0f;
        v.position = glm::vec3(m * glm::vec4(v.position, 1.0f));
        // The inverse transpose up to a positive scale: the cofactor matrix det * inverse^T,
        // defined even for singular matrices (a joint scaled to zero) and oriented by det's sign.
        const glm::mat3 cof(glm::cross(l[1], l[2]), glm::cross(l[2], l[0]), glm::cross(l[0], l[1]));
        v.normal = cof * v.normal * (det < 0.0f ? -1.0f : 1.0f);
        // A mirror flips the bitangent cross(N, T) relative to the mapped one: keep B = M * B.
        v.tangent = glm::vec4(l * glm::vec3(v.tangent), det < 0.0f ? -v.tangent.w : v.tangent.w);
    }
    for (std::size_t f = 0; f + 2 < mesh.indices.size(); f += 3)
        if (mesh.indices[f] < mirrored.size() && mirrored[mesh.indices[f]])
            std::swap(mesh.indices[f + 1], mesh.indices[f + 2]);
    reorthonormalize(mesh.vertices);
}

}  // namespace facet
