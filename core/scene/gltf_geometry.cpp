// glTF primitives → MeshData in the file's rest pose (see gltf_geometry.h).
#include "core/scene/gltf_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "core/log.h"
#include "core/scene/gltf_accessor.h"
#include "core/scene/gltf_deform.h"
#include "core/scene/gltf_draco.h"
#include "core/scene/tangents.h"

namespace facet {

using json = nlohmann::json;

int gltf_uv_slot(const GltfGeometry& g, int material, int set) {
    if (material < 0 || std::size_t(material) >= g.uv_slot.size()) return std::clamp(set, 0, 1);
    const auto& slots = g.uv_slot[std::size_t(material)];
    return set >= 0 && std::size_t(set) < slots.size() ? slots[std::size_t(set)] : 0;
}

namespace {

const json& array_of(const json& obj, const char* key) {
    static const json empty = json::array();
    auto it = obj.find(key);
    return it != obj.end() && it->is_array() ? *it : empty;
}

json parse_doc(std::span<const std::uint8_t> bytes, bool is_glb) {
    if (!is_glb) return json::parse(bytes.begin(), bytes.end());
    std::uint32_t len = 0;
    std::memcpy(&len, bytes.data() + 12, 4);  // the JSON chunk, validated by read_gltf_info
    const auto* p = bytes.data() + 20;
    return json::parse(p, p + len);
}

glm::mat4 local_matrix(const json& node) {
    if (auto m = node.find("matrix"); m != node.end() && m->is_array() && m->size() == 16) {
        float v[16];
        for (std::size_t i = 0; i < 16; ++i)
            v[i] = (*m)[i].is_number() ? (*m)[i].get<float>() : 0.0f;
        return glm::make_mat4(v);
    }
    auto vec = [&](const char* key, std::size_t n, glm::vec4 def) {
        auto it = node.find(key);
        if (it == node.end() || !it->is_array() || it->size() != n) return def;
        for (std::size_t i = 0; i < n; ++i)
            def[int(i)] = (*it)[i].is_number() ? (*it)[i].get<float>() : def[int(i)];
        return def;
    };
    const glm::vec4 t = vec("translation", 3, glm::vec4(0.0f));
    const glm::vec4 q = vec("rotation", 4, glm::vec4(0, 0, 0, 1));
    const glm::vec4 s = vec("scale", 3, glm::vec4(1.0f));
    // Not re-normalized: a file's slightly non-unit quaternion (TextureEncodingTest's
    // (0, 0, 0.707, 0.707)) gives the matrix Assimp and the Khronos renderer build from it.
    glm::quat rot(q.w, q.x, q.y, q.z);
    if (!(glm::length(q) > 0.0f)) rot = glm::quat(1, 0, 0, 0);
    return glm::translate(glm::mat4(1.0f), glm::vec3(t)) * glm::mat4_cast(rot) *
           glm::scale(glm::mat4(1.0f), glm::vec3(s));
}

// The texCoord sets material `m` samples, in Facet's slots (base colour, metallic-roughness,
// normal, occlusion, emissive); KHR_texture_transform's texCoord overrides the slot's own.
std::set<int> material_sets(const json& m) {
    std::set<int> out;
    auto add = [&](const json& owner, const char* key) {
        auto it = owner.find(key);
        if (it == owner.end() || !it->is_object()) return;
        int set = int(std::max<std::int64_t>(0, json_int_or(*it, "texCoord", 0)));
        if (auto e = it->find("extensions"); e != it->end() && e->is_object())
            if (auto tt = e->find("KHR_texture_transform"); tt != e->end() && tt->is_object())
                set = int(std::max<std::int64_t>(0, json_int_or(*tt, "texCoord", set)));
        out.insert(set);
    };
    if (auto pbr = m.find("pbrMetallicRoughness"); pbr != m.end() && pbr->is_object()) {
        add(*pbr, "baseColorTexture");
        add(*pbr, "metallicRoughnessTexture");
    }
    add(m, "normalTexture");
    add(m, "occlusionTexture");
    add(m, "emissiveTexture");
    // The layered extensions' maps (core/scene/gltf_json.cpp reads them).
    static const std::pair<const char*, std::vector<const char*>> kLayered[] = {
        {"KHR_materials_specular", {"specularTexture", "specularColorTexture"}},
        {"KHR_materials_clearcoat",
         {"clearcoatTexture", "clearcoatRoughnessTexture", "clearcoatNormalTexture"}},
        {"KHR_materials_sheen", {"sheenColorTexture", "sheenRoughnessTexture"}},
        {"KHR_materials_transmission", {"transmissionTexture"}},
        {"KHR_materials_volume", {"thicknessTexture"}},
        {"KHR_materials_iridescence", {"iridescenceTexture", "iridescenceThicknessTexture"}},
        {"KHR_materials_anisotropy", {"anisotropyTexture"}}};
    if (auto e = m.find("extensions"); e != m.end() && e->is_object())
        for (const auto& [ext, keys] : kLayered)
            if (auto x = e->find(ext); x != e->end() && x->is_object())
                for (const char* key : keys)
                    add(*x, key);
    return out;
}

int normal_set(const json& m) {
    auto it = m.find("normalTexture");
    if (it == m.end() || !it->is_object()) return 0;
    int set = int(std::max<std::int64_t>(0, json_int_or(*it, "texCoord", 0)));
    if (auto e = it->find("extensions"); e != it->end() && e->is_object())
        if (auto tt = e->find("KHR_texture_transform"); tt != e->end() && tt->is_object())
            set = int(std::max<std::int64_t>(0, json_int_or(*tt, "texCoord", set)));
    return set;
}

class Builder {
public:
    Builder(const json& doc, const GltfAccessors& acc, const ImportOptions& opt,
            const std::string& name, GltfGeometry& out)
        : doc_(doc), acc_(acc), opt_(opt), name_(name), out_(out) {}

