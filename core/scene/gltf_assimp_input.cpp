// The glTF copy for Assimp: geometry deformation and compression removed (see the header).
#include "core/scene/gltf_assimp_input.h"

#include <cstring>
#include <map>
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

// Every primitive's geometry becomes one shared 3-vertex dummy: Assimp still meets each primitive
// (its material and mode, so its material order is the one GltfInfo replays) but reads no
// accessor of the file; only the buffers and views that images need are kept (a .glb's buffer 0,
// its BIN chunk, keeps index 0).
void strip(json& doc, bool is_glb) {
    doc.erase("skins");
    doc.erase("animations");
    for (const char* ext : {"KHR_draco_mesh_compression", "EXT_meshopt_compression",
                            "KHR_mesh_quantization", "EXT_mesh_gpu_instancing"}) {
        drop_extension(doc, "extensionsUsed", ext);
        drop_extension(doc, "extensionsRequired", ext);
    }
    const json views = doc.contains("bufferViews") && doc["bufferViews"].is_array()
                           ? doc["bufferViews"]
                           : json::array();
    const json buffers =
        doc.contains("buffers") && doc["buffers"].is_array() ? doc["buffers"] : json::array();
    json new_views = json::array(), new_buffers = json::array();
    std::map<std::int64_t, std::int64_t> view_map, buffer_map;
    if (is_glb && !buffers.empty()) {
        new_buffers.push_back(buffers[0]);
        buffer_map[0] = 0;
    }
    if (auto images = doc.find("images"); images != doc.end() && images->is_array())
        for (auto& im : *images) {
            if (!im.is_object() || !im.contains("bufferView") ||
                !im["bufferView"].is_number_integer())
                continue;
            const std::int64_t v = im["bufferView"].get<std::int64_t>();
            if (v < 0 || std::size_t(v) >= views.size()) continue;  // validated already; kept safe
            if (!view_map.count(v)) {
                json view = views[std::size_t(v)];
                view.erase("extensions");
                const std::int64_t b = view.value("buffer", std::int64_t(0));
                if (!buffer_map.count(b) && b >= 0 && std::size_t(b) < buffers.size()) {
                    buffer_map[b] = std::int64_t(new_buffers.size());
                    new_buffers.push_back(buffers[std::size_t(b)]);
                }
                view["buffer"] = buffer_map[b];
                view_map[v] = std::int64_t(new_views.size());
                new_views.push_back(view);
            }
            im["bufferView"] = view_map[v];
        }
    // The dummy: 3 zero positions in a 36-byte data uri.
    new_buffers.push_back({{"byteLength", 36},
                           {"uri", "data:application/octet-stream;base64,"
                                   "AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA"}});
    new_views.push_back({{"buffer", new_buffers.size() - 1}, {"byteLength", 36}});
    doc["buffers"] = new_buffers;
    doc["bufferViews"] = new_views;
    doc["accessors"] = json::array({{{"bufferView", new_views.size() - 1},
                                     {"componentType", 5126},
                                     {"count", 3},
                                     {"type", "VEC3"},
                                     {"min", {0, 0, 0}},
                                     {"max", {0, 0, 0}}}});
    if (auto nodes = doc.find("nodes"); nodes != doc.end() && nodes->is_array())
        for (auto& n : *nodes)
            if (n.is_object()) {
                n.erase("skin");
                n.erase("weights");
                if (auto e = n.find("extensions"); e != n.end() && e->is_object())
                    e->erase("EXT_mesh_gpu_instancing");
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
                p.erase("indices");
                p.erase("extensions");
                p["attributes"] = {{"POSITION", 0}};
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
        strip(doc, false);
        const std::string text = doc.dump();
        return std::vector<std::uint8_t>(text.begin(), text.end());
    }
    std::uint32_t length = 0, json_len = 0;
    std::memcpy(&length, bytes.data() + 8, 4);
    std::memcpy(&json_len, bytes.data() + 12, 4);
    const auto* j = bytes.data() + 20;
    json doc = json::parse(j, j + json_len);
    strip(doc, true);
    std::string text = doc.dump();
    while (text.size() % 4)
        text.push_back(' ');  // chunks are 4-byte aligned, JSON padded with spaces
    const std::size_t rest =
        20 + std::size_t(json_len);  // the chunks after JSON, copied as they are
    const std::size_t end = std::min<std::size_t>(length, bytes.size());
    std::vector<std::uint8_t> out;
    out.insert(out.end(), bytes.begin(), bytes.begin() + 8);  // magic, version
    put_u32(out, std::uint32_t(12 + 8 + text.size() + (end > rest ? end - rest : 0)));
    put_u32(out, std::uint32_t(text.size()));
    put_u32(out, 0x4E4F534A);  // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    if (end > rest)
        out.insert(out.end(), bytes.begin() + std::ptrdiff_t(rest),
                   bytes.begin() + std::ptrdiff_t(end));
    return out;
}

}  // namespace facet
