#pragma once
// The glTF side of the feature report: extensions (used and required), vertex attributes,
// skins, morph targets, animations, light kinds and orthographic cameras, read from the JSON.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/scene/ignored_features.h"

namespace facet {

// Throws SceneError("<name>: /extensionsRequired/1: ...") when extensionsUsed / extensionsRequired
// are not arrays of strings. Every extension is listed, supported ones too (for `facet info`).
std::vector<FileFeature> scan_gltf_features(const nlohmann::json& doc, const std::string& name);

// Throws SceneError naming the file, the JSON pointer and the extension for the first required
// extension Facet does not fully support, unless `allow` (then the warning alone says it).
void check_required_extensions(const std::vector<FileFeature>& features, const std::string& name,
                               bool allow);

}  // namespace facet
