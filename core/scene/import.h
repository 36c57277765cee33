#pragma once
// Scene import through Assimp: glTF 2.0 (.gltf / .glb), OBJ + MTL, FBX and whatever else Assimp
// reads, with glTF metallic-roughness materials and a legacy mapping for OBJ / FBX downloads.
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/scene/scene.h"

namespace facet {

// A model that cannot be imported. what() names the file and what is wrong:
// "models/x.glb: truncated: the header says 120000 bytes, the file has 4096".
struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The user-facing map slots (`--map SLOT=PATH`, the panel's model editor).
// SpecularGlossiness (KHR_materials_pbrSpecularGlossiness) is a glTF slot only, not a --map one.
enum class MapSlot {
    Albedo,
    Normal,
    Metallic,
    Roughness,
    Ao,
    Emissive,
    MetallicRoughness,
    SpecularGlossiness,
    // The layered glTF extensions' maps (glTF only: not names --map accepts).
    Specular,
    SpecularColor,
    Clearcoat,
    ClearcoatRoughness,
    ClearcoatNormal,
    SheenColor,
    SheenRoughness,
    Transmission,
    Thickness,
    Iridescence,
    IridescenceThickness,
    Anisotropy
};
// "albedo" (also basecolor, base_color, diffuse), "normal", "metallic", "roughness",
// "ao" (also occlusion), "emissive", "metallic_roughness" (glTF packed: G rough, B metal).
std::optional<MapSlot> parse_map_slot(std::string_view name);
const char* map_slot_name(MapSlot slot);
// True for the slots that hold colour (sRGB by default): albedo, emissive and the specular
// colour of a specular-glossiness map (its alpha, glossiness, is linear under any sRGB format).
bool map_slot_is_color(MapSlot slot);

enum class ColorSpace { Auto, Linear, Srgb };

struct ImportOptions {
    // Replace a map in every material (path relative to the working directory). A bad override
    // is an error (SceneError), unlike a bad texture referenced by the model (a warning).
    std::map<MapSlot, std::filesystem::path> map_overrides;
    // Force how a slot's texture is uploaded (Auto: sRGB for albedo / emissive, else linear).
    std::map<MapSlot, ColorSpace> color_spaces;
    bool flip_v = false;             // v → 1 - v on every uv set (models authored upside down)
    bool generate_tangents = false;  // regenerate even when the file has tangents
    bool sibling_maps = true;        // OBJ / FBX: pick up unreferenced maps by file name
    bool strict_textures = false;    // a missing / corrupt model texture throws instead of warning
    // glTF: load a file whose extensionsRequired names an extension Facet does not support
    // (a SceneError otherwise); its features are still reported as ignored.
    bool allow_unsupported = false;
};

// "albedo=path/to/file.png" → options.map_overrides; throws SceneError on an unknown slot.
void add_map_override(ImportOptions& options, std::string_view spec);
// "albedo=linear" / "normal=srgb" / "ao=auto" → options.color_spaces; throws SceneError.
void add_color_space(ImportOptions& options, std::string_view spec);

// Imports a model file. Lights: the file's directional lights, else default_lights()
// (uses_default_lights). Cameras: the file's cameras, else one framing camera
// (core/scene/framing.h, fitted for 16:9; uses_default_camera). Throws SceneError.
Scene import_scene(const std::filesystem::path& path, const ImportOptions& options = {});

// The same from bytes in memory (the fuzzer); `hint_extension` is "glb", "gltf", "obj", ...
// External files (buffers, textures) cannot be resolved and are reported as missing.
Scene import_scene_from_memory(std::span<const std::uint8_t> bytes, std::string_view hint_extension,
                               const ImportOptions& options = {});

}  // namespace facet
