// Scene import through Assimp. glTF materials follow the metallic-roughness spec (with the JSON
// side-reader filling in what Assimp 5.2.5 lacks); OBJ / FBX materials get the legacy mapping
// that makes a Sketchfab download work: map_Kd → albedo, map_Bump / norm → normal, map_Ks →
// metallic, and unreferenced sibling maps picked up by file name.
#include <assimp/GltfMaterial.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <span>

#include "core/log.h"
#include "core/scene/assimp_lights.h"
#include "core/scene/assimp_safe_io.h"
#include "core/scene/framing.h"
#include "core/scene/gltf_assimp_input.h"
#include "core/scene/gltf_features.h"
#include "core/scene/gltf_geometry.h"
#include "core/scene/gltf_json.h"
#include "core/scene/import.h"
#include "core/scene/legacy_maps.h"
#include "core/scene/tangents.h"
#include "core/scene/texture_set.h"

#include "core/text.h"

namespace facet {
namespace {

constexpr unsigned kAssimpFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_SortByPType | aiProcess_GenSmoothNormals |
                                  aiProcess_ValidateDataStructure;

glm::mat4 to_glm(const aiMatrix4x4& m) {
    // Assimp is row-major (a1..a4 is the first row); glm is column-major.
    return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                     m.b4, m.c4, m.d4);
}

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

struct Context {
    std::string name;           // for messages: the file path or "<memory>.ext"
    std::filesystem::path dir;  // the model's folder (empty from memory)
    bool gltf = false;
    const ImportOptions* options = nullptr;
    const aiScene* ai = nullptr;
    const GltfInfo* gltf_info = nullptr;
    const GltfGeometry* gltf_geometry = nullptr;  // glTF: the meshes, read by Facet (not Assimp)
    Scene scene;
    TextureSet textures;
    std::vector<int> material_remap;           // Assimp material → scene material (-1 unused)
    std::vector<int> mesh_source;              // scene mesh → Assimp mesh index
    std::span<const std::uint8_t> file_bytes;  // the .gltf / .glb itself (a .glb's BIN chunk)
};

// ---- textures ------------------------------------------------------------------------------

// The image behind an Assimp texture reference: embedded ("*0" or an embedded file name) or a
// file beside the model. -1 when there is nothing to load.
int texture_source(Context& cx, const aiString& ref) {
    const std::string s = ref.C_Str();
    if (s.empty()) return -1;
    if (const aiTexture* t = cx.ai->GetEmbeddedTexture(ref.C_Str())) {
        const std::string key = "<embedded " + s + ">";
        if (t->mHeight == 0) {
            const auto* p = reinterpret_cast<const std::uint8_t*>(t->pcData);
            return cx.textures.add_encoded(key, std::vector<std::uint8_t>(p, p + t->mWidth));
        }
        Image img;
        img.width = int(t->mWidth);
        img.height = int(t->mHeight);
        img.channels = 4;
        img.u8.resize(img.pixel_count() * 4);
        for (std::size_t i = 0; i < img.pixel_count(); ++i) {
            const aiTexel& x = t->pcData[i];
            img.u8[4 * i] = x.r;
            img.u8[4 * i + 1] = x.g;
            img.u8[4 * i + 2] = x.b;
            img.u8[4 * i + 3] = x.a;
        }
        return cx.textures.add_decoded(key, std::move(img));
    }
    if (s[0] == '*') return cx.textures.add_encoded("<embedded " + s + " (missing)>", {});
    if (cx.dir.empty()) return cx.textures.add_file(std::filesystem::u8path(s));
    return cx.textures.add_file(resolve_texture_path(cx.dir, s));
}

bool slot_srgb(const Context& cx, MapSlot slot) {
    auto it = cx.options->color_spaces.find(slot);
    if (it == cx.options->color_spaces.end() || it->second == ColorSpace::Auto)
        return map_slot_is_color(slot);
    return it->second == ColorSpace::Srgb;
}

TextureSlot Material::*slot_member(MapSlot slot) {
    switch (slot) {
    case MapSlot::Albedo:
        return &Material::base_color;
    case MapSlot::Normal:
        return &Material::normal;
    case MapSlot::Metallic:
        return &Material::metallic;
    case MapSlot::Roughness:
        return &Material::roughness;
    case MapSlot::Ao:
        return &Material::occlusion;
    case MapSlot::Emissive:
        return &Material::emissive;
    case MapSlot::MetallicRoughness:
        return &Material::metallic_roughness;
    case MapSlot::SpecularGlossiness:
        return &Material::specular_glossiness;
    case MapSlot::Specular:
        return &Material::specular_texture;
    case MapSlot::SpecularColor:
        return &Material::specular_color_texture;
    case MapSlot::Clearcoat:
        return &Material::clearcoat_texture;
    case MapSlot::ClearcoatRoughness:
        return &Material::clearcoat_roughness_texture;
    case MapSlot::ClearcoatNormal:
        return &Material::clearcoat_normal_texture;
    case MapSlot::SheenColor:
        return &Material::sheen_color_texture;
    case MapSlot::SheenRoughness:
        return &Material::sheen_roughness_texture;
    case MapSlot::Transmission:
        return &Material::transmission_texture;
    case MapSlot::Thickness:
        return &Material::thickness_texture;
    case MapSlot::Iridescence:
        return &Material::iridescence_texture;
    case MapSlot::IridescenceThickness:
        return &Material::iridescence_thickness_texture;
    case MapSlot::Anisotropy:
        return &Material::anisotropy_texture;
    }
    return &Material::base_color;
}

void bind(Context& cx, int material, MapSlot slot, int source, int uv_set, const char* why,
          bool strict = false, bool normal_from_bump = false) {
    if (source < 0) return;
    Material& m = cx.scene.materials[std::size_t(material)];
    TextureSlot& ts = m.*slot_member(slot);
    ts.uv_set = std::clamp(uv_set, 0, 1);
    TextureSet::Use u;
    u.source = source;
    u.material = material;
    u.slot = slot_member(slot);
    u.srgb = slot_srgb(cx, slot);
    u.strict = strict || cx.options->strict_textures;
    u.normal_from_bump = normal_from_bump;
    u.material_name = m.name;
    u.slot_name = map_slot_name(slot);
    const std::string msg =
        log::format("material '{}': {} <- {} ({}, {})", m.name, u.slot_name,
                    cx.textures.source_name(source), u.srgb ? "sRGB" : "linear", why);
    if (cx.gltf)
        log::debug("{}", msg);
    else
        log::info("{}", msg);
    cx.textures.use(std::move(u));
}

// The first texture of `type` (path + uv set), if any.
bool get_texture(const aiMaterial* am, aiTextureType type, aiString& path, int& uv) {
    if (am->GetTextureCount(type) == 0) return false;
    unsigned int uvindex = 0;
    if (am->GetTexture(type, 0, &path, nullptr, &uvindex) != AI_SUCCESS || path.length == 0)
        return false;
    int src = int(uvindex);
    if (am->Get(AI_MATKEY_UVWSRC(type, 0), src) != AI_SUCCESS) src = int(uvindex);
    uv = src;
    return true;
}

// ---- materials -----------------------------------------------------------------------------

// The JSON index of Assimp's glTF material `ai_index` (see GltfInfo::assimp_material_order),
// checked against the names; -1 (with a warning) if it cannot be told.
int gltf_json_material(Context& cx, const aiMaterial* am, int ai_index) {
    const GltfInfo* gi = cx.gltf_info;
    if (!gi || ai_index < 0) return -1;
    const std::string name = am->GetName().C_Str();
    if (std::size_t(ai_index) < gi->assimp_material_order.size()) {
        const int j = gi->assimp_material_order[std::size_t(ai_index)];
        if (name.empty() || gi->material_names[std::size_t(j)] == name) return j;
    } else if (std::size_t(ai_index) == gi->assimp_material_order.size()) {
        return -1;  // Assimp's own default material (primitives without one)
    }
    // Unexpected order: fall back to a unique name.
    int found = -1;
    for (std::size_t j = 0; j < gi->material_names.size(); ++j)
        if (!name.empty() && gi->material_names[j] == name) found = found == -1 ? int(j) : -2;
    if (found >= 0) return found;
    const std::string msg =
        log::format("{}: material '{}': cannot match it to the glTF JSON; emissive "
                    "strength and texture transforms ignored",
                    cx.name, name);
    log::warn("{}", msg);
    cx.scene.warnings.push_back(msg);
    return -1;
}

void layered_material(Context& cx, int index, const GltfMaterialInfo& gi, int json_index);

void gltf_material(Context& cx, int index, const aiMaterial* am, int ai_index) {
    Material& m = cx.scene.materials[std::size_t(index)];
    aiColor4D c4;
    if (am->Get(AI_MATKEY_BASE_COLOR, c4) == AI_SUCCESS ||
        am->Get(AI_MATKEY_COLOR_DIFFUSE, c4) == AI_SUCCESS)
        m.base_color_factor = glm::vec4(c4.r, c4.g, c4.b, c4.a);
    float f;
    if (am->Get(AI_MATKEY_METALLIC_FACTOR, f) == AI_SUCCESS) m.metallic_factor = f;
    if (am->Get(AI_MATKEY_ROUGHNESS_FACTOR, f) == AI_SUCCESS) m.roughness_factor = f;
    aiColor3D c3;
    if (am->Get(AI_MATKEY_COLOR_EMISSIVE, c3) == AI_SUCCESS)
        m.emissive_factor = glm::vec3(c3.r, c3.g, c3.b);
    if (am->Get(AI_MATKEY_EMISSIVE_INTENSITY, f) == AI_SUCCESS) m.emissive_strength = f;
    int two = 0;
    if (am->Get(AI_MATKEY_TWOSIDED, two) == AI_SUCCESS) m.double_sided = two != 0;
    aiString mode;
    if (am->Get(AI_MATKEY_GLTF_ALPHAMODE, mode) == AI_SUCCESS) {
        const std::string s = mode.C_Str();
        m.alpha_mode = s == "MASK"    ? AlphaMode::Mask
                       : s == "BLEND" ? AlphaMode::Blend
                                      : AlphaMode::Opaque;
    }
    if (am->Get(AI_MATKEY_GLTF_ALPHACUTOFF, f) == AI_SUCCESS) m.alpha_cutoff = f;

    const GltfMaterialInfo* gi = nullptr;
    const int json_index = gltf_json_material(cx, am, ai_index);
    if (json_index >= 0) gi = &cx.gltf_info->materials[std::size_t(json_index)];
    if (gi) m.emissive_strength = gi->emissive_strength;

    auto slot = [&](aiTextureType type, MapSlot s, const GltfTextureRef* ref) {
        aiString path;
        int uv = 0;
        if (!get_texture(am, type, path, uv)) return;
        if (ref && ref->present) uv = ref->tex_coord;
        // The texCoord set → the uv slot the geometry put it in (gltf_geometry.h).
        if (cx.gltf_geometry) uv = gltf_uv_slot(*cx.gltf_geometry, json_index, uv);
        bind(cx, index, s, texture_source(cx, path), uv, "glTF");
        if (ref && ref->present) {
            (m.*slot_member(s)).uv_transform = ref->uv_transform;
            (m.*slot_member(s)).sampler = ref->sampler;
        }
    };
    if (gi && gi->specular_glossiness && !gi->unlit) {
        // KHR_materials_pbrSpecularGlossiness: Assimp 5.2.5 files diffuseTexture as DIFFUSE and
        // specularGlossinessTexture as SPECULAR; the factors come from the JSON. The
        // pbrMetallicRoughness fallback the file may also carry is not drawn.
        m.shading = ShadingModel::SpecularGlossiness;
        m.base_color_factor = gi->diffuse_factor;
        m.specular_factor = gi->specular_factor;
        m.glossiness_factor = gi->glossiness_factor;
        m.metallic_factor = 0.0f;
        if (gi->diffuse.present) slot(aiTextureType_DIFFUSE, MapSlot::Albedo, &gi->diffuse);
        if (gi->specular_glossiness_texture.present)
            slot(aiTextureType_SPECULAR, MapSlot::SpecularGlossiness,
                 &gi->specular_glossiness_texture);
    } else {
        if (gi && gi->unlit) m.shading = ShadingModel::Unlit;  // KHR_materials_unlit
        slot(aiTextureType_BASE_COLOR, MapSlot::Albedo, gi ? &gi->base_color : nullptr);
        if (!m.base_color.valid() && am->GetTextureCount(aiTextureType_BASE_COLOR) == 0)
            slot(aiTextureType_DIFFUSE, MapSlot::Albedo, gi ? &gi->base_color : nullptr);
        slot(aiTextureType_UNKNOWN, MapSlot::MetallicRoughness,  // glTF packed metallic-roughness
             gi ? &gi->metallic_roughness : nullptr);
    }
    slot(aiTextureType_NORMALS, MapSlot::Normal, gi ? &gi->normal : nullptr);
    slot(aiTextureType_LIGHTMAP, MapSlot::Ao, gi ? &gi->occlusion : nullptr);
    slot(aiTextureType_EMISSIVE, MapSlot::Emissive, gi ? &gi->emissive : nullptr);
    if (am->Get(AI_MATKEY_GLTF_TEXTURE_SCALE(aiTextureType_NORMALS, 0), f) == AI_SUCCESS)
        m.normal_scale = f;
    if (am->Get(AI_MATKEY_GLTF_TEXTURE_STRENGTH(aiTextureType_LIGHTMAP, 0), f) == AI_SUCCESS)
        m.occlusion_strength = f;
    if (gi) layered_material(cx, index, *gi, json_index);
}

void legacy_material(Context& cx, int index, const aiMaterial* am, const SiblingMaps* siblings) {
    Material& m = cx.scene.materials[std::size_t(index)];
    std::vector<std::filesystem::path> known;
    auto take = [&](aiTextureType type, MapSlot s, const char* why, bool from_bump = false) {
        aiString path;
        int uv = 0;
        if ((m.*slot_member(s)).valid() || !get_texture(am, type, path, uv)) return false;
        const int src = texture_source(cx, path);
        bind(cx, index, s, src, uv, why, false, from_bump);
        // Remember the map for sibling matching (file sources only).
        if (path.C_Str()[0] != '*' && !cx.dir.empty())
            known.push_back(resolve_texture_path(cx.dir, path.C_Str()));
        return true;
    };
    // Slots are "valid" only after load(); track which were bound here.
    bool has[7] = {};
    auto mark = [&](MapSlot s, bool b) { has[int(s)] = has[int(s)] || b; };
    mark(MapSlot::Albedo, take(aiTextureType_BASE_COLOR, MapSlot::Albedo, "base colour map"));
    if (!has[int(MapSlot::Albedo)])
        mark(MapSlot::Albedo, take(aiTextureType_DIFFUSE, MapSlot::Albedo, "map_Kd / diffuse"));
    mark(MapSlot::Normal, take(aiTextureType_NORMAL_CAMERA, MapSlot::Normal, "normal map"));
    if (!has[int(MapSlot::Normal)])
        mark(MapSlot::Normal, take(aiTextureType_NORMALS, MapSlot::Normal, "norm / normal map"));
    if (!has[int(MapSlot::Normal)])
        mark(MapSlot::Normal,
             take(aiTextureType_HEIGHT, MapSlot::Normal, "map_Bump as a normal map", true));
    mark(MapSlot::Metallic, take(aiTextureType_METALNESS, MapSlot::Metallic, "metalness map"));
    // Sketchfab's OBJ exports put metallic in map_Ks ("specular.jpg").
    if (!has[int(MapSlot::Metallic)])
        mark(MapSlot::Metallic, take(aiTextureType_SPECULAR, MapSlot::Metallic,
                                     "map_Ks, which Sketchfab uses for metallic"));
    mark(MapSlot::Roughness,
         take(aiTextureType_DIFFUSE_ROUGHNESS, MapSlot::Roughness, "roughness map"));
    mark(MapSlot::Ao, take(aiTextureType_AMBIENT_OCCLUSION, MapSlot::Ao, "occlusion map"));
    if (!has[int(MapSlot::Ao)])
        mark(MapSlot::Ao, take(aiTextureType_LIGHTMAP, MapSlot::Ao, "lightmap as occlusion"));
    mark(MapSlot::Emissive, take(aiTextureType_EMISSION_COLOR, MapSlot::Emissive, "emission map"));
    if (!has[int(MapSlot::Emissive)])
        mark(MapSlot::Emissive,
             take(aiTextureType_EMISSIVE, MapSlot::Emissive, "map_Ke / emissive"));

    if (siblings) {
        const MapSlot order[] = {MapSlot::Albedo,   MapSlot::Normal,    MapSlot::MetallicRoughness,
                                 MapSlot::Metallic, MapSlot::Roughness, MapSlot::Ao,
                                 MapSlot::Emissive};
        for (MapSlot s : order) {
            if (has[int(s)]) continue;
            if (s == MapSlot::MetallicRoughness &&
                (has[int(MapSlot::Metallic)] || has[int(MapSlot::Roughness)]))
                continue;
            if ((s == MapSlot::Metallic || s == MapSlot::Roughness) &&
                has[int(MapSlot::MetallicRoughness)])
                continue;
            if (auto f = siblings->find(s, known)) {
                bind(cx, index, s, cx.textures.add_file(*f), 0,
                     "found beside the model by its name");
                known.push_back(*f);
                has[int(s)] = true;
            }
        }
    }

    // Factors: glTF's neutral values wherever a map is present, else the legacy colours.
    aiColor4D c4;
    aiColor3D c3;
    float opacity = 1.0f;
    am->Get(AI_MATKEY_OPACITY, opacity);
    if (!std::isfinite(opacity)) opacity = 1.0f;
    opacity = std::clamp(opacity, 0.0f, 1.0f);
    if (has[int(MapSlot::Albedo)]) {
        m.base_color_factor = glm::vec4(1, 1, 1, opacity);
    } else if (am->Get(AI_MATKEY_BASE_COLOR, c4) == AI_SUCCESS) {
        m.base_color_factor = glm::vec4(c4.r, c4.g, c4.b, c4.a * opacity);
    } else if (am->Get(AI_MATKEY_COLOR_DIFFUSE, c3) == AI_SUCCESS) {
        m.base_color_factor = glm::vec4(c3.r, c3.g, c3.b, opacity);
    }
    float f;
    const bool has_mr = has[int(MapSlot::MetallicRoughness)];
    if (has[int(MapSlot::Metallic)] || has_mr)
        m.metallic_factor = 1.0f;
    else
        m.metallic_factor = am->Get(AI_MATKEY_METALLIC_FACTOR, f) == AI_SUCCESS ? f : 0.0f;
    if (has[int(MapSlot::Roughness)] || has_mr) {
        m.roughness_factor = 1.0f;
    } else if (am->Get(AI_MATKEY_ROUGHNESS_FACTOR, f) == AI_SUCCESS) {
        m.roughness_factor = f;
    } else if (float ns = 0.0f; am->Get(AI_MATKEY_SHININESS, ns) == AI_SUCCESS && ns > 0.0f) {
        m.roughness_factor = std::sqrt(2.0f / (ns + 2.0f));  // Blinn-Phong exponent → GGX roughness
    } else {
        m.roughness_factor = 1.0f;
    }
    if (am->Get(AI_MATKEY_COLOR_EMISSIVE, c3) == AI_SUCCESS)
        m.emissive_factor = glm::vec3(c3.r, c3.g, c3.b);
    if (has[int(MapSlot::Emissive)] && m.emissive_factor == glm::vec3(0.0f))
        m.emissive_factor = glm::vec3(1.0f);
    if (am->Get(AI_MATKEY_EMISSIVE_INTENSITY, f) == AI_SUCCESS && f > 0.0f) m.emissive_strength = f;
    int two = 0;
    if (am->Get(AI_MATKEY_TWOSIDED, two) == AI_SUCCESS) m.double_sided = two != 0;
    if (opacity < 1.0f)
        m.alpha_mode = AlphaMode::Blend;
    else if (am->GetTextureCount(aiTextureType_OPACITY) > 0)
        m.alpha_mode = AlphaMode::Mask;
    for (auto& v : {&m.metallic_factor, &m.roughness_factor})
        *v = std::isfinite(*v) ? std::clamp(*v, 0.0f, 1.0f) : 1.0f;
}

void apply_overrides(Context& cx) {
    for (const auto& [slot, path] : cx.options->map_overrides) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec))
            throw SceneError(log::format("--map {}={}: {}", map_slot_name(slot), path.string(),
                                         std::filesystem::exists(path, ec) ? "not a regular file"
                                                                           : "file not found"));
        const int src = cx.textures.add_file(path);
        for (std::size_t i = 0; i < cx.scene.materials.size(); ++i) {
            Material& m = cx.scene.materials[i];
            // An override replaces the map and resets its factor to glTF's neutral value.
            switch (slot) {
            case MapSlot::Albedo:
                m.base_color_factor = glm::vec4(1, 1, 1, m.base_color_factor.a);
                break;
            case MapSlot::Metallic:
                m.metallic_factor = 1.0f;
                break;
            case MapSlot::Roughness:
                m.roughness_factor = 1.0f;
                break;
            case MapSlot::MetallicRoughness:
                m.metallic_factor = m.roughness_factor = 1.0f;
                m.metallic = m.roughness = TextureSlot{};
                break;
            case MapSlot::Emissive:
                m.emissive_factor = glm::vec3(1.0f);
                break;
            default:
                break;
            }
            (m.*slot_member(slot)) = TextureSlot{};
            bind(cx, int(i), slot, src, 0, "--map override", true);
        }
    }
}

