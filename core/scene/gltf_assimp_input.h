#pragma once
// The copy of a glTF file that Assimp reads. Facet reads glTF geometry itself
// (gltf_geometry.h) and takes only materials, textures and the node order from Assimp, so the
// copy drops what Assimp would only mis-read or crash on: skins (Debian's Assimp 5.2.5 crashes,
// SIGSEGV, on a skin without inverseBindMatrices), animations, morph targets and weights,
// JOINTS_n / WEIGHTS_n, and Draco compression (Assimp would decode the payload; Facet draws the
// uncompressed fallback). Nodes, meshes, primitives and materials keep their indices.
#include <cstdint>
#include <span>
#include <vector>

namespace facet {

// `bytes` is the whole .gltf / .glb, validated by read_gltf_info. A .glb keeps its BIN chunk.
std::vector<std::uint8_t> gltf_for_assimp(std::span<const std::uint8_t> bytes, bool is_glb);

}  // namespace facet
