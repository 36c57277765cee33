#pragma once
// What Assimp 5.2.5 does not give us about a glTF file, read from its JSON: validation that makes
// malformed files a SceneError before Assimp sees them (ranges of buffers, views, accessors and
// indices, the node tree), KHR_materials_emissive_strength, the layered materials (ior, specular,
// clearcoat, sheen), KHR_texture_transform and texCoord
// per texture slot, KHR_lights_punctual lights and cameras with exact values (Assimp premultiplies
// light colour by intensity and mangles camera fov and position).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace facet {

struct GltfTextureRef {
    bool present = false;
    int image = -1;  // the texture's source (GltfInfo::images), -1 if it has none
    int tex_coord = 0;
    glm::mat3 uv_transform{1.0f};  // KHR_texture_transform, in glTF uv space
    TextureSampler sampler;        // the texture's sampler (wrap modes, filters)
};

struct GltfMaterialInfo {
    float emissive_strength = 1.0f;
    GltfTextureRef base_color, metallic_roughness, normal, occlusion, emissive;
    bool unlit = false;  // KHR_materials_unlit
    // KHR_materials_pbrSpecularGlossiness (Assimp 5.2.5 keeps its textures, not its meaning).
    bool specular_glossiness = false;
    glm::vec4 diffuse_factor{1.0f};
    glm::vec3 specular_factor{1.0f};
    float glossiness_factor = 1.0f;
    GltfTextureRef diffuse, specular_glossiness_texture;
    // KHR_materials_ior, _specular, _clearcoat, _sheen (validated against the extensions' ranges;
    // Assimp 5.2.5 reads some of them, this is what Facet uses). Defaults shade as without them.
    float ior = 1.5f;
    float specular_strength = 1.0f;
    glm::vec3 specular_color{1.0f};
    GltfTextureRef specular_texture, specular_color_texture;
    float clearcoat_factor = 0.0f, clearcoat_roughness = 0.0f, clearcoat_normal_scale = 1.0f;
    GltfTextureRef clearcoat_texture, clearcoat_roughness_texture, clearcoat_normal_texture;
    glm::vec3 sheen_color{0.0f};
    float sheen_roughness = 0.0f;
    GltfTextureRef sheen_color_texture, sheen_roughness_texture;
    // KHR_materials_transmission and KHR_materials_volume.
    float transmission_factor = 0.0f;
    GltfTextureRef transmission_texture;
    float thickness_factor = 0.0f;
    GltfTextureRef thickness_texture;
    float attenuation_distance = std::numeric_limits<float>::infinity();
    glm::vec3 attenuation_color{1.0f};
    // KHR_materials_iridescence (thicknesses in nm).
    float iridescence_factor = 0.0f, iridescence_ior = 1.3f;
    float iridescence_thickness_min = 100.0f, iridescence_thickness_max = 400.0f;
    GltfTextureRef iridescence_texture, iridescence_thickness_texture;
    // KHR_materials_anisotropy (rotation in radians, counter-clockwise from the tangent).
    float anisotropy_strength = 0.0f, anisotropy_rotation = 0.0f;
    GltfTextureRef anisotropy_texture;
    // The core properties as the JSON has them: Assimp loads only the materials some primitive
    // uses by default, so one that only a KHR_materials_variants mapping names is built from
    // these (import_assimp.cpp json_material).
    std::string name;
    glm::vec4 base_color_factor{1.0f};
    float metallic_factor = 1.0f, roughness_factor = 1.0f;
    glm::vec3 emissive_factor{0.0f};
    float normal_scale = 1.0f, occlusion_strength = 1.0f;
    AlphaMode alpha_mode = AlphaMode::Opaque;
    float alpha_cutoff = 0.5f;
    bool double_sided = false;
};

// Where an image's bytes are: a uri (a file beside the model, or a data: uri), or `length`
// bytes at `offset` in buffer `buffer` (its bufferView resolved).
struct GltfImage {
    std::string uri;
    int buffer = -1;
    std::uint64_t offset = 0, length = 0;
};

struct GltfCameraInfo {
    Camera camera;              // position, target (1 unit ahead), up, yfov, znear
    std::optional<float> zfar;  // absent: infinite in glTF; the importer fits it to the bounds
};

struct GltfInfo {
    std::vector<GltfMaterialInfo> materials;  // index = glTF material index
    std::vector<Light> lights;            // world space, one per node that uses a light, node order
    std::vector<GltfCameraInfo> cameras;  // one per node that uses a camera
    std::vector<std::string> warnings;
    // Assimp numbers glTF materials in the order its lazy loader first meets them (depth first
    // from the scene, a node's children before its own mesh), not by their JSON index:
    // assimp_material_order[k] is the JSON index of Assimp's material k.
    std::vector<int> assimp_material_order;
    std::vector<std::string> material_names;  // JSON names ("" if none), by JSON index
    // Per primitive in Assimp's mesh order (same replay as assimp_material_order, one aiMesh per
    // primitive): 1 where COLOR_0 is a VEC3 accessor. Assimp 5.2.5 leaves alpha 0 for those.
    std::vector<char> assimp_mesh_color_vec3;
    std::vector<FileFeature> features;     // scan_gltf_features (core/scene/gltf_features.h)
    std::vector<GltfImage> images;         // by JSON index
    std::vector<std::string> buffer_uris;  // by JSON index; "" for a .glb's BIN chunk
    std::uint64_t glb_bin_offset = 0;      // where the .glb's BIN chunk data starts in the file
    // Per primitive in Assimp's mesh order (the replay above): its JSON mesh and primitive index.
    std::vector<std::pair<int, int>> assimp_primitives;
    // KHR_materials_variants (core/scene/gltf_variants.h): the variant names, and per primitive in
    // Assimp's mesh order the JSON material for each variant (-1: unmapped, the default stays).
    std::vector<std::string> variant_names;
    std::vector<std::vector<int>> assimp_mesh_variants;
};

// `bytes` is the whole .gltf or .glb file; `base_dir` resolves external buffers (empty: none can
// be resolved). Throws SceneError("<name>: ...") for anything Assimp would choke on.
GltfInfo read_gltf_info(std::span<const std::uint8_t> bytes, bool is_glb,
                        const std::filesystem::path& base_dir, const std::string& name);

// The KHR_texture_transform matrix (offset, rotation in radians, scale) in glTF uv space.
glm::mat3 texture_transform_matrix(glm::vec2 offset, float rotation, glm::vec2 scale);

}  // namespace facet