// ---- KHR_materials_variants ------------------------------------------------------------------

// Standard base64 (a data: uri's payload); empty on a character outside the alphabet.
std::vector<std::uint8_t> base64_decode(std::string_view in) {
    std::vector<std::uint8_t> out;
    std::uint32_t acc = 0;
    int bits = 0;
    for (char c : in) {
        int v;
        if (c >= 'A' && c <= 'Z')
            v = c - 'A';
        else if (c >= 'a' && c <= 'z')
            v = c - 'a' + 26;
        else if (c >= '0' && c <= '9')
            v = c - '0' + 52;
        else if (c == '+' || c == '-')
            v = 62;
        else if (c == '/' || c == '_')
            v = 63;
        else if (c == '=' || c == '\n' || c == '\r')
            continue;
        else
            return {};
        acc = (acc << 6) | std::uint32_t(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(std::uint8_t((acc >> bits) & 0xFF));
        }
    }
    return out;
}

std::vector<std::uint8_t> data_uri_bytes(const std::string& uri) {
    const auto comma = uri.find(',');
    if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos) return {};
    return base64_decode(std::string_view(uri).substr(comma + 1));
}

// The texture source for a glTF image that Assimp did not load (only a variant uses it): a file
// beside the model, a data: uri, or a slice of a buffer (a .glb's BIN chunk, a .bin file, a data:
// uri). -1 when there is none.
int json_image_source(Context& cx, int image) {
    const GltfInfo& gi = *cx.gltf_info;
    if (image < 0 || std::size_t(image) >= gi.images.size()) return -1;
    const GltfImage& im = gi.images[std::size_t(image)];
    const std::string key = log::format("<image {}>", image);
    if (!im.uri.empty()) {
        if (im.uri.rfind("data:", 0) == 0)
            return cx.textures.add_encoded(key, data_uri_bytes(im.uri));
        if (cx.dir.empty()) return cx.textures.add_encoded(key + " (no folder to resolve it)", {});
        return cx.textures.add_file(resolve_texture_path(cx.dir, im.uri));
    }
    if (im.buffer < 0 || std::size_t(im.buffer) >= gi.buffer_uris.size()) return -1;
    const std::string& buri = gi.buffer_uris[std::size_t(im.buffer)];
    std::vector<std::uint8_t> buffer;
    std::uint64_t base = 0;
    std::span<const std::uint8_t> bytes;
    if (buri.empty()) {  // a .glb's BIN chunk (the validation checked its size)
        bytes = cx.file_bytes;
        base = gi.glb_bin_offset;
    } else if (buri.rfind("data:", 0) == 0) {
        buffer = data_uri_bytes(buri);
        bytes = buffer;
    } else if (!cx.dir.empty()) {
        std::ifstream in(cx.dir / std::filesystem::u8path(buri), std::ios::binary);
        buffer.assign(std::istreambuf_iterator<char>(in), {});
        bytes = buffer;
    }
    if (base + im.offset + im.length > bytes.size())
        return cx.textures.add_encoded(key + " (buffer too short)", {});
    const auto* p = bytes.data() + base + im.offset;
    return cx.textures.add_encoded(key, std::vector<std::uint8_t>(p, p + im.length));
}