    void uv_slots();
    void world_matrices();
    void instances();

private:
    // One glTF mesh as MeshData (one per primitive) under `weights`, skinned by `skin` (-1:
    // none) with `node` the skinned node (its world matrix is used for unskinned primitives).
    std::vector<int> build_mesh(std::size_t mesh, const std::vector<float>& weights,
                                std::int64_t skin, std::size_t node);
    bool build_primitive(std::size_t mesh, std::size_t p, const std::vector<float>& weights,
                         std::int64_t skin, std::size_t node, MeshData& out);
    std::vector<glm::mat4> joint_matrices(std::int64_t skin);

    const json& doc_;
    const GltfAccessors& acc_;
    const ImportOptions& opt_;
    const std::string& name_;
    GltfGeometry& out_;
    std::vector<glm::mat4> world_;
    std::map<std::int64_t, std::vector<glm::mat4>> joints_;
    int skipped_modes_ = 0;
};

void Builder::uv_slots() {
    const json& materials = array_of(doc_, "materials");
    out_.uv_slot.resize(materials.size());
    out_.uv_source.assign(materials.size(), {0, 1});
    for (std::size_t i = 0; i < materials.size(); ++i) {
        const std::set<int> sets =
            materials[i].is_object() ? material_sets(materials[i]) : std::set<int>{};
        const int top = sets.empty() ? 1 : std::max(1, *sets.rbegin());
        auto& slots = out_.uv_slot[i];
        slots.assign(std::size_t(top) + 1, 0);
        if (sets.empty() || *sets.rbegin() <= 1) {
            slots[0] = 0;
            slots[1] = 1;
            continue;
        }
        // A material using sets beyond 1: its sets, in order, into slots 0 and 1.
        int slot = 0;
        std::string dropped;
        for (int set : sets) {
            if (slot < 2) out_.uv_source[i][std::size_t(slot)] = set;
            if (slot == 0) out_.uv_source[i][1] = set;  // a second slot, if any, overrides
            if (slot < 2)
                slots[std::size_t(set)] = slot++;
            else
                dropped += (dropped.empty() ? "" : ", ") + std::to_string(set);
        }
        if (!dropped.empty())
            out_.warnings.push_back(
                log::format("{}: /materials/{}: uses {} texCoord sets; Facet has two uv slots, so "
                            "TEXCOORD_{} read{} TEXCOORD_{}",
                            name_, i, sets.size(), dropped,
                            dropped.find(',') == std::string::npos ? "s" : "", *sets.begin()));
    }
}

void Builder::world_matrices() {
    const json& nodes = array_of(doc_, "nodes");
    std::vector<int> parent(nodes.size(), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i)
        for (const auto& c : array_of(nodes[i], "children"))
            if (c.is_number_integer() && c.get<std::int64_t>() >= 0 &&
                std::size_t(c.get<std::int64_t>()) < nodes.size())
                parent[std::size_t(c.get<std::int64_t>())] = int(i);
    // The tree was validated (one parent each, no cycles, bounded depth): walk up from each node.
    world_.assign(nodes.size(), glm::mat4(1.0f));
    std::vector<char> done(nodes.size(), 0);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        std::vector<std::size_t> chain;
        for (int n = int(i); n >= 0 && !done[std::size_t(n)]; n = parent[std::size_t(n)])
            chain.push_back(std::size_t(n));
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            const int p = parent[*it];
            world_[*it] =
                (p >= 0 ? world_[std::size_t(p)] : glm::mat4(1.0f)) * local_matrix(nodes[*it]);
            done[*it] = 1;
        }
    }
}

