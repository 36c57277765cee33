#pragma once
// KHR_materials_variants from the glTF JSON (Assimp 5.2.5 does not read it): the variant names
// (extensions.KHR_materials_variants.variants) and each primitive's mappings, checked.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/scene/gltf_json.h"

namespace facet {

// Fills info.variant_names and info.assimp_mesh_variants (one entry per info.assimp_primitives
// entry, the JSON material per variant or -1). Throws SceneError("<name>: <JSON pointer>: ...")
// for a malformed extension: a mapping naming a missing material or variant.
void read_gltf_variants(const nlohmann::json& doc, const std::string& name, GltfInfo& info);

}  // namespace facet