// KHR_materials_ior, _specular, _clearcoat, _sheen, _transmission, _volume, _iridescence,
// _anisotropy: factors and textures from the JSON (Assimp 5.2.5 reads only part of them, and files
// no texture transform or sampler with them).
void layered_material(Context& cx, int index, const GltfMaterialInfo& gi, int json_index) {
    {
        Material& m = cx.scene.materials[std::size_t(index)];
        m.ior = gi.ior;
        m.specular_strength = gi.specular_strength;
        m.specular_color = gi.specular_color;
        m.clearcoat_factor = gi.clearcoat_factor;
        m.clearcoat_roughness = gi.clearcoat_roughness;
        m.clearcoat_normal_scale = gi.clearcoat_normal_scale;
        m.sheen_color = gi.sheen_color;
        m.sheen_roughness = gi.sheen_roughness;
        m.transmission_factor = gi.transmission_factor;
        m.thickness_factor = gi.thickness_factor;
        m.attenuation_distance = gi.attenuation_distance;
        m.attenuation_color = gi.attenuation_color;
        m.iridescence_factor = gi.iridescence_factor;
        m.iridescence_ior = gi.iridescence_ior;
        m.iridescence_thickness_min = gi.iridescence_thickness_min;
        m.iridescence_thickness_max = gi.iridescence_thickness_max;
        m.anisotropy_strength = gi.anisotropy_strength;
        m.anisotropy_rotation = gi.anisotropy_rotation;
    }
    auto slot = [&](const GltfTextureRef& ref, MapSlot s) {
        if (!ref.present || ref.image < 0) return;
        const int uv = cx.gltf_geometry ? gltf_uv_slot(*cx.gltf_geometry, json_index, ref.tex_coord)
                                        : ref.tex_coord;
        bind(cx, index, s, json_image_source(cx, ref.image), uv, "glTF");
        TextureSlot& ts = cx.scene.materials[std::size_t(index)].*slot_member(s);
        ts.uv_transform = ref.uv_transform;
        ts.sampler = ref.sampler;
    };
    slot(gi.specular_texture, MapSlot::Specular);
    slot(gi.specular_color_texture, MapSlot::SpecularColor);
    slot(gi.clearcoat_texture, MapSlot::Clearcoat);
    slot(gi.clearcoat_roughness_texture, MapSlot::ClearcoatRoughness);
    slot(gi.clearcoat_normal_texture, MapSlot::ClearcoatNormal);
    slot(gi.sheen_color_texture, MapSlot::SheenColor);
    slot(gi.sheen_roughness_texture, MapSlot::SheenRoughness);
    slot(gi.transmission_texture, MapSlot::Transmission);
    slot(gi.thickness_texture, MapSlot::Thickness);
    slot(gi.iridescence_texture, MapSlot::Iridescence);
    slot(gi.iridescence_thickness_texture, MapSlot::IridescenceThickness);
    slot(gi.anisotropy_texture, MapSlot::Anisotropy);
}

