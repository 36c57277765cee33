#pragma once
// The scene that passes draw: plain CPU data (no GL). core/scene/gpu_scene.h uploads it.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/image/image.h"
#include "core/scene/ignored_features.h"

namespace facet {

struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{-std::numeric_limits<float>::max()};
    bool valid() const { return min.x <= max.x && min.y <= max.y && min.z <= max.z; }
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Bounds& b) {
        if (b.valid()) {
            extend(b.min);
            extend(b.max);
        }
    }
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 extent() const { return max - min; }
    float radius() const {
        return glm::length(max - min) * 0.5f;
    }  // bounding sphere about center()
};

// Texture coordinates follow glTF: (0,0) is the first (top) row of the image, v grows downwards.
// Images are kept top row first and uploaded as they are, so shaders sample texture(t, uv)
// without any flip. (Assimp's bottom-left convention is undone on import.)
struct Vertex {
    glm::vec3 position{0};
    glm::vec3 normal{0, 1, 0};
    glm::vec2 uv0{0};
    glm::vec2 uv1{0};
    // xyz tangent (along +u), w = handedness (+1/-1): B = w * cross(N, T) points along the
    // image's "up" (-v), which is what glTF / MikkTSpace normal maps expect (green = up).
    glm::vec4 tangent{1, 0, 0, 1};
};

// One draw: geometry in world space is position * transform (kept per draw, not baked, so
// instancing a mesh costs no memory).
struct MeshData {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles
    // Linear RGBA per vertex (glTF COLOR_0, OBJ/FBX vertex colours) multiplying the base colour,
    // alpha included. Empty when the mesh has none, else one per vertex. Beside the vertices, not
    // in Vertex, so a mesh without colours costs nothing (GpuScene uploads only these).
    std::vector<glm::vec4> colors;
    int material = 0;
    // KHR_materials_variants: the material for each variant index (Scene::variants), -1 where the
    // primitive has no mapping for it (the default `material` is kept). Empty when none.
    std::vector<int> variant_materials;
    Bounds local_bounds;
};

struct MeshInstance {
    int mesh = 0;
    glm::mat4 transform{1.0f};
    std::string node_name;
};

// A texture image shared by materials (loaded once). `srgb` is how it is uploaded.
struct TextureData {
    std::string source;  // file path or "<embedded N>", for messages and logs
    Image image;
    bool srgb = false;
};

enum class AlphaMode { Opaque, Mask, Blend };

// How a material is shaded. SpecularGlossiness: KHR_materials_pbrSpecularGlossiness (a dielectric
// whose normal-incidence reflectance is the specular colour). Unlit: KHR_materials_unlit (base
// colour × vertex colour × texture is the output; no lights, shadows, IBL or ambient).
enum class ShadingModel : std::uint8_t { MetallicRoughness, SpecularGlossiness, Unlit };
const char*
shading_model_name(ShadingModel model);  // "metallic-roughness", "specular-glossiness", "unlit"

// How a slot samples its texture (glTF samplers). The default is what Facet uses when a file says
// nothing: repeat, trilinear with mips and anisotropy.
enum class TextureWrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };
enum class TextureFilter : std::uint8_t {
    Default,
    Nearest,
    Linear,
    NearestMipmapNearest,
    LinearMipmapNearest,
    NearestMipmapLinear,
    LinearMipmapLinear
};
struct TextureSampler {
    TextureWrap wrap_s = TextureWrap::Repeat, wrap_t = TextureWrap::Repeat;
    TextureFilter mag_filter = TextureFilter::Default, min_filter = TextureFilter::Default;
    bool operator==(const TextureSampler&) const = default;
    bool is_default() const { return *this == TextureSampler{}; }
};

// A reference to a texture with the channel to read (for packed or separate maps) and uv set.
struct TextureSlot {
    int texture = -1;  // index into Scene::textures, -1 = none
    int uv_set = 0;
    // The same image may be sampled differently by different slots (glTF textures pair an image
    // with a sampler), so the sampler belongs to the slot, not to the image.
    TextureSampler sampler;
    // KHR_texture_transform (offset, rotation, scale) as a 3x3 uv matrix.
    glm::mat3 uv_transform{1.0f};
    bool valid() const { return texture >= 0; }
};

// glTF 2.0 metallic-roughness. For OBJ/FBX, separate metallic / roughness maps may be used
// instead of a packed metallic_roughness map (channel selects which component holds it).
struct Material {
    std::string name;
    glm::vec4 base_color_factor{1.0f};
    float metallic_factor = 1.0f;
    float roughness_factor = 1.0f;
    glm::vec3 emissive_factor{0.0f};
    float emissive_strength = 1.0f;  // KHR_materials_emissive_strength
    float normal_scale = 1.0f;
    float occlusion_strength = 1.0f;
    AlphaMode alpha_mode = AlphaMode::Opaque;
    float alpha_cutoff = 0.5f;
    bool double_sided = false;

