// libFuzzer target: model bytes → import_scene_from_memory. The format is chosen the way a user's
// file would be recognised: "glTF" magic → .glb, a JSON object → .gltf, anything else → .obj.
// The input's length picks one of four option sets (flip_v, regenerated tangents, strict
// textures) so every mode is reached without spending input bytes on it.
//
// The only exception the importer may throw is SceneError; anything else escapes and is a
// finding. A scene that imports must hold what GpuScene's upload trusts (indices in range,
// material and texture references valid, image buffers the size they claim).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "core/scene/import.h"
#include "fuzz_common.h"

namespace {

std::string_view pick_extension(const std::uint8_t* data, std::size_t size) {
    if (size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F')
        return "glb";
    for (std::size_t i = 0; i < size; ++i) {
        const char c = char(data[i]);
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
        return c == '{' ? "gltf" : "obj";
    }
    return "obj";
}

void check_slot(const facet::Scene& s, const facet::TextureSlot& t) {
    if (t.texture >= int(s.textures.size()) || t.texture < -1) __builtin_trap();
    if (t.valid() && (t.uv_set < 0 || t.uv_set > 1)) __builtin_trap();
}

// What gpu_scene.cpp and the passes index with: any violation is an out-of-bounds read later.
void check_scene(const facet::Scene& s) {
    for (const auto& m : s.meshes) {
        if (m.indices.size() % 3 != 0) __builtin_trap();
        for (const std::uint32_t i : m.indices)
            if (i >= m.vertices.size()) __builtin_trap();
        if (m.material < 0 || m.material >= int(s.materials.size())) __builtin_trap();
    }
    for (const auto& inst : s.instances)
        if (inst.mesh < 0 || inst.mesh >= int(s.meshes.size())) __builtin_trap();
    for (const auto& mat : s.materials) {
        check_slot(s, mat.base_color);
        check_slot(s, mat.metallic_roughness);
        check_slot(s, mat.metallic);
        check_slot(s, mat.roughness);
        check_slot(s, mat.normal);
        check_slot(s, mat.occlusion);
        check_slot(s, mat.emissive);
    }
    for (const auto& t : s.textures) {
        const facet::Image& im = t.image;
        if (im.width <= 0 || im.height <= 0 || im.channels < 1 || im.channels > 4) __builtin_trap();
        const std::size_t n = im.pixel_count() * std::size_t(im.channels);
        if ((im.is_float ? im.f32.size() : im.u8.size()) != n) __builtin_trap();
    }
    if (s.cameras.empty()) __builtin_trap();  // the importer promises at least one
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    facet::fuzz::quiet_logs();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    facet::ImportOptions options;
    options.sibling_maps = false;  // from memory there is no folder, but make sure
    options.flip_v = (size & 1) != 0;
    options.generate_tangents = (size & 2) != 0;
    options.strict_textures = (size & 3) == 3;
    try {
        const facet::Scene scene = facet::import_scene_from_memory(
            std::span<const std::uint8_t>(data, size), pick_extension(data, size), options);
        check_scene(scene);
    } catch (const facet::SceneError&) {
    }
    return 0;
}