// A scene material built from the JSON alone, for a glTF material only a variant names.
int json_material(Context& cx, int json_index) {
    const GltfMaterialInfo& gi = cx.gltf_info->materials[std::size_t(json_index)];
    const int index = int(cx.scene.materials.size());
    Material& m = cx.scene.materials.emplace_back();
    m.name = gi.name.empty() ? log::format("material {}", json_index) : gi.name;
    m.base_color_factor = gi.base_color_factor;
    m.metallic_factor = gi.metallic_factor;
    m.roughness_factor = gi.roughness_factor;
    m.emissive_factor = gi.emissive_factor;
    m.emissive_strength = gi.emissive_strength;
    m.normal_scale = gi.normal_scale;
    m.occlusion_strength = gi.occlusion_strength;
    m.alpha_mode = gi.alpha_mode;
    m.alpha_cutoff = gi.alpha_cutoff;
    m.double_sided = gi.double_sided;
    auto slot = [&](const GltfTextureRef& ref, MapSlot s) {
        if (!ref.present) return;
        bind(cx, index, s, json_image_source(cx, ref.image), ref.tex_coord, "glTF (variant)");
        Material& mm = cx.scene.materials[std::size_t(index)];
        (mm.*slot_member(s)).uv_transform = ref.uv_transform;
        (mm.*slot_member(s)).sampler = ref.sampler;
    };
    if (gi.specular_glossiness && !gi.unlit) {
        m.shading = ShadingModel::SpecularGlossiness;
        m.base_color_factor = gi.diffuse_factor;
        m.specular_factor = gi.specular_factor;
        m.glossiness_factor = gi.glossiness_factor;
        m.metallic_factor = 0.0f;
        slot(gi.diffuse, MapSlot::Albedo);
        slot(gi.specular_glossiness_texture, MapSlot::SpecularGlossiness);
    } else {
        if (gi.unlit) m.shading = ShadingModel::Unlit;
        slot(gi.base_color, MapSlot::Albedo);
        slot(gi.metallic_roughness, MapSlot::MetallicRoughness);
    }
    slot(gi.normal, MapSlot::Normal);
    slot(gi.occlusion, MapSlot::Ao);
    slot(gi.emissive, MapSlot::Emissive);
    layered_material(cx, index, gi, json_index);
    return index;
}

