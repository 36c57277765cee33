// KHR_materials_variants: names and per-primitive mappings, validated with JSON pointers.
#include "core/scene/gltf_variants.h"

#include <nlohmann/json.hpp>

#include "core/log.h"
#include "core/scene/import.h"

namespace facet {
namespace {

using json = nlohmann::json;

const json* find_object(const json& j, const char* key) {
    if (!j.is_object()) return nullptr;
    auto it = j.find(key);
    return it != j.end() && it->is_object() ? &*it : nullptr;
}

// A non-negative integer below `limit`, else a SceneError naming the pointer and the range.
int index_below(const json& v, std::size_t limit, const std::string& name, const std::string& ptr,
                const char* what) {
    if (!v.is_number_integer() && !v.is_number_unsigned())
        throw SceneError(log::format("{}: {}: must be an integer ({} index)", name, ptr, what));
    const auto i = v.get<std::int64_t>();
    if (i < 0 || std::uint64_t(i) >= limit)
        throw SceneError(log::format("{}: {}: {} {} does not exist (the file has {})", name, ptr,
                                     what, i, limit));
    return int(i);
}

}  // namespace

void read_gltf_variants(const json& doc, const std::string& name, GltfInfo& info) {
    const std::string top = "/extensions/KHR_materials_variants";
    if (const json* ext = find_object(doc, "extensions")) {
        if (auto v = ext->find("KHR_materials_variants"); v != ext->end()) {
            if (!v->is_object())
                throw SceneError(log::format("{}: {}: must be an object", name, top));
            auto list = v->find("variants");
            if (list == v->end() || !list->is_array())
                throw SceneError(log::format(
                    "{}: {}/variants: must be an array of {{\"name\": ...}}", name, top));
            for (std::size_t i = 0; i < list->size(); ++i) {
                const json& e = (*list)[i];
                auto n = e.is_object() ? e.find("name") : e.end();
                if (!e.is_object() || n == e.end() || !n->is_string() ||
                    n->get<std::string>().empty())
                    throw SceneError(
                        log::format("{}: {}/variants/{}: must be an object with a non-empty 'name'",
                                    name, top, i));
                info.variant_names.push_back(n->get<std::string>());
            }
        }
    }
    const std::size_t variants = info.variant_names.size();
    const std::size_t materials = info.materials.size();
    const json& meshes = doc.contains("meshes") ? doc["meshes"] : json::array();
    info.assimp_mesh_variants.clear();
    for (const auto& [mi, pi] : info.assimp_primitives) {
        std::vector<int>& out = info.assimp_mesh_variants.emplace_back(variants, -1);
        const json& prim = meshes[std::size_t(mi)]["primitives"][std::size_t(pi)];
        const json* pext = find_object(prim, "extensions");
        const json* mv = pext ? find_object(*pext, "KHR_materials_variants") : nullptr;
        if (!mv) continue;
        const std::string ptr =
            log::format("/meshes/{}/primitives/{}/extensions/KHR_materials_variants", mi, pi);
        if (variants == 0)
            throw SceneError(log::format("{}: {}: maps variants, but {} lists none", name, ptr,
                                         top + "/variants"));
        auto maps = mv->find("mappings");
        if (maps == mv->end() || !maps->is_array())
            throw SceneError(log::format("{}: {}/mappings: must be an array", name, ptr));
        for (std::size_t k = 0; k < maps->size(); ++k) {
            const json& m = (*maps)[k];
            const std::string mp = log::format("{}/mappings/{}", ptr, k);
            if (!m.is_object() || !m.contains("material") || !m.contains("variants") ||
                !m["variants"].is_array())
                throw SceneError(
                    log::format("{}: {}: must have 'material' and a 'variants' array", name, mp));
            const int mat =
                index_below(m["material"], materials, name, mp + "/material", "material");
            for (std::size_t j = 0; j < m["variants"].size(); ++j) {
                const int v = index_below(m["variants"][j], variants, name,
                                          log::format("{}/variants/{}", mp, j), "variant");
                out[std::size_t(v)] = mat;
            }
        }
    }
}

}  // namespace facet