std::vector<glm::mat4> Builder::joint_matrices(std::int64_t skin) {
    if (auto it = joints_.find(skin); it != joints_.end()) return it->second;
    const json& s = array_of(doc_, "skins")[std::size_t(skin)];
    const std::string sp = log::format("/skins/{}", skin);
    const json& joints = array_of(s, "joints");
    std::vector<glm::mat4> out(joints.size(), glm::mat4(1.0f));
    FloatAccessor ibm;
    if (const auto a = json_int_or(s, "inverseBindMatrices", -1); a >= 0) {
        ibm = acc_.floats(a, "MAT4", sp + "/inverseBindMatrices");
        if (ibm.count < joints.size())
            acc_.fail(sp + "/inverseBindMatrices",
                      log::format("{} matrices for {} joints", ibm.count, joints.size()));
    }
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const auto n = joints[j].is_number_integer() ? joints[j].get<std::int64_t>() : -1;
        if (n < 0 || std::size_t(n) >= world_.size())
            acc_.fail(log::format("{}/joints/{}", sp, j), "expected a node index");
        const glm::mat4 inv = ibm.count ? glm::make_mat4(ibm.at(j)) : glm::mat4(1.0f);
        out[j] = world_[std::size_t(n)] * inv;
    }
    joints_[skin] = out;
    return out;
}

