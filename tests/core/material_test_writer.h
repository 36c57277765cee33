#pragma once
// The material import tests' glTF: one triangle per material (in order), two uv sets and one
// white texture, written by GltfWriter; and lookups into what import_scene made of it.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/scene/import.h"
#include "tests/core/gltf_test_writer.h"
#include "tests/support/gl_fixture.h"

namespace facet::test {

inline const Material* material_named(const Scene& s, const std::string& name) {
    for (const auto& m : s.materials)
        if (m.name == name) return &m;
    return nullptr;
}

inline GltfWriter one_triangle_per_material(const nlohmann::json& materials) {
    using nlohmann::json;
    GltfWriter w;
    const int p = w.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
    const int t0 = w.floats({0, 0, 1, 0, 0, 1}, "VEC2", 2);
    const int t1 = w.floats({0, 0, 1, 0, 0, 1}, "VEC2", 2);
    const json attrs = {{"POSITION", p}, {"TEXCOORD_0", t0}, {"TEXCOORD_1", t1}};
    w.doc["images"] = {{{"uri", kWhitePng}}};
    w.doc["textures"] = {{{"source", 0}}};
    w.doc["materials"] = materials;
    json nodes = json::array(), roots = json::array();
    for (std::size_t i = 0; i < materials.size(); ++i) {
        w.doc["meshes"].push_back({{"primitives", {{{"attributes", attrs}, {"material", i}}}}});
        nodes.push_back({{"mesh", i}});
        roots.push_back(i);
    }
    w.doc["nodes"] = nodes;
    w.doc["scenes"] = {{{"nodes", roots}}};
    return w;
}

// The SceneError message of importing those materials (file `name` in a temp folder `dir`), or
// "(no error)".
inline std::string material_import_error(const nlohmann::json& materials, const std::string& dir,
                                         const std::string& name) {
    GltfWriter w = one_triangle_per_material(materials);
    const auto path = w.write(temp_dir(dir), name);
    try {
        import_scene(path);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace facet::test
