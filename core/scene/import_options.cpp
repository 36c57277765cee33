// Map-slot names and the `--map SLOT=PATH` / colour-space option parsing.
#include <algorithm>
#include <cctype>

#include "core/log.h"
#include "core/scene/import.h"
#include "core/text.h"

namespace facet {
namespace {
std::pair<std::string, std::string> split_spec(std::string_view spec, const char* what) {
    const auto eq = spec.find('=');
    if (eq == std::string_view::npos || eq == 0 || eq + 1 == spec.size())
        throw SceneError(
            log::format("{} '{}': expected SLOT=VALUE (slots: albedo, normal, metallic, "
                        "roughness, ao, emissive, metallic_roughness)",
                        what, spec));
    return {std::string(spec.substr(0, eq)), std::string(spec.substr(eq + 1))};
}
}  // namespace

std::optional<MapSlot> parse_map_slot(std::string_view name) {
    const std::string n = ascii_lower(name);
    if (n == "albedo" || n == "basecolor" || n == "base_color" || n == "diffuse")
        return MapSlot::Albedo;
    if (n == "normal") return MapSlot::Normal;
    if (n == "metallic" || n == "metalness") return MapSlot::Metallic;
    if (n == "roughness") return MapSlot::Roughness;
    if (n == "ao" || n == "occlusion") return MapSlot::Ao;
    if (n == "emissive" || n == "emission") return MapSlot::Emissive;
    if (n == "metallic_roughness" || n == "metallicroughness" || n == "mr")
        return MapSlot::MetallicRoughness;
    return std::nullopt;
}

const char* map_slot_name(MapSlot slot) {
    switch (slot) {
    case MapSlot::Albedo:
        return "albedo";
    case MapSlot::Normal:
        return "normal";
    case MapSlot::Metallic:
        return "metallic";
    case MapSlot::Roughness:
        return "roughness";
    case MapSlot::Ao:
        return "ao";
    case MapSlot::Emissive:
        return "emissive";
    case MapSlot::MetallicRoughness:
        return "metallic_roughness";
    case MapSlot::SpecularGlossiness:
        return "specular_glossiness";
    case MapSlot::Specular:
        return "specular";
    case MapSlot::SpecularColor:
        return "specular_color";
    case MapSlot::Clearcoat:
        return "clearcoat";
    case MapSlot::ClearcoatRoughness:
        return "clearcoat_roughness";
    case MapSlot::ClearcoatNormal:
        return "clearcoat_normal";
    case MapSlot::SheenColor:
        return "sheen_color";
    case MapSlot::SheenRoughness:
        return "sheen_roughness";
    case MapSlot::Transmission:
        return "transmission";
    case MapSlot::Thickness:
        return "thickness";
    case MapSlot::Iridescence:
        return "iridescence";
    case MapSlot::IridescenceThickness:
        return "iridescence_thickness";
    case MapSlot::Anisotropy:
        return "anisotropy";
    }
    return "?";
}

bool map_slot_is_color(MapSlot slot) {
    return slot == MapSlot::Albedo || slot == MapSlot::Emissive ||
           slot == MapSlot::SpecularGlossiness || slot == MapSlot::SpecularColor ||
           slot == MapSlot::SheenColor;
}

void add_map_override(ImportOptions& options, std::string_view spec) {
    const auto [slot, path] = split_spec(spec, "--map");
    const auto s = parse_map_slot(slot);
    if (!s) throw SceneError(log::format("--map '{}': unknown map slot '{}'", spec, slot));
    options.map_overrides[*s] = std::filesystem::u8path(path);
}

void add_color_space(ImportOptions& options, std::string_view spec) {
    const auto [slot, value] = split_spec(spec, "colour space");
    const auto s = parse_map_slot(slot);
    if (!s) throw SceneError(log::format("colour space '{}': unknown map slot '{}'", spec, slot));
    const std::string v = ascii_lower(value);
    if (v == "srgb")
        options.color_spaces[*s] = ColorSpace::Srgb;
    else if (v == "linear")
        options.color_spaces[*s] = ColorSpace::Linear;
    else if (v == "auto")
        options.color_spaces[*s] = ColorSpace::Auto;
    else
        throw SceneError(log::format("colour space '{}': expected srgb, linear or auto", spec));
}

}  // namespace facet