    TextureSlot base_color;          // sRGB, rgba
    TextureSlot metallic_roughness;  // linear, G = roughness, B = metallic (glTF packing)
    TextureSlot metallic;            // linear, separate map (channel metallic_channel)
    TextureSlot roughness;           // linear, separate map (channel roughness_channel)
    int metallic_channel = 0, roughness_channel = 0;
    TextureSlot normal;     // linear, tangent space
    TextureSlot occlusion;  // linear, R
    TextureSlot emissive;   // sRGB

    ShadingModel shading = ShadingModel::MetallicRoughness;
    // Specular-glossiness (shading == SpecularGlossiness): base_color_factor and base_color hold
    // diffuseFactor and diffuseTexture; F0 = specular_factor × texture rgb, roughness =
    // 1 − glossiness_factor × texture alpha, metallic unused (0).
    glm::vec3 specular_factor{1.0f};
    float glossiness_factor = 1.0f;
    TextureSlot specular_glossiness;  // rgb sRGB specular colour, alpha linear glossiness

    // Layered glTF extensions, with the extensions' defaults (which shade as plain
    // metallic-roughness). The shaders compile each lobe only for the draws whose material
    // uses it (uses_specular_ext(), uses_clearcoat(), uses_sheen()).
    // KHR_materials_ior: F0 of the dielectric = ((ior − 1) / (ior + 1))² (0.04 at 1.5); also the
    // clearcoat's F0.
    float ior = 1.5f;
    // KHR_materials_specular: specularFactor × texture A weights the dielectric's Fresnel (F0 and
    // F90); specularColorFactor × texture rgb tints its F0 (clamped to 1).
    float specular_strength = 1.0f;
    glm::vec3 specular_color{1.0f};
    TextureSlot specular_texture;        // linear, A
    TextureSlot specular_color_texture;  // sRGB, rgb
    // KHR_materials_clearcoat: a second GGX lobe over the base, with its own roughness and normal.
    float clearcoat_factor = 0.0f;
    float clearcoat_roughness = 0.0f;
    float clearcoat_normal_scale = 1.0f;
    TextureSlot clearcoat_texture;            // linear, R
    TextureSlot clearcoat_roughness_texture;  // linear, G
    TextureSlot clearcoat_normal_texture;     // linear, tangent space
    // KHR_materials_sheen: a Charlie (velvet) lobe; sheen colour 0 turns it off.
    glm::vec3 sheen_color{0.0f};
    float sheen_roughness = 0.0f;
    TextureSlot sheen_color_texture;      // sRGB, rgb
    TextureSlot sheen_roughness_texture;  // linear, A
    // KHR_materials_transmission: the fraction of light the dielectric lets through (the opaque
    // scene behind, refracted); 0 = opaque as without it.
    float transmission_factor = 0.0f;
    TextureSlot transmission_texture;  // linear, R
    // KHR_materials_volume: thickness 0 = thin-walled (no refraction offset, no absorption);
    // else the volume's thickness in the mesh's units (× the node's scale) and Beer–Lambert
    // absorption: colour = attenuation_color^(distance / attenuation_distance).
    float thickness_factor = 0.0f;
    TextureSlot thickness_texture;                                        // linear, G
    float attenuation_distance = std::numeric_limits<float>::infinity();  // inf = no absorption
    glm::vec3 attenuation_color{1.0f};
    // KHR_materials_iridescence: a thin film (Belcour & Barla 2017) over the base whose
    // interference Fresnel replaces the specular lobes' F, weighted by iridescence_factor × texture
    // R (0 turns it off); film ior, thickness in nm: thickness_max without a thickness texture,
    // else mix(min, max, texture G).
    float iridescence_factor = 0.0f;
    float iridescence_ior = 1.3f;
    float iridescence_thickness_min = 100.0f;
    float iridescence_thickness_max = 400.0f;
    TextureSlot iridescence_texture;            // linear, R
    TextureSlot iridescence_thickness_texture;  // linear, G
    // KHR_materials_anisotropy: the specular lobe's roughness stretched along a direction of the
    // tangent plane (the tangent turned by anisotropy_rotation radians, counter-clockwise towards
    // the bitangent, then by the texture's rg) by anisotropy_strength × texture B (0 = isotropic).
    float anisotropy_strength = 0.0f;
    float anisotropy_rotation = 0.0f;
    TextureSlot anisotropy_texture;  // linear: rg direction (in [-1, 1] as 2x - 1), b strength

    // Whether the lobes differ from plain metallic-roughness (so the draw needs their variant).
    bool uses_specular_ext() const;
    bool uses_clearcoat() const;
    bool uses_sheen() const;
    bool uses_iridescence() const;
    bool uses_anisotropy() const;
    // Whether the draw refracts the opaque scene (transmission factor or map; the panel's edits
    // of a material with the extension keep it in the transmissive set).
    bool uses_transmission() const;
};

// KHR_materials_variants: a named set of material choices. A mesh whose glTF primitive maps the
// variant to a material lists it in MeshData::variant_materials.
struct MaterialVariant {
    std::string name;
};

