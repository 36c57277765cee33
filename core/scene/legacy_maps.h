#pragma once
// Sibling maps for legacy (OBJ / FBX) downloads: Sketchfab archives put roughness / ao / emissive
// maps beside the model without naming them in the .mtl. They are found by file name.
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/scene/import.h"

namespace facet {

// What a map's file name says it holds ("Default_AO" → Ao, "lambert2_metallicRoughness" →
// MetallicRoughness, "diffuse" → Albedo), or nothing.
std::optional<MapSlot> classify_map_name(std::string_view file_stem);
// The file name without the words that named its slot, lower case ("Body_Normal_OpenGL" →
// "body_opengl"): maps of one material share it.
std::string map_name_remainder(std::string_view file_stem);

class SiblingMaps {
public:
    // Lists image files in `dir` and its textures/ (any case) and tex/ subfolders.
    explicit SiblingMaps(const std::filesystem::path& dir);
    // The map for `slot` that belongs with a material whose textures are `known` (paths), if
    // one can be told: same name remainder as a known map, else the only candidate.
    std::optional<std::filesystem::path>
    find(MapSlot slot, const std::vector<std::filesystem::path>& known) const;
    const std::vector<std::filesystem::path>& files() const { return files_; }

private:
    std::vector<std::filesystem::path> files_;
};

// A texture path as written in a model file, resolved against the model's folder: as written,
// with backslashes, %-escapes and absolute foreign paths repaired, then by file name in the
// folder and textures/ (case-insensitively). Returns the most plausible path even if missing.
std::filesystem::path resolve_texture_path(const std::filesystem::path& model_dir,
                                           const std::string& written);

}  // namespace facet
