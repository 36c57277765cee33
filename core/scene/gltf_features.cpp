// The glTF feature report, read from the JSON (precise: Assimp 5.2.5 drops or merges much of it).
#include "core/scene/gltf_features.h"

#include <algorithm>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "core/log.h"
#include "core/scene/import.h"

namespace facet {

namespace {

using json = nlohmann::json;

// extensionsUsed / extensionsRequired: an array of strings, else a SceneError with the pointer.
std::vector<std::string> name_list(const json& doc, const char* key, const std::string& name) {
    std::vector<std::string> out;
    auto it = doc.find(key);
    if (it == doc.end()) return out;
    if (!it->is_array())
        throw SceneError(log::format("{}: /{}: must be an array of extension names", name, key));
    for (std::size_t i = 0; i < it->size(); ++i) {
        if (!(*it)[i].is_string())
            throw SceneError(
                log::format("{}: /{}/{}: must be a string (an extension name)", name, key, i));
        out.push_back((*it)[i].get<std::string>());
    }
    return out;
}

// Which objects of which top-level array carry each extension: owners[ext][collection] = indices.
using Owners = std::map<std::string, std::map<std::string, std::set<std::size_t>>>;

void collect_extensions(const json& j, const std::string& collection, std::size_t index,
                        Owners& owners) {
    if (j.is_object()) {
        for (auto it = j.begin(); it != j.end(); ++it) {
            if (it.key() == "extensions" && it.value().is_object()) {
                for (auto e = it.value().begin(); e != it.value().end(); ++e) {
                    auto& by = owners[e.key()];
                    if (!collection.empty()) by[collection].insert(index);
                }
            }
            if (it.key() != "extras") collect_extensions(it.value(), collection, index, owners);
        }
    } else if (j.is_array()) {
        for (const auto& v : j)
            collect_extensions(v, collection, index, owners);
    }
}

Owners extension_owners(const json& doc) {
    Owners owners;
    for (auto it = doc.begin(); it != doc.end(); ++it) {
        if (it.value().is_array()) {
            for (std::size_t i = 0; i < it.value().size(); ++i)
                collect_extensions(it.value()[i], it.key(), i, owners);
        } else if (it.key() == "extensions" && it.value().is_object()) {
            for (auto e = it.value().begin(); e != it.value().end(); ++e)
                owners[e.key()];
            for (auto e = it.value().begin(); e != it.value().end(); ++e)
                collect_extensions(e.value(), "", 0, owners);
        }
    }
    return owners;
}

void add_extensions(const json& doc, const std::string& name, std::vector<FileFeature>& out) {
    const auto used = name_list(doc, "extensionsUsed", name);
    const auto required = name_list(doc, "extensionsRequired", name);
    const Owners owners = extension_owners(doc);
    std::vector<std::string> names = used;
    auto add_name = [&](const std::string& n) {
        if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    };
    for (const auto& n : required)
        add_name(n);
    for (const auto& [n, by] : owners)
        add_name(n);
    for (const auto& n : names) {
        FileFeature f = gltf_extension_support(n);
        if (auto it = std::find(required.begin(), required.end(), n); it != required.end())
            f.required_index = int(it - required.begin());
        if (auto o = owners.find(n); o != owners.end()) {
            for (const auto& [collection, indices] : o->second)
                if (int(indices.size()) > f.count) {
                    f.count = int(indices.size());
                    f.unit = collection;
                }
        }
        out.push_back(f);
    }
}

FileFeature attribute_feature(const std::string& attr) {
    FileFeature f;
    f.kind = "attribute";
    f.name = attr;
    f.unit = "primitives";
    if (attr == "POSITION" || attr == "NORMAL" || attr == "TANGENT" || attr == "TEXCOORD_0") {
        f.support = Support::Supported;
        f.effect = "used";
    } else if (attr.rfind("TEXCOORD_", 0) == 0) {
        // gltf_geometry.cpp puts the (at most two) sets a material uses into Facet's two uv
        // slots; a material using more is warned about by name there.
        f.support = Support::Supported;
        f.effect =
            "used by the texture slots that name it (a material's sets go into two uv slots)";
    } else if (attr == "COLOR_0") {
        f.support = Support::Supported;
        f.effect = "multiplies base colour and alpha";
    } else if (attr.rfind("COLOR_", 0) == 0) {
        f.effect = "only COLOR_0 is drawn";
    } else if (attr.rfind("JOINTS_", 0) == 0 || attr.rfind("WEIGHTS_", 0) == 0) {
        f.support = Support::Supported;
        f.effect = "skinned into the rest pose (see skins)";
    } else {
        f.effect = "not read";
    }
    return f;
}

FileFeature counted(const char* kind, const std::string& name, int count, const char* effect) {
    FileFeature f;
    f.kind = kind;
    f.name = name;
    f.count = count;
    f.effect = effect;
    return f;
}

// What Facet does with each KHR_lights_punctual kind (units as the extension defines them).
const char* light_effect(const std::string& kind) {
    if (kind == "directional") return "drawn: intensity in lux, shadow-casting";
    if (kind == "point") return "drawn: intensity in candela, range, shadow-casting";
    return "drawn: intensity in candela, range, inner and outer cone, shadow-casting";
}

}  // namespace

std::vector<FileFeature> scan_gltf_features(const json& doc, const std::string& name) {
    std::vector<FileFeature> out;
    add_extensions(doc, name, out);

    // Attributes: counted per primitive; morph targets per mesh. Types were validated already.
    std::map<std::string, int> attributes;
    int morph_meshes = 0;
    if (auto meshes = doc.find("meshes"); meshes != doc.end() && meshes->is_array()) {
        for (const auto& m : *meshes) {
            auto prims = m.find("primitives");
            if (prims == m.end() || !prims->is_array()) continue;
            bool morph = false;
            for (const auto& p : *prims) {
                if (auto a = p.find("attributes"); a != p.end() && a->is_object())
                    for (auto it = a->begin(); it != a->end(); ++it)
                        ++attributes[it.key()];
                if (auto t = p.find("targets"); t != p.end() && t->is_array() && !t->empty())
                    morph = true;
            }
            morph_meshes += morph;
        }
    }
    for (const auto& [attr, n] : attributes) {
        FileFeature f = attribute_feature(attr);
        f.count = n;
        out.push_back(f);
    }
    if (morph_meshes > 0) {
        FileFeature f = counted("morph targets", "", morph_meshes,
                                "blended at the default weights (the node's, else the mesh's)");
        f.support = Support::Supported;
        f.unit = "meshes";
        out.push_back(f);
    }
    auto size_of = [&](const char* key) {
        auto it = doc.find(key);
        return it != doc.end() && it->is_array() ? int(it->size()) : 0;
    };
    if (int n = size_of("skins")) {
        FileFeature f =
            counted("skin", "", n, "applied in the rest pose the nodes define (no animation)");
        f.support = Support::Supported;
        out.push_back(f);
    }
    if (int n = size_of("animations"))
        out.push_back(counted(
            "animation", "", n,
            "the static rest pose is drawn (skins and morph weights as the file sets them)"));

    // Light kinds and orthographic cameras, counted per node that uses them (as they are drawn).
    const json* lights = nullptr;
    if (auto ext = doc.find("extensions"); ext != doc.end() && ext->is_object())
        if (auto lp = ext->find("KHR_lights_punctual"); lp != ext->end() && lp->is_object())
            if (auto l = lp->find("lights"); l != lp->end() && l->is_array()) lights = &*l;
    const json* cameras =
        doc.contains("cameras") && doc["cameras"].is_array() ? &doc["cameras"] : nullptr;
    std::map<std::string, int> light_kinds;
    int ortho = 0;
    if (auto nodes = doc.find("nodes"); nodes != doc.end() && nodes->is_array()) {
        for (const auto& n : *nodes) {
            if (!n.is_object()) continue;
            if (auto c = n.find("camera"); cameras && c != n.end() && c->is_number_unsigned() &&
                                           c->get<std::size_t>() < cameras->size()) {
                const json& cam = (*cameras)[c->get<std::size_t>()];
                if (cam.is_object() && cam.value("type", "") == "orthographic") ++ortho;
            }
            auto ext = n.find("extensions");
            if (!lights || ext == n.end() || !ext->is_object()) continue;
            auto lp = ext->find("KHR_lights_punctual");
            if (lp == ext->end() || !lp->is_object()) continue;
            auto li = lp->find("light");
            if (li == lp->end() || !li->is_number_unsigned() ||
                li->get<std::size_t>() >= lights->size())
                continue;
            const json& l = (*lights)[li->get<std::size_t>()];
            std::string type = l.is_object() && l.contains("type") && l["type"].is_string()
                                   ? l["type"].get<std::string>()
                                   : "";
            // A missing or unknown type is an error of read_gltf_info (core/scene/gltf_lights.h).
            if (type == "directional" || type == "point" || type == "spot") ++light_kinds[type];
        }
    }
    for (const auto& [kind, n] : light_kinds) {
        FileFeature f = counted("light", kind, n, light_effect(kind));
        f.support = Support::Supported;
        out.push_back(f);
    }
    if (ortho)
        out.push_back(
            counted("camera", "orthographic", ortho, "skipped (Facet's cameras are perspective)"));
    return out;
}

void check_required_extensions(const std::vector<FileFeature>& features, const std::string& name,
                               bool allow) {
    if (allow) return;
    for (const auto& f : features) {
        if (f.kind != "extension" || f.required_index < 0 || f.support == Support::Supported)
            continue;
        throw SceneError(log::format("{}: /extensionsRequired/{}: the file requires {}, which "
                                     "Facet does not support ({}: {}); "
                                     "--allow-unsupported renders it anyway",
                                     name, f.required_index, f.name, support_name(f.support),
                                     f.effect));
    }
}

}  // namespace facet