bool Builder::build_primitive(std::size_t mi, std::size_t p, const std::vector<float>& weights,
                              std::int64_t skin, std::size_t node, MeshData& mesh) {
    const json& m = array_of(doc_, "meshes")[mi];
    const json& prim = array_of(m, "primitives")[p];
    const std::string pp = log::format("/meshes/{}/primitives/{}", mi, p);
    const std::int64_t mode = json_int_or(prim, "mode", 4);
    if (mode < 4 || mode > 6) {  // points and lines: Facet draws triangles
        ++skipped_modes_;
        return false;
    }
    const json& attrs = prim["attributes"];
    auto attr = [&](const std::string& key) { return json_int_or(attrs, key.c_str(), -1); };
    // KHR_draco_mesh_compression: the attributes it names (and the indices) come from the
    // payload; the accessors only describe them.
    DracoPrimitive draco;
    bool compressed = false;
    if (auto e = prim.find("extensions");
        e != prim.end() && e->is_object() && e->contains("KHR_draco_mesh_compression")) {
        const json& d = (*e)["KHR_draco_mesh_compression"];
        const std::string dp = pp + "/extensions/KHR_draco_mesh_compression";
        if (!d.is_object()) acc_.fail(dp, "expected an object");
        const auto view = json_int_or(d, "bufferView", -1);
        if (view < 0) acc_.fail(dp + "/bufferView", "expected a bufferView index");
        draco =
            decode_draco(acc_.view(view, dp + "/bufferView"),
                         d.contains("attributes") ? d["attributes"] : json::object(), name_, dp);
        compressed = true;
    }
    auto fetch = [&](const std::string& key, const char* type) -> FloatAccessor {
        if (compressed) {
            if (auto it = draco.attributes.find(key); it != draco.attributes.end()) {
                static const std::map<std::string, int> kComponents = {
                    {"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}};
                const auto want = kComponents.find(type);
                if (want != kComponents.end() && it->second.components != want->second)
                    acc_.fail(pp + "/extensions/KHR_draco_mesh_compression/attributes/" + key,
                              log::format("{} components decoded, {} needs {}",
                                          it->second.components, type, want->second));
                return it->second;
            }
        }
        return acc_.floats(attr(key), type, pp + "/attributes/" + key);
    };

    // Positions that are all zeros (no bufferView, no sparse, not compressed) draw nothing, and a
    // count of millions would only cost memory (gltf_json.cpp bounds such counts at 2^24).
    if (!compressed || !draco.attributes.count("POSITION")) {
        const json& a = doc_["accessors"][std::size_t(attr("POSITION"))];
        if (!a.contains("bufferView") && !a.contains("sparse"))
            acc_.fail(pp + "/attributes/POSITION",
                      "the accessor has no data (no bufferView, no sparse, no compression)");
    }
    const FloatAccessor pos = fetch("POSITION", "VEC3");
    const std::size_t n = pos.count;
    auto read = [&](const char* key, const char* type) -> FloatAccessor {
        if (attr(key) < 0) return {};
        FloatAccessor f = fetch(key, type);
        if (f.count != n)
            acc_.fail(pp + "/attributes/" + key,
                      log::format("{} elements, POSITION has {}", f.count, n));
        return f;
    };
    const FloatAccessor normal = read("NORMAL", "VEC3");
    const FloatAccessor tangent = read("TANGENT", "VEC4");

    mesh.name = m.contains("name") && m["name"].is_string() ? m["name"].get<std::string>()
                                                            : log::format("mesh {}", mi);
    if (array_of(m, "primitives").size() > 1) mesh.name += "-" + std::to_string(p);
    const std::int64_t material = json_int_or(prim, "material", -1);
    mesh.material = int(material);

    // The attributes behind the two uv slots: the material's sets (uv_slots()).
    int src[2] = {0, 1};
    if (material >= 0 && std::size_t(material) < out_.uv_source.size()) {
        src[0] = out_.uv_source[std::size_t(material)][0];
        src[1] = out_.uv_source[std::size_t(material)][1];
    }
    FloatAccessor uv[2];
    for (int s = 0; s < 2; ++s)
        uv[s] = read(("TEXCOORD_" + std::to_string(src[s])).c_str(), "VEC2");
    if (!uv[1].count) uv[1] = uv[0];

    mesh.vertices.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        Vertex& v = mesh.vertices[i];
        v.position = glm::make_vec3(pos.at(i));
        if (normal.count) v.normal = glm::make_vec3(normal.at(i));
        if (tangent.count) v.tangent = glm::make_vec4(tangent.at(i));
        for (int s = 0; s < 2; ++s) {
            if (!uv[s].count) continue;
            glm::vec2 t = glm::make_vec2(uv[s].at(i));
            if (opt_.flip_v) t.y = 1.0f - t.y;
            (s == 0 ? v.uv0 : v.uv1) = t;
        }
    }
    if (const auto c = attr("COLOR_0"); c >= 0) {
        const FloatAccessor col = fetch("COLOR_0", "");
        if (col.count != n || (col.components != 3 && col.components != 4))
            acc_.fail(pp + "/attributes/COLOR_0",
                      "expected a VEC3 or VEC4 accessor with one colour per vertex");
        mesh.colors.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            glm::vec4 v(1.0f);
            for (int k = 0; k < col.components; ++k)
                v[k] = col.at(i)[k];
            for (int k = 0; k < 4; ++k)
                v[k] = std::isfinite(v[k]) ? std::max(v[k], 0.0f) : 1.0f;
            mesh.colors[i] = v;
        }
    }

    // Triangles from the indices (or the vertex order), strips and fans unrolled.
    std::vector<std::uint32_t> idx;
    if (const auto ia = json_int_or(prim, "indices", -1); ia >= 0 || compressed) {
        idx = compressed ? std::move(draco.indices) : acc_.indices(ia, pp + "/indices");
        for (std::size_t k = 0; k < idx.size(); ++k)
            if (idx[k] >= n)
                acc_.fail(
                    pp + "/indices",
                    log::format("index {} is {}, the primitive has {} vertices", k, idx[k], n));
    } else {
        idx.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            idx[i] = std::uint32_t(i);
    }
    if (mode == 4) {
        idx.resize(idx.size() / 3 * 3);
        mesh.indices = std::move(idx);
    } else {
        for (std::size_t i = 0; i + 2 < idx.size(); ++i) {
            if (mode == 5) {  // strip: every other triangle reversed, so all face one way
                mesh.indices.insert(mesh.indices.end(),
                                    {idx[i], idx[i + 1 + i % 2], idx[i + 2 - i % 2]});
            } else {
                mesh.indices.insert(mesh.indices.end(), {idx[i + 1], idx[i + 2], idx[0]});
            }
        }
    }
    if (mesh.indices.empty()) return false;

    // Morph targets at the default weights.
    const json& targets = array_of(prim, "targets");
    if (!targets.empty() && !weights.empty()) {
        std::vector<MorphTarget> morph(targets.size());
        for (std::size_t t = 0; t < targets.size(); ++t) {
            const std::string tp = log::format("{}/targets/{}", pp, t);
            auto delta = [&](const char* key, std::vector<glm::vec3>& dst) {
                const auto a = targets[t].is_object() ? json_int_or(targets[t], key, -1) : -1;
                if (a < 0) return;
                const FloatAccessor f = acc_.floats(a, "VEC3", tp + "/" + key);
                if (f.count != n)
                    acc_.fail(tp + "/" + key,
                              log::format("{} elements, POSITION has {}", f.count, n));
                dst.resize(n);
                for (std::size_t i = 0; i < n; ++i)
                    dst[i] = glm::make_vec3(f.at(i));
            };
            delta("POSITION", morph[t].position);
            if (normal.count) delta("NORMAL", morph[t].normal);
            if (tangent.count) delta("TANGENT", morph[t].tangent);
        }
        apply_morph(mesh.vertices, morph, weights);
    }

    // Skin: each vertex under the weighted sum of its joints' matrices.
    if (skin >= 0) {
        std::vector<glm::mat4> per_vertex(n, glm::mat4(0.0f));
        std::vector<float> total(n, 0.0f);
        const std::vector<glm::mat4> jm = joint_matrices(skin);
        for (int set = 0;; ++set) {
            const std::string jk = "JOINTS_" + std::to_string(set),
                              wk = "WEIGHTS_" + std::to_string(set);
            if (attr(jk) < 0 || attr(wk) < 0) break;
            const FloatAccessor j = read(jk.c_str(), "VEC4"), w = read(wk.c_str(), "VEC4");
            for (std::size_t i = 0; i < n; ++i)
                for (int k = 0; k < 4; ++k) {
                    const float wt = w.at(i)[k];
                    if (!(wt != 0.0f) || !std::isfinite(wt)) continue;
                    const auto joint = std::size_t(j.at(i)[k]);
                    if (joint >= jm.size())
                        acc_.fail(pp + "/attributes/" + jk,
                                  log::format("vertex {} names joint {}, skin {} has {}", i, joint,
                                              skin, jm.size()));
                    per_vertex[i] += wt * jm[joint];
                    total[i] += wt;
                }
        }
        // Weights should sum to 1; a vertex with none follows the node, as an unskinned one would.
        for (std::size_t i = 0; i < n; ++i)
            per_vertex[i] = total[i] > 0.0f ? per_vertex[i] / total[i] : world_[node];
        transform_vertices(mesh, per_vertex);
    }

    // Flat normals where the file has none (glTF 3.7.2.1): one vertex per triangle corner.
    if (!normal.count) {
        MeshData flat;
        flat.vertices.reserve(mesh.indices.size());
        for (std::size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
            const Vertex* c[3] = {&mesh.vertices[mesh.indices[f]],
                                  &mesh.vertices[mesh.indices[f + 1]],
                                  &mesh.vertices[mesh.indices[f + 2]]};
            const glm::vec3 fn =
                glm::cross(c[1]->position - c[0]->position, c[2]->position - c[0]->position);
            for (int k = 0; k < 3; ++k) {
                flat.vertices.push_back(*c[k]);
                flat.vertices.back().normal = fn;  // zero for degenerate faces: repaired below
                if (!mesh.colors.empty())
                    flat.colors.push_back(mesh.colors[mesh.indices[f + std::size_t(k)]]);
                flat.indices.push_back(std::uint32_t(flat.vertices.size() - 1));
            }
        }
        mesh.vertices = std::move(flat.vertices);
        mesh.indices = std::move(flat.indices);
        mesh.colors = std::move(flat.colors);
    }
    for (Vertex& v : mesh.vertices)
        if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) ||
            !std::isfinite(v.position.z))
            v.position = glm::vec3(0.0f);
    repair_normals(mesh);
    const bool file_tangents =
        tangent.count && normal.count && !opt_.generate_tangents && !opt_.flip_v;
    if (file_tangents) {
        repair_tangents(mesh);
    } else {
        // The frame follows the uv set the normal map reads.
        const json& mats = array_of(doc_, "materials");
        const int set = material >= 0 && std::size_t(material) < mats.size()
                            ? normal_set(mats[std::size_t(material)])
                            : 0;
        generate_tangents(mesh, gltf_uv_slot(out_, int(material), set));
    }
    mesh.local_bounds = compute_bounds(mesh.vertices);
    return true;
}