// Scene::variants and MeshData::variant_materials from the JSON's mappings; materials that no
// primitive uses by default (so Assimp did not load them) are built from the JSON.
void convert_variants(Context& cx) {
    const GltfInfo* gi = cx.gltf_info;
    if (!gi || gi->variant_names.empty()) return;
    for (const auto& n : gi->variant_names)
        cx.scene.variants.push_back({n});
    // JSON material → scene material, for those Assimp loaded.
    std::map<int, int> scene_of;
    for (std::size_t k = 0; k < cx.material_remap.size() && k < gi->assimp_material_order.size();
         ++k)
        if (cx.material_remap[k] >= 0)
            scene_of[gi->assimp_material_order[k]] = cx.material_remap[k];
    // A mesh's JSON material per variant → scene materials (built from the JSON when needed).
    auto set_variant_materials = [&](MeshData& mesh, const std::vector<int>& mapping) {
        std::vector<int> out(mapping.size(), -1);
        bool any = false;
        for (std::size_t v = 0; v < mapping.size(); ++v) {
            if (mapping[v] < 0) continue;
            auto it = scene_of.find(mapping[v]);
            if (it == scene_of.end())
                it = scene_of.emplace(mapping[v], json_material(cx, mapping[v])).first;
            out[v] = it->second;
            any = true;
        }
        if (any) mesh.variant_materials = std::move(out);
    };
    // glTF geometry read by Facet (gltf_geometry.h): each scene mesh knows its primitive.
    if (cx.gltf_geometry) {
        std::map<std::pair<int, int>, std::size_t> entry;
        for (std::size_t k = 0; k < gi->assimp_primitives.size(); ++k)
            entry.emplace(gi->assimp_primitives[k], k);
        const auto& prims = cx.gltf_geometry->primitive;
        for (std::size_t i = 0; i < cx.scene.meshes.size() && i < prims.size(); ++i) {
            const auto e = entry.find(prims[i]);
            if (e == entry.end() || e->second >= gi->assimp_mesh_variants.size()) continue;
            const auto& mapping = gi->assimp_mesh_variants[e->second];
            set_variant_materials(cx.scene.meshes[i], mapping);
        }
        return;
    }
    if (gi->assimp_mesh_variants.size() != cx.ai->mNumMeshes) {
        const std::string msg =
            log::format("{}: KHR_materials_variants: cannot match Assimp's {} meshes to the "
                        "file's {} primitives; only the default materials are shown",
                        cx.name, cx.ai->mNumMeshes, gi->assimp_mesh_variants.size());
        log::warn("{}", msg);
        cx.scene.warnings.push_back(msg);
        return;
    }
    for (std::size_t i = 0; i < cx.scene.meshes.size(); ++i) {
        const auto& mapping = gi->assimp_mesh_variants[std::size_t(cx.mesh_source[i])];
        set_variant_materials(cx.scene.meshes[i], mapping);
    }
}

// ---- geometry ------------------------------------------------------------------------------

// Whether Assimp's mesh `ai_index` came from a glTF COLOR_0 VEC3 accessor, whose alpha Assimp
// 5.2.5 leaves 0 (its ExtractData copies 3 components into a zeroed aiColor4D) instead of 1.
bool gltf_color_is_vec3(const Context& cx, unsigned ai_index) {
    const GltfInfo* gi = cx.gltf_info;
    if (!gi) return false;
    const auto& v = gi->assimp_mesh_color_vec3;
    // A replay that does not match Assimp's mesh count cannot be trusted per mesh: leave alpha
    // as Assimp gives it rather than guess.
    if (v.size() == cx.ai->mNumMeshes) return ai_index < v.size() && v[ai_index];
    return false;
}

