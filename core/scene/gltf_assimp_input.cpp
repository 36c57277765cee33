// The glTF copy for Assimp: geometry deformation and compression removed (see the header).
#include "core/scene/gltf_assimp_input.h"

#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

namespace facet {

namespace {

using json = nlohmann::json;

void drop_extension(json& doc, const char* list, const std::string& name) {
    auto it = doc.find(list);
    if (it == doc.end() || !it->is_array()) return;
    json kept = json::array();
    for (const auto& e : *it)
        if (!(e.is_string() && e.get<std::string>() == name)) kept.push_back(e);
    *it = kept;
}

void strip(json& doc) {
    doc.erase("skins");
    doc.erase("animations");
    drop_extension(doc, "extensionsUsed", "KHR_draco_mesh_compression");
    drop_extension(doc, "extensionsRequired", "KHR_draco_mesh_compression");
    if (auto nodes = doc.find("nodes"); nodes != doc.end() && nodes->is_array())
        for (auto& n : *nodes)
            if (n.is_object()) {
                n.erase("skin");
                n.erase("weights");
            }
    if (auto meshes = doc.find("meshes"); meshes != doc.end() && meshes->is_array())
        for (auto& m : *meshes) {
            if (!m.is_object()) continue;
            m.erase("weights");
            auto prims = m.find("primitives");
            if (prims == m.end() || !prims->is_array()) continue;
            for (auto& p : *prims) {
                if (!p.is_object()) continue;
                p.erase("targets");
                if (auto e = p.find("extensions"); e != p.end() && e->is_object()) e->erase("KHR_draco_mesh_compression");
                auto attrs = p.find("attributes");
                if (attrs == p.end() || !attrs->is_object()) continue;
                json kept = json::object();
                for (auto it = attrs->begin(); it != attrs->end(); ++it)
                    if (it.key().rfind("JOINTS_", 0) != 0 && it.key().rfind("WEIGHTS_", 0) != 0) kept[it.key()] = it.value();
                *attrs = kept;
            }
        }
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    const std::size_t at = out.size();
    out.resize(at + 4);
    std::memcpy(out.data() + at, &v, 4);
}

}  // namespace

std::vector<std::uint8_t> gltf_for_assimp(std::span<const std::uint8_t> bytes, bool is_glb) {
    if (!is_glb) {
        json doc = json::parse(bytes.begin(), bytes.end());
        strip(doc);
        const std::string text = doc.dump();
        return std::vector<std::uint8_t>(text.begin(), text.end());
    }
    std::uint32_t length = 0, json_len = 0;
    std::memcpy(&length, bytes.data() + 8, 4);
    std::memcpy(&json_len, bytes.data() + 12, 4);
    const auto* j = bytes.data() + 20;
    json doc = json::parse(j, j + json_len);
    strip(doc);
    std::string text = doc.dump();
    while (text.size() % 4) text.push_back(' ');  // chunks are 4-byte aligned, JSON padded with spaces
    const std::size_t rest = 20 + std::size_t(json_len);  // the chunks after JSON, copied as they are
    const std::size_t end = std::min<std::size_t>(length, bytes.size());
    std::vector<std::uint8_t> out;
    out.insert(out.end(), bytes.begin(), bytes.begin() + 8);  // magic, version
    put_u32(out, std::uint32_t(12 + 8 + text.size() + (end > rest ? end - rest : 0)));
    put_u32(out, std::uint32_t(text.size()));
    put_u32(out, 0x4E4F534A);  // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    if (end > rest) out.insert(out.end(), bytes.begin() + std::ptrdiff_t(rest), bytes.begin() + std::ptrdiff_t(end));
    return out;
}

}  // namespace facet
