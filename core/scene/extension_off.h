#pragma once
// Turning a glTF material extension off after import (`facet render --ignore-extension NAME`):
// every material gets that extension's defaults back, so the draw shades as if the file did not
// use it (the with / without pictures of the README, a quick look at what a lobe adds). The file's
// feature entry for it becomes "ignored", and a warning names it. Applied after import (the app's
// scene loader), so the importer's options and report stay as they are.
#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace facet {

// The extensions that can be turned off, in display order: KHR_materials_ior, _specular,
// _clearcoat, _sheen, _transmission, _volume, _iridescence, _anisotropy, _emissive_strength.
const std::vector<std::string>& switchable_extensions();
bool is_switchable_extension(const std::string& name);

// What a turned-off extension's feature entry says it does instead (its effect begins so).
inline constexpr const char* kTurnedOff = "turned off (--ignore-extension): ";

// Resets `name`'s fields (factors and textures) on every material of `scene` to the extension's
// defaults; its entry in scene.features becomes ignored, its effect "turned off
// (--ignore-extension): rendered without …" (the summary lines of what is ignored name it). Returns
// the warning for the caller to log, also added to scene.warnings: "<file>: extension
// KHR_materials_sheen (2 materials) is turned off (--ignore-extension): rendered without sheen",
// or "<file>: --ignore-extension NAME: the file does not use it". `name` must be switchable
// (std::invalid_argument otherwise: callers check is_switchable_extension first).
std::string turn_off_extension(Scene& scene, const std::string& name);

}  // namespace facet