MeshData convert_mesh(Context& cx, const aiMesh* am, unsigned ai_index) {
    MeshData mesh;
    mesh.name = am->mName.C_Str();
    const bool normals = am->HasNormals();
    const bool file_tangents = cx.gltf && am->HasTangentsAndBitangents() && normals &&
                               !cx.options->generate_tangents && !cx.options->flip_v;
    mesh.vertices.resize(am->mNumVertices);
    for (unsigned i = 0; i < am->mNumVertices; ++i) {
        Vertex& v = mesh.vertices[i];
        const aiVector3D& p = am->mVertices[i];
        v.position = glm::vec3(p.x, p.y, p.z);
        if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) ||
            !std::isfinite(v.position.z))
            v.position = glm::vec3(0.0f);
        if (normals)
            v.normal = glm::vec3(am->mNormals[i].x, am->mNormals[i].y, am->mNormals[i].z);
        else
            v.normal = glm::vec3(0.0f);  // repaired below from the faces
        // Assimp's uv origin is bottom-left; Facet's (glTF's) is top-left.
        for (int set = 0; set < 2; ++set) {
            if (!am->HasTextureCoords(unsigned(set))) continue;
            const aiVector3D& t = am->mTextureCoords[set][i];
            glm::vec2 uv(t.x, 1.0f - t.y);
            if (cx.options->flip_v) uv.y = 1.0f - uv.y;
            if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) uv = glm::vec2(0.0f);
            (set == 0 ? v.uv0 : v.uv1) = uv;
        }
        if (!am->HasTextureCoords(1)) v.uv1 = v.uv0;
        if (file_tangents) {
            const glm::vec3 t(am->mTangents[i].x, am->mTangents[i].y, am->mTangents[i].z);
            const glm::vec3 b(am->mBitangents[i].x, am->mBitangents[i].y, am->mBitangents[i].z);
            // Assimp stores B = cross(N, T) * w; recover glTF's w.
            const float w = glm::dot(glm::cross(v.normal, t), b) < 0.0f ? -1.0f : 1.0f;
            v.tangent = glm::vec4(t, w);
        }
    }
    if (am->HasVertexColors(0)) {
        // glTF COLOR_0 (Assimp normalizes integer types to float), OBJ/FBX vertex colours.
        const bool opaque = gltf_color_is_vec3(cx, ai_index);
        mesh.colors.resize(am->mNumVertices);
        for (unsigned i = 0; i < am->mNumVertices; ++i) {
            const aiColor4D& c = am->mColors[0][i];
            glm::vec4 v(c.r, c.g, c.b, c.a);
            for (int k = 0; k < 4; ++k)
                v[k] = std::isfinite(v[k]) ? std::max(v[k], 0.0f) : 1.0f;
            if (opaque) v.a = 1.0f;
            mesh.colors[i] = v;
        }
    }
    mesh.indices.reserve(std::size_t(am->mNumFaces) * 3);
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
        const aiFace& face = am->mFaces[f];
        if (face.mNumIndices != 3) continue;
        if (face.mIndices[0] >= am->mNumVertices || face.mIndices[1] >= am->mNumVertices ||
            face.mIndices[2] >= am->mNumVertices)
            continue;
        mesh.indices.insert(mesh.indices.end(),
                            {face.mIndices[0], face.mIndices[1], face.mIndices[2]});
    }
    repair_normals(mesh);
    if (file_tangents) {
        repair_tangents(mesh);
    } else {
        // Normal maps read uv set 0 unless a material says otherwise; the frame follows set 0.
        generate_tangents(mesh, 0);
    }
    mesh.local_bounds = compute_bounds(mesh.vertices);
    return mesh;
}

// A world transform the scene can use: non-finite ones become the identity, with a warning.
glm::mat4 checked_world(Context& cx, const glm::mat4& world, const std::string& node) {
    if (finite(world)) return world;
    const std::string msg =
        log::format("{}: node '{}' has a non-finite transform; using identity", cx.name, node);
    log::warn("{}", msg);
    cx.scene.warnings.push_back(msg);
    return glm::mat4(1.0f);
}

// glTF: the meshes Facet read from the file (gltf_geometry.h); Assimp gives only the materials.
// A glTF material index maps to Assimp's by GltfInfo::assimp_material_order (Assimp's default
// material, for primitives without one, comes after the file's).
void convert_gltf_geometry(Context& cx) {
    const aiScene* ai = cx.ai;
    const GltfGeometry& g = *cx.gltf_geometry;
    cx.material_remap.assign(ai->mNumMaterials, -1);
    const auto& order = cx.gltf_info->assimp_material_order;
    std::map<int, unsigned> ai_of_json;
    for (std::size_t k = 0; k < order.size(); ++k)
        ai_of_json.emplace(order[k], unsigned(k));
    int fallback = -1;
    for (const auto& w : g.warnings) {
        log::warn("{}", w);
        cx.scene.warnings.push_back(w);
    }
    auto assimp_index = [&](int json_material) {
        if (json_material < 0) return unsigned(order.size());
        auto it = ai_of_json.find(json_material);
        return it != ai_of_json.end() ? it->second : ai->mNumMaterials;
    };
    for (int j : g.material_order) {
        const unsigned k = assimp_index(j);
        if (k >= ai->mNumMaterials || cx.material_remap[k] >= 0) continue;
        cx.material_remap[k] = int(cx.scene.materials.size());
        Material m;
        m.name = ai->mMaterials[k]->GetName().C_Str();
        if (m.name.empty()) m.name = log::format("material {}", k);
        cx.scene.materials.push_back(m);
    }
    for (MeshData mesh : g.meshes) {
        const unsigned k = assimp_index(mesh.material);
        if (k < ai->mNumMaterials && cx.material_remap[k] >= 0) {
            mesh.material = cx.material_remap[k];
        } else {
            // Not among Assimp's materials (it should be): glTF's default material, said once.
            if (fallback < 0) {
                fallback = int(cx.scene.materials.size());
                cx.scene.materials.push_back(Material{"default"});
                const std::string msg =
                    log::format("{}: material {} of mesh '{}' not found among Assimp's; drawn "
                                "with glTF's default material",
                                cx.name, mesh.material, mesh.name);
                log::warn("{}", msg);
                cx.scene.warnings.push_back(msg);
            }
            mesh.material = fallback;
        }
        cx.scene.meshes.push_back(std::move(mesh));
    }
    for (MeshInstance inst : g.instances) {
        inst.transform = checked_world(cx, inst.transform, inst.node_name);
        cx.scene.instances.push_back(std::move(inst));
    }
}

