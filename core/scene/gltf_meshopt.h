#pragma once
// EXT_meshopt_compression: a bufferView's compressed bytes decoded with Debian's
// libmeshoptimizer (vertex and index codecs, then the octahedral / quaternion / exponential
// filter the view names), giving the bytes the view stands for.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace facet {

struct GltfBuffers;

// `ext` is the view's EXT_meshopt_compression object. Throws SceneError "<name>: <pointer>: ..."
// for a bad mode / filter / range or data that does not decode.
std::vector<std::uint8_t> decode_meshopt_view(const nlohmann::json& ext, const GltfBuffers& buffers,
                                              const std::string& name, const std::string& pointer);

}  // namespace facet
