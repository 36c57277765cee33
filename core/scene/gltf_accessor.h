#pragma once
// glTF buffers and accessors, decoded by Facet itself (Assimp 5.2.5 reads neither quantized
// attributes, KHR_mesh_quantization, nor sparse accessors correctly). Every accessor becomes
// floats: normalized integers mapped to [0, 1] / [-1, 1] as the spec says, other integers as
// their values; sparse substitutions applied. Every read is bounds-checked: a bad file is a
// SceneError naming the file and the JSON pointer, never a read outside a buffer.
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace facet {

// The bytes of every buffer of a glTF file (a .glb's BIN chunk, data: uris, files beside it).
// A buffer that cannot be had (EXT_meshopt_compression's fallback buffer, which has no uri) is
// kept empty and named as such when read.
struct GltfBuffers {
    std::vector<std::vector<std::uint8_t>> data;
    std::vector<char> missing;  // 1 where a buffer has no bytes to read (see above)
    // EXT_meshopt_compression views, decoded once when first read (gltf_meshopt.h).
    mutable std::map<std::int64_t, std::vector<std::uint8_t>> decoded_views;
};

// Bytes of one component of glTF componentType `type` (5120-5126), 0 for an unknown type.
std::size_t gltf_component_bytes(std::int64_t type);
// obj[key] as an integer, or `def` when it is absent or not an integer (validation reports that).
std::int64_t json_int_or(const nlohmann::json& obj, const char* key, std::int64_t def);

// `bytes` is the whole file. `base_dir` empty: external buffers cannot be resolved.
GltfBuffers load_gltf_buffers(const nlohmann::json& doc, std::span<const std::uint8_t> bytes,
                              bool is_glb, const std::filesystem::path& base_dir,
                              const std::string& name);

// An accessor as floats, `components` per element (a MAT4 has 16, column-major as stored).
struct FloatAccessor {
    int components = 0;
    std::size_t count = 0;
    std::vector<float> values;  // count * components
    const float* at(std::size_t i) const { return values.data() + i * std::size_t(components); }
};

class GltfAccessors {
public:
    GltfAccessors(const nlohmann::json& doc, const GltfBuffers& buffers, std::string name);
    // Accessor `index` as floats. `expect_type` ("VEC3", ... or "" for any) is checked; `use`
    // names the reference for messages ("/meshes/0/primitives/1/attributes/NORMAL").
    FloatAccessor floats(std::int64_t index, const char* expect_type, const std::string& use) const;
    // An index accessor (unsigned integer SCALAR) as 32-bit indices.
    std::vector<std::uint32_t> indices(std::int64_t index, const std::string& use) const;
    // The bytes of bufferView `index` (a Draco payload), checked to lie in its buffer.
    std::span<const std::uint8_t> view(std::int64_t index, const std::string& use) const;
    [[noreturn]] void fail(const std::string& pointer, const std::string& what) const;
    const std::string& name() const { return name_; }

private:
    const nlohmann::json& doc_;
    const GltfBuffers& buffers_;
    std::string name_;
};

// Standard base64 (and the url-safe alphabet) to bytes; false on a character outside it.
bool decode_base64(std::string_view text, std::vector<std::uint8_t>& out);

}  // namespace facet
