#pragma once
// The scene on the GPU: one vertex/index buffer for all meshes, textures with mips (sRGB where
// the data is colour), per-material uniform data, and the draw list sorted opaque → mask → blend.
#include <vector>

#include <glm/glm.hpp>

#include "core/gl/objects.h"
#include "core/scene/scene.h"

namespace facet {

// std140 layout of a material as the shaders see it (shaders/common/material.glsl).
struct GpuMaterial {
    glm::vec4 base_color_factor;
    glm::vec4 emissive;  // rgb = factor * strength
    // x metallic, y roughness, z normal scale, w occlusion strength
    glm::vec4 params;
    // x alpha mode (0 opaque, 1 mask, 2 blend), y cutoff, z double sided,
    // w shading model (0 metallic-roughness, 1 specular-glossiness, 2 unlit: ShadingModel)
    glm::vec4 alpha;
    // texture presence flags: base, mr, metallic, roughness, normal, occlusion, emissive, -
    // (slot 1 holds the specular-glossiness map for specular-glossiness materials)
    glm::ivec4 has0, has1;
    // channels: x metallic, y roughness
    glm::ivec4 channels;
    glm::vec4 uv_sets0, uv_sets1;  // uv set per slot, same order as has0/has1
    // Per slot (same order), KHR_texture_transform as two rows of a 2x3 affine matrix:
    // uv' = vec2(dot(uv_xform[2s].xyz, vec3(uv, 1)), dot(uv_xform[2s+1].xyz, vec3(uv, 1))).
    glm::vec4 uv_xform[14];
    // Specular-glossiness: rgb specular factor, w glossiness factor.
    glm::vec4 specular_glossiness;
    // The layered extensions (read only by the variants that shade them: common/layers.glsl).
    glm::vec4 layer_specular;   // rgb specular colour factor, w specular factor
    glm::vec4 layer_clearcoat;  // x factor, y roughness, z normal scale, w ior
    glm::vec4 layer_sheen;      // rgb sheen colour factor, w sheen roughness factor
    // Layer texture presence: specular, specular colour, clearcoat, clearcoat roughness |
    // clearcoat normal, sheen colour, sheen roughness, transmission; uv sets and transforms in
    // that order (the transmission map's transform is layer_uv_xform2[0..1]).
    glm::ivec4 has2, has3;
    glm::vec4 uv_sets2, uv_sets3;
    glm::vec4 layer_uv_xform[14];
    // KHR_materials_transmission / _volume: x transmission, y thickness, z attenuation distance
    // (0 = infinite: no absorption), w -; attenuation colour in layer_attenuation.rgb.
    glm::vec4 layer_transmission;
    glm::vec4 layer_attenuation;
    // x thickness map (the transmission map is has3.w), y iridescence map, z iridescence
    // thickness map, w anisotropy map.
    glm::ivec4 has4;
    glm::vec4 uv_sets4;
    // The transmission, thickness, iridescence, iridescence thickness and anisotropy maps, as
    // uv_xform.
    glm::vec4 layer_uv_xform2[10];
    // KHR_materials_iridescence: x factor, y film ior, z thickness minimum, w maximum (nm).
    glm::vec4 layer_iridescence;
    // KHR_materials_anisotropy: x strength, y cos and z sin of the rotation, w -.
    glm::vec4 layer_anisotropy;
};
static_assert(sizeof(GpuMaterial) == 61 * 16, "GpuMaterial must match std140 FacetMaterial");

// Binding point of the FacetMaterial uniform block (bind_material() binds one material's range;
// the scene programs are given it by the block's name, passes/scene_bindings.cpp).
inline constexpr GLuint kMaterialUboBinding = 1;
GpuMaterial make_gpu_material(const Material& material);

// Vertex attribute locations (every scene vertex shader agrees):
//   0 position, 1 normal, 2 uv0, 3 uv1, 4 tangent (xyz + handedness w), 5 colour (linear rgba).
// Colour comes from a second buffer (binding 1) holding only the meshes that have colours; for
// the others GpuScene::draw disables the array and the shaders read the constant (1, 1, 1, 1).
inline constexpr GLuint kColorAttribLocation = 5;
struct DrawItem {
    int instance = 0;  // index in Scene::instances (scene order)
    int mesh = 0;
    int material = 0;
    glm::mat4 model{1.0f};
    glm::mat3 normal_matrix{1.0f};
    GLsizei index_count = 0;
    GLsizeiptr index_offset_bytes = 0;
    GLint base_vertex = 0;
    AlphaMode alpha_mode = AlphaMode::Opaque;
    bool double_sided = false;
    // The transform mirrors (negative determinant): triangles wind clockwise on screen.
    // GpuScene::draw sets glFrontFace from it (and so leaves GL_CW after a mirrored item).
    bool mirrored = false;
    bool vertex_colors = false;  // the mesh has MeshData::colors (attribute 5 reads them)
    Bounds world_bounds;         // for culling and shadow fitting
    // The mean of the positions the indices name (each index counted once per use), world space:
    // the point blended draws are sorted by, as the Khronos glTF Sample Renderer sorts them.
    glm::vec3 world_centroid{0.0f};
};

// The anisotropy a slot's sampler gets, `max_anisotropy` being the driver's (clamped to 16):
// the full amount wherever magnification is linear and minification reads a mip chain with
// linear filtering in either direction (LINEAR_MIPMAP_LINEAR, NEAREST_MIPMAP_LINEAR,
// LINEAR_MIPMAP_NEAREST; the default is the first), else 1. The Khronos glTF Sample Renderer
// enables its 16x for the first two (TextureSettingsTest's NEAREST_MIPMAP_LINEAR: 33.3 dB
// without, 36.4 with); the shoe's LINEAR_MIPMAP_NEAREST measured closer with it (36.6 against
// 36.3 dB). A file asking for NEAREST magnification or no mips wants texels, not a footprint.
float sampler_anisotropy(const TextureSampler& sampler, float max_anisotropy);

// The user's cap on anisotropic filtering: FACET_MAX_ANISOTROPY (1–16; absent: 16). On llvmpipe
// 16x costs the textured models' forward pass 2–3× its time (docs/bench/floor.md); 1 turns it
// off. A value out of range is warned about once and ignored.
float anisotropy_limit();

// Per Scene::textures entry: whether code other than the upload reads its pixels (the reference
// pipeline's shadow rays sample the base colour alpha of MASK materials on the CPU).
std::vector<bool> cpu_textures(const Scene& scene);

// Texture units used by material bindings. The shaders (common/material.glsl, layers.glsl) only
// name the samplers; passes/scene_bindings.cpp points each name at its unit here.
enum MaterialTextureUnit : GLuint {
    kUnitBaseColor = 0,
    kUnitMetallicRoughness = 1,
    kUnitMetallic = 2,
    kUnitRoughness = 3,
    kUnitNormal = 4,
    kUnitOcclusion = 5,
    kUnitEmissive = 6,
    kFirstFreeUnit = 8,  // passes bind their own inputs from here
    // The layered extensions' maps (after the IBL units 16-19), bound only for materials with any:
    // specular, specular colour, clearcoat, clearcoat roughness, clearcoat normal, sheen colour,
    // sheen roughness, transmission, thickness, iridescence, iridescence thickness, anisotropy
    // (20-31).
    kFirstLayerUnit = 20,
    kLayerUnitCount = 12,
};

class GpuScene {
public:
    GpuScene() = default;
    // Uploads everything (needs a current GL 4.5 context). Cheap to move, not to copy.
    explicit GpuScene(const Scene& scene);
    // The same, then frees each texture's decoded pixels as soon as that texture is on the GPU
    // (width, height and channels stay), so a 2k-texture model never holds its maps twice: a
    // one-shot render's peak memory. Textures the CPU still reads are kept (cpu_textures()).
    struct ReleasePixels {};
    GpuScene(Scene& scene, ReleasePixels);

