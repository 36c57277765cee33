#pragma once
// The copy of a glTF file that Assimp reads. Facet reads glTF geometry itself
// (gltf_geometry.h) and takes only materials and textures from Assimp, so the copy has no
// geometry Assimp could mis-read or crash on: every primitive points at one 3-vertex dummy, and
// skins (Debian's Assimp 5.2.5 crashes, SIGSEGV, on a skin without inverseBindMatrices),
// animations, morph targets, Draco / meshopt / quantization and the file's accessors are gone
// (Assimp would also fail on Draco-only or meshopt-only data, which Facet decodes itself).
// Nodes, meshes, primitives, materials and images keep their indices.
#include <cstdint>
#include <span>
#include <vector>

namespace facet {

// `bytes` is the whole .gltf / .glb, validated by read_gltf_info. A .glb keeps its BIN chunk.
std::vector<std::uint8_t> gltf_for_assimp(std::span<const std::uint8_t> bytes, bool is_glb);

}  // namespace facet