// A KHR_lights_punctual light. Units as the extension defines them: directional intensity in lux
// (lm/m²), point and spot intensity in candela (lm/sr). `direction` is where the light travels
// (from the light towards the scene), world space, normalized; unused by point lights.
// `position` (world space) is unused by directional lights.
enum class LightType : std::uint8_t { Directional, Point, Spot };
const char* light_type_name(LightType type);  // "directional", "point", "spot"

struct Light {
    std::string name;
    LightType type = LightType::Directional;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0, -1, 0};
    glm::vec3 color{1.0f};
    float intensity = 3.0f;
    // Point and spot: distance where the light reaches zero (the window the extension recommends,
    // clamp(1 - (d/range)^4, 0, 1) over inverse-square falloff, as shaders/common/lights.glsl
    // computes it); 0 = unlimited (inverse square only).
    float range = 0.0f;
    // Spot: cone angles from the axis in radians, 0 <= inner < outer <= pi/2 (glTF defaults).
    float inner_cone_angle = 0.0f;
    float outer_cone_angle = 0.7853981634f;
    bool casts_shadow = true;
    // Directional casters: how many cascaded shadow maps split the view's depth (1..4; 1 = one
    // map fitted to the view up to ShadowDepth's shadow_distance). Each cascade is an element of
    // the host's "shadow_lights" set (passes/shadow_sets.h), a layer of the shadow array.
    int shadow_cascades = 1;
};
inline constexpr int kMaxShadowCascades = 4;
// The old name, from when Facet had only directional lights.
using DirectionalLight = Light;

struct Camera {
    std::string name;
    glm::vec3 position{0, 0, 5};
    glm::vec3 target{0, 0, 0};
    glm::vec3 up{0, 1, 0};
    float yfov = glm::radians(45.0f);  // radians
    float znear = 0.1f, zfar = 100.0f;
    // The file's aspectRatio, a hint for the output size. projection() always uses the
    // viewport's aspect with yfov vertical, so an image is never stretched.
    std::optional<float> aspect;
    glm::mat4 view() const;
    glm::mat4 projection(float viewport_aspect) const;
    glm::vec3 forward() const;  // normalized target - position
};

struct Scene {
    std::string source;  // file it came from, or "<built-in>"
    std::vector<MeshData> meshes;
    std::vector<MeshInstance> instances;
    std::vector<Material> materials;
    std::vector<TextureData> textures;
    std::vector<Light> lights;
    std::vector<Camera> cameras;
    std::vector<MaterialVariant> variants;  // KHR_materials_variants, in file order
    int variant = -1;  // the variant drawn (GpuScene applies it), -1 = the default materials
    Bounds bounds;     // world space, over all instances
    // Non-fatal problems met while importing (missing textures, ignored lights...), each also
    // logged once as a warning.
    std::vector<std::string> warnings;
    // What the file uses, one entry per name (core/scene/ignored_features.h): the ignored and
    // partly supported ones are each warned about once and named in the summary line.
    std::vector<FileFeature> features;
    // Facet's stand-ins for what the file lacks (core/scene/import.h): cameras[0] is the framing
    // view (core/scene/framing.h; the app refits it to the output's aspect), lights are
    // default_lights() (the app adds the neutral environment). False for the built-in scene, whose
    // camera and lights are part of its design.
    bool uses_default_camera = false;
    bool uses_default_lights = false;

    void update_bounds();
    std::size_t triangle_count() const;
    int shadow_light_count() const;
    // Scene lights that cast shadows, in order: the i-th shadow pass instance renders light
    // shadow_light_indices()[i].
    std::vector<int> shadow_light_indices() const;
    // The material mesh `mesh` draws with under variant `variant` (-1: the default materials).
    int mesh_material(int mesh, int variant) const;
    // Index of the variant named `name`, -1 if there is none.
    int find_variant(const std::string& name) const;
    // World-space bounds of one instance (its mesh's local bounds under its transform).
    Bounds instance_bounds(const MeshInstance& instance) const;
};

// Local bounds of a mesh from its vertices.
Bounds compute_bounds(const std::vector<Vertex>& vertices);
// The mean of the positions `mesh.indices` name, an index counted each time it is used (the
// Khronos glTF Sample Renderer's primitive centroid); the bounds' centre when there are no
// indices or an index is out of range, the origin for an empty mesh.
glm::vec3 mesh_centroid(const MeshData& mesh);
// Bounds b under an affine transform (the box around the 8 transformed corners).
Bounds transform_bounds(const Bounds& b, const glm::mat4& m);

// Lights and camera that frame a scene with none of its own (the seed's key + fill set-up).
std::vector<Light> default_lights();
// Orbit camera around bounds: yaw/pitch in degrees (yaw 0 looks along -Z from +Z), distance in
// bounding-sphere radii; near/far fitted to the bounds.
Camera orbit_camera(const Bounds& bounds, float yaw_deg, float pitch_deg, float distance_radii,
                    float yfov_rad = glm::radians(45.0f));
// A light from azimuth (degrees about +Y, 0 = arriving from +Z, 90 = from +X) and elevation
// (degrees above the horizon), as `facet render --light` describes it.
Light light_from_angles(float azimuth_deg, float elevation_deg, float lux,
                        glm::vec3 color = glm::vec3(1.0f));

}  // namespace facet