    // Every instance, sorted opaque → mask → blend (by material within each group).
    const std::vector<DrawItem>& draws() const { return draws_; }
    std::size_t texture_count() const { return textures_.size(); }
    GLuint texture(std::size_t index) const { return textures_[index].id(); }
    GLuint material_ubo() const { return material_ubo_.id(); }
    GLint material_stride() const { return ubo_align_; }  // bytes between materials in the UBO
    float max_anisotropy() const { return anisotropy_; }
    // Caps the anisotropic filtering of every texture at `cap` (1 = trilinear only; 16 or more
    // restores what the upload gave them). The viewer's moving-camera frames use it: on llvmpipe
    // 16x filtering of minified maps costs the helmet's forward pass 2-3x.
    void cap_anisotropy(float cap);
    float anisotropy_in_use() const { return applied_anisotropy_; }
    GLuint vertex_array() const { return vao_.id(); }
    // Binds the material's textures to the kUnit* units (fallbacks: white, flat normal) and its
    // range of the material UBO to kMaterialUboBinding.
    void bind_material(int material) const;
    const GpuMaterial& material(int index) const { return materials_[std::size_t(index)]; }
    std::size_t material_count() const { return materials_.size(); }
    // Draws one item (glDrawElementsBaseVertex), assuming vertex_array() is bound.
    void draw(const DrawItem& item) const;
    // KHR_materials_variants: every draw takes its mesh's material for `variant` (-1: the
    // defaults), draws re-sorted. Every material is uploaded already, so this costs no GL work.
    void select_variant(int variant);
    int variant() const { return variant_; }
    // Re-uploads material `index`'s factors after an edit (the viewer's panel); its textures,
    // alpha mode and sidedness stay as uploaded.
    void update_material(int index, const Material& material);

private:
    void upload(const Scene& scene, Scene* release);

    gl::VertexArray vao_;
    gl::Buffer vertices_, colors_, indices_, material_ubo_;
    std::vector<gl::Texture> textures_;
    // Views of textures_ with a slot's non-default sampler (glTF wrap modes, filters), shared by
    // every slot with the same (texture, sampler) pair.
    std::vector<gl::Texture> sampler_views_;
    std::vector<TextureSampler> sampler_view_samplers_;  // each view's sampler, for cap_anisotropy
    gl::Texture white_, flat_normal_;
    std::vector<GpuMaterial> materials_;
    std::vector<std::vector<GLuint>>
        material_textures_;  // per material: GL texture per unit (0: fallback)
    // Per material: GL texture per layer unit (kFirstLayerUnit + i), empty when it has none.
    std::vector<std::vector<GLuint>> layer_textures_;
    std::vector<DrawItem> draws_;
    // What select_variant needs: per mesh its default and per-variant materials, per material
    // its alpha mode and sidedness (they decide the draw order and state).
    std::vector<int> mesh_material_;
    std::vector<std::vector<int>> mesh_variant_materials_;
    std::vector<std::pair<AlphaMode, bool>> material_alpha_;
    int variant_ = -1;
    GLint ubo_align_ = 256;
    float anisotropy_ = 1.0f;
    float applied_anisotropy_ = 1.0f;  // anisotropy_ unless cap_anisotropy lowered it
};

}  // namespace facet