void convert_geometry(Context& cx) {
    if (cx.gltf_geometry) return convert_gltf_geometry(cx);
    const aiScene* ai = cx.ai;
    std::vector<int> mesh_remap(ai->mNumMeshes, -1);
    cx.material_remap.assign(ai->mNumMaterials, -1);
    // Meshes first (only triangle meshes), materials in order of first use.
    for (unsigned i = 0; i < ai->mNumMeshes; ++i) {
        const aiMesh* am = ai->mMeshes[i];
        if (!am || !(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || am->mNumVertices == 0)
            continue;
        MeshData mesh = convert_mesh(cx, am, i);
        if (mesh.indices.empty()) continue;
        const unsigned mi = am->mMaterialIndex < ai->mNumMaterials ? am->mMaterialIndex : 0;
        if (ai->mNumMaterials == 0) {
            if (cx.scene.materials.empty()) cx.scene.materials.push_back(Material{"default"});
            mesh.material = 0;
        } else {
            if (cx.material_remap[mi] < 0) {
                cx.material_remap[mi] = int(cx.scene.materials.size());
                Material m;
                m.name = ai->mMaterials[mi]->GetName().C_Str();
                if (m.name.empty()) m.name = log::format("material {}", mi);
                cx.scene.materials.push_back(m);
            }
            mesh.material = cx.material_remap[mi];
        }
        mesh_remap[i] = int(cx.scene.meshes.size());
        cx.scene.meshes.push_back(std::move(mesh));
        cx.mesh_source.push_back(int(i));
    }
    // Instances: every (node, mesh) pair, the node's world transform kept per instance.
    struct Item {
        const aiNode* node;
        glm::mat4 parent;
        int depth;
    };
    std::vector<Item> stack{{ai->mRootNode, glm::mat4(1.0f), 0}};
    while (!stack.empty()) {
        const Item it = stack.back();
        stack.pop_back();
        if (!it.node) continue;
        if (it.depth > 1000) throw SceneError(cx.name + ": the node tree is deeper than 1000");
        glm::mat4 world = it.parent * to_glm(it.node->mTransformation);
        if (!finite(world)) {
            const std::string msg =
                log::format("{}: node '{}' has a non-finite transform; using identity", cx.name,
                            it.node->mName.C_Str());
            log::warn("{}", msg);
            cx.scene.warnings.push_back(msg);
            world = it.parent;
        }
        for (unsigned k = 0; k < it.node->mNumMeshes; ++k) {
            const unsigned mi = it.node->mMeshes[k];
            if (mi >= mesh_remap.size() || mesh_remap[mi] < 0) continue;
            MeshInstance inst;
            inst.mesh = mesh_remap[mi];
            inst.transform = world;
            inst.node_name = it.node->mName.C_Str();
            cx.scene.instances.push_back(inst);
        }
        for (unsigned c = 0; c < it.node->mNumChildren; ++c)
            stack.push_back({it.node->mChildren[c], world, it.depth + 1});
    }
}

glm::mat4 node_world(const aiScene* ai, const aiString& name) {
    const aiNode* n = ai->mRootNode ? ai->mRootNode->FindNode(name) : nullptr;
    glm::mat4 m(1.0f);
    for (; n; n = n->mParent)
        m = to_glm(n->mTransformation) * m;
    return m;
}

void convert_lights_cameras(Context& cx) {
    Scene& s = cx.scene;
    std::vector<std::optional<float>> zfar;
    if (cx.gltf_info) {
        s.lights = cx.gltf_info->lights;
        for (const auto& c : cx.gltf_info->cameras) {
            s.cameras.push_back(c.camera);
            zfar.push_back(c.zfar);
        }
        for (const auto& w : cx.gltf_info->warnings) {
            log::warn("{}", w);
            s.warnings.push_back(w);
        }
    } else {
        // Directional, point and spot lights (core/scene/assimp_lights.h: what is approximated);
        // the other kinds are in the feature report.
        for (unsigned i = 0; i < cx.ai->mNumLights; ++i) {
            const aiLight* l = cx.ai->mLights[i];
            if (auto out = light_from_assimp(*l, node_world(cx.ai, l->mName)))
                s.lights.push_back(*out);
        }
        for (unsigned i = 0; i < cx.ai->mNumCameras; ++i) {
            const aiCamera* c = cx.ai->mCameras[i];
            const glm::mat4 w = node_world(cx.ai, c->mName);
            Camera cam;
            cam.name = c->mName.C_Str();
            cam.position =
                glm::vec3(w * glm::vec4(c->mPosition.x, c->mPosition.y, c->mPosition.z, 1.0f));
            const glm::vec3 look =
                glm::mat3(w) * glm::vec3(c->mLookAt.x, c->mLookAt.y, c->mLookAt.z);
            cam.up = glm::mat3(w) * glm::vec3(c->mUp.x, c->mUp.y, c->mUp.z);
            cam.target = cam.position +
                         (glm::length(look) > 0.0f ? glm::normalize(look) : glm::vec3(0, 0, -1));
            const float aspect = c->mAspect > 0.0f ? c->mAspect : 1.0f;
            if (c->mAspect > 0.0f) cam.aspect = c->mAspect;
            if (c->mHorizontalFOV > 0.0f && c->mHorizontalFOV < 3.14f)
                cam.yfov = 2.0f * std::atan(std::tan(c->mHorizontalFOV * 0.5f) / aspect);
            cam.znear = c->mClipPlaneNear > 0.0f ? c->mClipPlaneNear : 0.1f;
            s.cameras.push_back(cam);
            zfar.push_back(c->mClipPlaneFar > cam.znear ? std::optional<float>(c->mClipPlaneFar)
                                                        : std::nullopt);
        }
    }
    // A far plane the file leaves open is fitted to what is there.
    for (std::size_t i = 0; i < s.cameras.size(); ++i) {
        Camera& c = s.cameras[i];
        if (i < zfar.size() && zfar[i]) {
            c.zfar = *zfar[i];
        } else if (s.bounds.valid()) {
            c.zfar =
                std::max((glm::length(s.bounds.center() - c.position) + s.bounds.radius()) * 1.1f,
                         c.znear * 2.0f);
        }
        // Aim the target at the bounds' depth, so orbit controls pivot about the model.
        if (s.bounds.valid()) {
            const float d = glm::dot(s.bounds.center() - c.position, c.forward());
            if (d > 0.0f) c.target = c.position + c.forward() * d;
        }
    }
    if (s.lights.empty()) {
        s.lights = default_lights();
        s.uses_default_lights = true;
    }
    if (s.cameras.empty()) {
        // Fitted for 16:9 here; the app refits it to the real output size.
        s.cameras.push_back(framing_camera(s, 16.0f / 9.0f));
        s.uses_default_camera = true;
    }
}

// ---- driver --------------------------------------------------------------------------------

bool is_gltf_ext(const std::string& ext) {
    return ext == "gltf" || ext == "glb";
}

// Nothing dropped in silence: each ignored or partly supported feature warned about once.
void report_features(Context& cx) {
    Scene& s = cx.scene;
    s.features = cx.gltf_info ? cx.gltf_info->features : scan_assimp_features(cx.ai);
    for (const auto& f : s.features) {
        if (f.support == Support::Supported || f.quiet) continue;
        std::string msg = warning_text(cx.name, f);
        log::warn("{}", msg);
        s.warnings.push_back(std::move(msg));
    }
}

Scene convert(Context& cx, Assimp::Importer& importer, const aiScene* ai) {
    if (!ai) {
        std::string why = importer.GetErrorString();
        if (why.empty()) why = "unknown error";
        if (why.find("No meshes remaining") != std::string::npos ||
            why.find("contains no faces") != std::string::npos)
            throw SceneError(cx.name + ": the file contains no triangles (no faces to draw)");
        if (why.find("No suitable reader") != std::string::npos)
            throw SceneError(cx.name + ": not a model file that Facet can read (" + why + ")");
        throw SceneError(cx.name + ": cannot import: " + why);
    }
    if (!ai->mRootNode) throw SceneError(cx.name + ": the file has no scene");
    if (ai->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        throw SceneError(cx.name + ": the file holds no complete scene (no geometry)");
    cx.ai = ai;
    cx.scene.source = cx.name;
    convert_geometry(cx);
    if (cx.scene.meshes.empty() || cx.scene.instances.empty())
        throw SceneError(cx.name + ": the file contains no triangles (no faces to draw)");

    std::optional<SiblingMaps> siblings;
    if (!cx.gltf && cx.options->sibling_maps && !cx.dir.empty()) siblings.emplace(cx.dir);
    for (unsigned i = 0; i < ai->mNumMaterials; ++i) {
        if (cx.material_remap[i] < 0) continue;
        if (cx.gltf)
            gltf_material(cx, cx.material_remap[i], ai->mMaterials[i], int(i));
        else
            legacy_material(cx, cx.material_remap[i], ai->mMaterials[i],
                            siblings ? &*siblings : nullptr);
    }
    convert_variants(cx);
    apply_overrides(cx);
    cx.textures.load(cx.scene, cx.name);

    cx.scene.update_bounds();
    if (!cx.scene.bounds.valid()) throw SceneError(cx.name + ": the geometry has no finite extent");
    convert_lights_cameras(cx);
    report_features(cx);
    log::info("{}: {} meshes, {} instances, {} triangles, {} materials, {} textures, {} lights, {} "
              "cameras{}",
              cx.name, cx.scene.meshes.size(), cx.scene.instances.size(), cx.scene.triangle_count(),
              cx.scene.materials.size(), cx.scene.textures.size(), cx.scene.lights.size(),
              cx.scene.cameras.size(), ignored_suffix(cx.scene.features));
    return std::move(cx.scene);
}

// `replaced` / `replacement`: the model file as Assimp should read it (glTF: gltf_for_assimp).
void configure(Assimp::Importer& importer, const std::string& replaced = {},
               std::vector<std::uint8_t> replacement = {}) {
    // .mtl files Assimp would crash on, and the glTF copy
    importer.SetIOHandler(assimp_safe::new_io_system(replaced, std::move(replacement)));
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
}

std::vector<std::uint8_t> read_all(const std::filesystem::path& path, const std::string& name) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(name + ": cannot open for reading");
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

// Faces naming vertices that do not exist: refused here with the line, before Assimp (which
// leaks on them, assimp_safe_io.h).
void check_obj_faces(std::span<const std::uint8_t> obj, const std::string& name) {
    const std::string error = assimp_safe::obj_face_index_error(obj);
    if (!error.empty()) throw SceneError(name + ": " + error);
}

}  // namespace

Scene import_scene(const std::filesystem::path& path, const ImportOptions& options) {
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw SceneError(name + ": file not found");
    if (std::filesystem::is_directory(path, ec))
        throw SceneError(name + ": is a directory, not a model file");
    if (!std::filesystem::is_regular_file(path, ec))
        throw SceneError(name + ": not a regular file");
    if (std::filesystem::file_size(path, ec) == 0)
        throw SceneError(name + ": empty file, not a model");

    Context cx;
    cx.name = name;
    cx.dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    cx.options = &options;
    std::string ext = ascii_lower(path.extension().string());
    if (!ext.empty()) ext = ext.substr(1);
    GltfInfo info;
    std::vector<std::uint8_t> bytes;  // kept: a variant's image may lie in a .glb's BIN chunk
    GltfGeometry geometry;
    std::vector<std::uint8_t> for_assimp;
    if (is_gltf_ext(ext)) {
        cx.gltf = true;
        bytes = read_all(path, name);
        info = read_gltf_info(bytes, ext == "glb", cx.dir, name);
        check_required_extensions(info.features, name, options.allow_unsupported);
        cx.gltf_info = &info;
        cx.file_bytes = bytes;
        geometry = read_gltf_geometry(bytes, ext == "glb", cx.dir, name, options);
        cx.gltf_geometry = &geometry;
        for_assimp = gltf_for_assimp(bytes, ext == "glb");
    }
    if (ext == "obj") check_obj_faces(read_all(path, name), name);
    Assimp::Importer importer;
    configure(importer, cx.gltf ? path.string() : std::string(), std::move(for_assimp));
    const aiScene* ai = importer.ReadFile(path.string(), kAssimpFlags);
    return convert(cx, importer, ai);
}

Scene import_scene_from_memory(std::span<const std::uint8_t> bytes, std::string_view hint_extension,
                               const ImportOptions& options) {
    std::string ext = ascii_lower(std::string(hint_extension));
    if (!ext.empty() && ext[0] == '.') ext = ext.substr(1);
    Context cx;
    cx.name = "<memory>." + ext;
    cx.options = &options;
    if (bytes.empty()) throw SceneError(cx.name + ": empty input, not a model");
    GltfInfo info;
    GltfGeometry geometry;
    if (is_gltf_ext(ext)) {
        cx.gltf = true;
        info = read_gltf_info(bytes, ext == "glb", {}, cx.name);
        check_required_extensions(info.features, cx.name, options.allow_unsupported);
        cx.gltf_info = &info;
        cx.file_bytes = bytes;
        geometry = read_gltf_geometry(bytes, ext == "glb", {}, cx.name, options);
        cx.gltf_geometry = &geometry;
        const auto copy = gltf_for_assimp(bytes, ext == "glb");
        Assimp::Importer importer;
        configure(importer);
        const aiScene* ai =
            importer.ReadFileFromMemory(copy.data(), copy.size(), kAssimpFlags, ext.c_str());
        return convert(cx, importer, ai);
    }
    Assimp::Importer importer;
    configure(importer);
    if (ext == "obj") {
        check_obj_faces(bytes, cx.name);
        // No `mtllib` from memory: see assimp_safe_io.h (Assimp would read the .obj as an .mtl).
        std::vector<std::uint8_t> obj(bytes.begin(), bytes.end());
        assimp_safe::comment_out_mtllib(obj);
        const aiScene* ai =
            importer.ReadFileFromMemory(obj.data(), obj.size(), kAssimpFlags, "obj");
        return convert(cx, importer, ai);
    }
    const aiScene* ai =
        importer.ReadFileFromMemory(bytes.data(), bytes.size(), kAssimpFlags, ext.c_str());
    return convert(cx, importer, ai);
}

}  // namespace facet
