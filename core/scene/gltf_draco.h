#pragma once
// KHR_draco_mesh_compression: a primitive's Draco payload decoded with Debian's libdraco (the
// library Debian's Assimp links already). The extension's `attributes` map glTF attribute names to
// Draco attribute ids; the decoded points are the primitive's vertices, in Draco's order.
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/scene/gltf_accessor.h"

namespace facet {

struct DracoPrimitive {
    std::map<std::string, FloatAccessor> attributes;  // by glTF name: "POSITION", "TEXCOORD_0", ...
    std::vector<std::uint32_t> indices;               // triangles
};

// `payload` is the extension's bufferView; `attributes` the extension's attribute map. Throws
// SceneError "<name>: <pointer>: ..." when the payload does not decode or names a missing id.
DracoPrimitive decode_draco(std::span<const std::uint8_t> payload, const nlohmann::json& attributes,
                            const std::string& name, const std::string& pointer);

}  // namespace facet
