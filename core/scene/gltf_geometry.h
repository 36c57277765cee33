#pragma once
// glTF geometry read by Facet itself, not by Assimp: every primitive of every mesh the scene
// draws, in the rest pose the file defines (morph targets at their default weights, the node's
// `weights` overriding the mesh's; skins applied with the joints' node transforms, the skinned
// node's own transform ignored as glTF says), quantized attributes (KHR_mesh_quantization),
// sparse accessors, KHR_draco_mesh_compression (gltf_draco.h), triangle strips and fans, flat
// normals where a primitive has none, and each material's texCoord sets remapped into Facet's two
// uv slots. Assimp still reads the materials (from gltf_assimp_input.h's copy).
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/scene/import.h"
#include "core/scene/scene.h"

namespace facet {

struct GltfGeometry {
    // MeshData::material holds the glTF material index (-1: none, glTF's default material).
    std::vector<MeshData> meshes;
    // primitive[i]: the (glTF mesh, primitive) meshes[i] was read from.
    std::vector<std::pair<int, int>> primitive;
    std::vector<MeshInstance> instances;
    // uv_slot[m][set]: the Facet uv slot (0 or 1) that holds material m's texCoord `set`
    // (identity for sets 0 and 1 when a material uses no others).
    std::vector<std::vector<int>> uv_slot;
    // uv_source[m] = the texCoord sets read into slots 0 and 1 for primitives of material m.
    std::vector<std::array<int, 2>> uv_source;
    // The glTF materials (-1: none) in order of first use by the drawn meshes in file order, the
    // order Assimp gave them in and the scene's materials follow.
    std::vector<int> material_order;
    std::vector<std::string> warnings;
    int morphed_meshes = 0;  // glTF meshes drawn with morph weights applied
    int skinned_nodes = 0;   // nodes whose mesh was skinned
};

// The Facet uv slot of material `material`'s texCoord `set` (0 when out of range).
int gltf_uv_slot(const GltfGeometry& g, int material, int set);

// `bytes` is the whole .gltf / .glb, already validated by read_gltf_info. Throws SceneError.
GltfGeometry read_gltf_geometry(std::span<const std::uint8_t> bytes, bool is_glb,
                                const std::filesystem::path& base_dir, const std::string& name,
                                const ImportOptions& options);

}  // namespace facet
