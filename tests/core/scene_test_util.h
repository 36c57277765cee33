#pragma once
// Helpers shared by the scene_*_test.cpp files.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/scene/scene.h"

namespace facet::test {

inline bool finite_vertex(const Vertex& v) {
    const float f[] = {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y,
                       v.normal.z,   v.uv0.x,      v.uv0.y,      v.uv1.x,    v.uv1.y,
                       v.tangent.x,  v.tangent.y,  v.tangent.z,  v.tangent.w};
    for (float x : f)
        if (!std::isfinite(x)) return false;
    return true;
}

// Counts vertices that break the frame invariants: finite, unit normal and tangent, tangent
// orthogonal to the normal, w = ±1.
inline std::size_t bad_frames(const Scene& s) {
    std::size_t bad = 0;
    for (const auto& m : s.meshes)
        for (const auto& v : m.vertices) {
            const glm::vec3 t(v.tangent);
            if (!finite_vertex(v) || std::abs(glm::length(v.normal) - 1.0f) > 1e-3f ||
                std::abs(glm::length(t) - 1.0f) > 1e-3f ||
                std::abs(glm::dot(t, v.normal)) > 1e-3f ||
                std::abs(std::abs(v.tangent.w) - 1.0f) > 0.0f)
                ++bad;
        }
    return bad;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

inline std::string texture_name(const Scene& s, const TextureSlot& slot) {
    if (!slot.valid()) return "";
    return std::filesystem::path(s.textures[std::size_t(slot.texture)].source).filename().string();
}

}  // namespace facet::test
