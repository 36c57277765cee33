// Wording of the feature report, and how Facet treats each glTF extension it may meet.
#include "core/scene/ignored_features.h"

#include <map>

#include "core/log.h"

namespace facet {

namespace {

// Kinds described by a count ("2 point lights") rather than by a name ("extension X (3
// materials)").
bool counted_kind(const FileFeature& f) {
    return f.kind == "light" || f.kind == "skin" || f.kind == "animation" || f.kind == "camera";
}

std::string counted_label(const FileFeature& f) {
    const bool plural = f.count != 1;
    if (f.kind == "light") return log::format("{} {} light{}", f.count, f.name, plural ? "s" : "");
    if (f.kind == "camera")
        return log::format("{} {} camera{}", f.count, f.name, plural ? "s" : "");
    return log::format("{} {}{}", f.count, f.kind, plural ? "s" : "");
}

// "1 material", "2 meshes".
std::string amount(int n, const std::string& unit) {
    std::string u = unit;
    if (n == 1 && u.ends_with("es") && (u.ends_with("shes") || u.ends_with("xes")))
        u.resize(u.size() - 2);
    else if (n == 1 && u.ends_with('s'))
        u.pop_back();
    return log::format("{} {}", n, u);
}

struct ExtensionRule {
    Support support;
    const char* effect;
};

// Checked against the code: gltf_json.cpp reads KHR_texture_transform (every slot),
// KHR_materials_emissive_strength, KHR_materials_unlit, KHR_materials_pbrSpecularGlossiness
// (import_assimp.cpp gltf_material binds its textures), KHR_materials_ior, _specular, _clearcoat,
// _sheen, _transmission, _volume, _iridescence and _anisotropy (gltf_json.cpp reads them,
// import_assimp.cpp binds their textures from the JSON) and KHR_lights_punctual (every kind:
// core/scene/gltf_lights.h). Assimp 5.2.5 decodes the others listed here into aiMaterial keys that
// Facet's glTF material path does not read.
const std::map<std::string, ExtensionRule>& extension_rules() {
    static const std::map<std::string, ExtensionRule> rules = {
        {"KHR_texture_transform",
         {Support::Supported, "offset, rotation, scale and texCoord per texture"}},
        {"KHR_materials_emissive_strength", {Support::Supported, "emissive strength"}},
        {"KHR_lights_punctual",
         {Support::Supported, "directional, point and spot lights (each kind is listed apart)"}},
        // Facet reads glTF geometry itself (gltf_geometry.cpp): Draco through Debian's libdraco,
        // meshopt through Debian's libmeshoptimizer.
        {"KHR_draco_mesh_compression", {Support::Supported, "decoded (libdraco)"}},
        {"KHR_materials_pbrSpecularGlossiness",
         {Support::Supported,
          "diffuse, specular and glossiness (factors and textures), shaded as a dielectric with "
          "F0 = specular"}},
        {"KHR_materials_unlit",
         {Support::Supported, "base colour drawn as it is (no lights, shadows or ambient)"}},
        {"KHR_materials_sheen",
         {Support::Supported, "sheen colour and roughness (factors and textures): a Charlie lobe, "
                              "its albedo scaling of the base"}},
        {"KHR_materials_clearcoat",
         {Support::Supported, "clearcoat factor, roughness and normal (factors and textures): a "
                              "second GGX lobe over the base"}},
        {"KHR_materials_transmission",
         {Support::Supported, "transmission factor and texture: the opaque scene behind, "
                              "refracted and blurred by roughness (a mip-chained scene colour)"}},
        {"KHR_materials_volume",
         {Support::Supported, "thickness (factor and texture, × the node's scale), attenuation "
                              "colour and distance (Beer–Lambert)"}},
        {"KHR_materials_ior",
         {Support::Supported, "the dielectric's (and clearcoat's) F0 from the ior"}},
        {"KHR_materials_specular",
         {Support::Supported, "specular strength and colour (factors and textures)"}},
        {"KHR_materials_iridescence",
         {Support::Supported, "iridescence factor, film ior and thickness range (factors and "
                              "textures): the thin-film Fresnel of the specular lobes"}},
        {"KHR_materials_anisotropy",
         {Support::Supported, "anisotropy strength, rotation and texture: anisotropic GGX for "
                              "punctual lights, the bent normal for the environment"}},
        {"KHR_materials_dispersion", {Support::Ignored, "rendered without dispersion"}},
        {"KHR_materials_variants",
         {Support::Supported,
          "the default materials; --variant NAME (render) or the panel picks one"}},
        {"KHR_texture_basisu", {Support::Ignored, "KTX2 / Basis images are not decoded"}},
        {"EXT_texture_webp", {Support::Ignored, "WebP images are not decoded"}},
        {"KHR_mesh_quantization",
         {Support::Supported, "quantized (normalized or integer) attributes are dequantized"}},
        {"EXT_meshopt_compression", {Support::Supported, "decoded (libmeshoptimizer)"}},
        {"EXT_mesh_gpu_instancing",
         {Support::Ignored, "only the node itself is drawn, not its instances"}},
        {"KHR_animation_pointer", {Support::Ignored, "animations are not played"}},
        {"KHR_xmp_json_ld", {Support::Ignored, "metadata is not read"}},
    };
    return rules;
}

}  // namespace

FileFeature gltf_extension_support(const std::string& name) {
    FileFeature f;
    f.kind = "extension";
    f.name = name;
    const auto& rules = extension_rules();
    if (auto it = rules.find(name); it != rules.end()) {
        f.support = it->second.support;
        f.effect = it->second.effect;
    } else {
        f.support = Support::Ignored;
        f.effect = "not known to Facet; ignored";
    }
    return f;
}

const char* support_name(Support s) {
    switch (s) {
    case Support::Supported:
        return "supported";
    case Support::Partial:
        return "partly";
    case Support::Ignored:
        return "ignored";
    }
    return "?";
}

std::string describe(const FileFeature& f) {
    if (counted_kind(f)) return counted_label(f);
    std::string out = f.name.empty() ? f.kind : f.kind + " " + f.name;
    if (f.count > 0) out += " (" + amount(f.count, f.unit) + ")";
    return out;
}

std::string short_label(const FileFeature& f) {
    if (counted_kind(f)) return counted_label(f);
    return f.name.empty() ? f.kind : f.name;
}

std::string warning_text(const std::string& file, const FileFeature& f) {
    const bool plural = counted_kind(f) && f.count != 1;
    const char* verb = plural ? "are" : "is";
    const char* how = f.support == Support::Partial ? "only partly supported" : "not supported";
    std::string text = log::format("{}: {} {} {}: {}", file, describe(f), verb, how, f.effect);
    if (f.required_index >= 0) text += " (the file lists it in extensionsRequired)";
    return text;
}

std::string ignored_suffix(const std::vector<FileFeature>& features) {
    std::string out;
    for (const auto& f : features) {
        if (f.support == Support::Supported || f.quiet) continue;
        out += out.empty() ? "; ignored: " : ", ";
        out += short_label(f);
    }
    return out;
}

}  // namespace facet