std::vector<int> Builder::build_mesh(std::size_t mi, const std::vector<float>& weights,
                                     std::int64_t skin, std::size_t node) {
    std::vector<int> out;
    const json& prims = array_of(array_of(doc_, "meshes")[mi], "primitives");
    for (std::size_t p = 0; p < prims.size(); ++p) {
        MeshData mesh;
        if (!build_primitive(mi, p, weights, skin, node, mesh)) continue;
        out.push_back(int(out_.meshes.size()));
        out_.meshes.push_back(std::move(mesh));
        out_.primitive.emplace_back(int(mi), int(p));
    }
    return out;
}

std::vector<float> weights_of(const json& obj) {
    std::vector<float> w;
    for (const auto& x : array_of(obj, "weights"))
        w.push_back(x.is_number() ? x.get<float>() : 0.0f);
    return w;
}

void Builder::instances() {
    const json& nodes = array_of(doc_, "nodes");
    const json& meshes = array_of(doc_, "meshes");
    const json& scenes = array_of(doc_, "scenes");
    const std::int64_t si = std::max<std::int64_t>(0, json_int_or(doc_, "scene", 0));
    if (std::size_t(si) >= scenes.size()) return;
    // Built once per (mesh, skin, weights): instancing shares the unskinned, unmorphed meshes.
    std::map<std::tuple<std::int64_t, std::int64_t, std::vector<float>>, std::vector<int>> built;
    std::set<std::int64_t> morphed;
    // Depth first, the last child (and the last root) first: the order the Assimp path drew
    // instances in, which earlier tests and pictures were made with.
    std::vector<std::size_t> stack;
    for (const auto& r : array_of(scenes[std::size_t(si)], "nodes"))
        stack.push_back(std::size_t(r.get<std::int64_t>()));
    std::vector<std::size_t> order;
    while (!stack.empty()) {
        const std::size_t ni = stack.back();
        stack.pop_back();
        order.push_back(ni);
        const json& cs = array_of(nodes[ni], "children");
        for (const auto& c : cs)
            stack.push_back(std::size_t(c.get<std::int64_t>()));
    }
    for (std::size_t ni : order) {
        const json& n = nodes[ni];
        const std::int64_t mi = json_int_or(n, "mesh", -1);
        if (mi < 0 || std::size_t(mi) >= meshes.size()) continue;
        const std::int64_t skin = json_int_or(n, "skin", -1);
        std::vector<float> weights = weights_of(n);
        if (weights.empty()) weights = weights_of(meshes[std::size_t(mi)]);
        bool has_targets = false;
        for (const auto& p : array_of(meshes[std::size_t(mi)], "primitives"))
            has_targets |= !array_of(p, "targets").empty();
        if (!has_targets) weights.clear();
        if (has_targets &&
            std::any_of(weights.begin(), weights.end(), [](float w) { return w != 0.0f; }))
            morphed.insert(mi);
        auto key = std::make_tuple(mi, skin, weights);
        auto it = built.find(key);
        if (it == built.end())
            it = built.emplace(key, build_mesh(std::size_t(mi), weights, skin, ni)).first;
        if (skin >= 0) ++out_.skinned_nodes;
        const std::string node_name = n.contains("name") && n["name"].is_string()
                                          ? n["name"].get<std::string>()
                                          : log::format("node {}", ni);
        for (int m : it->second) {
            MeshInstance inst;
            inst.mesh = m;
            // A skinned mesh is in world space already: glTF ignores the skinned node's transform.
            inst.transform = skin >= 0 ? glm::mat4(1.0f) : world_[ni];
            inst.node_name = node_name;
            out_.instances.push_back(inst);
        }
    }
    out_.morphed_meshes = int(morphed.size());
    std::set<std::int64_t> drawn;
    for (const auto& [key, list] : built)
        drawn.insert(std::get<0>(key));
    for (std::int64_t mi : drawn)  // std::set: file order
        for (const auto& p : array_of(meshes[std::size_t(mi)], "primitives")) {
            const int mat = int(json_int_or(p, "material", -1));
            const std::int64_t mode = json_int_or(p, "mode", 4);
            if (mode >= 4 && mode <= 6 &&
                std::find(out_.material_order.begin(), out_.material_order.end(), mat) ==
                    out_.material_order.end())
                out_.material_order.push_back(mat);
        }
    if (skipped_modes_)
        out_.warnings.push_back(
            log::format("{}: {} primitive{} of points or lines not drawn (Facet draws triangles)",
                        name_, skipped_modes_, skipped_modes_ == 1 ? "" : "s"));
}

}  // namespace

GltfGeometry read_gltf_geometry(std::span<const std::uint8_t> bytes, bool is_glb,
                                const std::filesystem::path& base_dir, const std::string& name,
                                const ImportOptions& options) {
    const json doc = parse_doc(bytes, is_glb);
    const GltfBuffers buffers = load_gltf_buffers(doc, bytes, is_glb, base_dir, name);
    const GltfAccessors acc(doc, buffers, name);
    GltfGeometry out;
    Builder b(doc, acc, options, name, out);
    b.uv_slots();
    b.world_matrices();
    b.instances();
    return out;
}

}  // namespace facet
