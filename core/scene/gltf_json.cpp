// glTF JSON side-reader: validation plus the extensions and exact values Assimp 5.2.5 loses.
#include "core/scene/gltf_json.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "core/log.h"
#include "core/scene/gltf_accessor.h"
#include "core/scene/gltf_features.h"
#include "core/scene/gltf_lights.h"
#include "core/scene/gltf_variants.h"
#include "core/scene/import.h"

namespace facet {
namespace {

using json = nlohmann::json;

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;
constexpr int kMaxNodeDepth = 1000;  // Assimp recurses per level
constexpr std::uint64_t kMaxUnbackedCount = 1u << 24;

std::uint32_t read_u32(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;  // glb is little-endian, as is every platform Facet runs on
}

class Reader {
public:
    Reader(std::string name) : name_(std::move(name)) {}

    [[noreturn]] void fail(const std::string& what) const { throw SceneError(name_ + ": " + what); }

    const json& array(const json& obj, const char* key) const {
        static const json empty = json::array();
        auto it = obj.find(key);
        if (it == obj.end()) return empty;
        if (!it->is_array()) fail(log::format("'{}' must be an array", key));
        return *it;
    }
    const json& object_at(const json& arr, std::size_t i, const char* what) const {
        if (!arr[i].is_object()) fail(log::format("{} {} must be an object", what, i));
        return arr[i];
    }
    // Optional non-negative integer property; -1 if absent.
    std::int64_t index(const json& obj, const char* key, const std::string& where) const {
        auto it = obj.find(key);
        if (it == obj.end()) return -1;
        if (!it->is_number_integer() && !it->is_number_unsigned())
            fail(log::format("{}: '{}' must be an integer", where, key));
        const auto v = it->get<std::int64_t>();
        if (v < 0) fail(log::format("{}: '{}' is negative ({})", where, key, v));
        return v;
    }
    std::int64_t ref(const json& obj, const char* key, std::size_t count, const std::string& where,
                     const char* target) const {
        const auto v = index(obj, key, where);
        if (v >= 0 && std::size_t(v) >= count)
            fail(log::format("{}: '{}' refers to {} {}, but the file has {}", where, key, target, v,
                             count));
        return v;
    }
    double number(const json& obj, const char* key, double def, const std::string& where) const {
        auto it = obj.find(key);
        if (it == obj.end()) return def;
        if (!it->is_number()) fail(log::format("{}: '{}' must be a number", where, key));
        const double v = it->get<double>();
        if (!std::isfinite(v)) fail(log::format("{}: '{}' is not finite", where, key));
        return v;
    }
    template <int N>
    glm::vec<N, float> vec(const json& obj, const char* key, glm::vec<N, float> def,
                           const std::string& where) const {
        auto it = obj.find(key);
        if (it == obj.end()) return def;
        if (!it->is_array() || it->size() != std::size_t(N))
            fail(log::format("{}: '{}' must be an array of {} numbers", where, key, N));
        glm::vec<N, float> out(0.0f);
        for (int i = 0; i < N; ++i) {
            if (!(*it)[std::size_t(i)].is_number())
                fail(log::format("{}: '{}' must hold numbers", where, key));
            out[i] = (*it)[std::size_t(i)].get<float>();
            if (!std::isfinite(out[i])) fail(log::format("{}: '{}' is not finite", where, key));
        }
        return out;
    }
    const std::string& name() const { return name_; }

private:
    std::string name_;
};

std::size_t base64_decoded_size(std::string_view data, bool& ok) {
    std::size_t n = 0, pad = 0;
    ok = true;
    for (char c : data) {
        if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
            c == '+' || c == '/' || c == '-' || c == '_') {
            if (pad) ok = false;
            ++n;
        } else if (c == '=') {
            ++pad;
        } else if (c == '\n' || c == '\r' || c == ' ') {
        } else {
            ok = false;
        }
    }
    return n * 3 / 4;
}

std::size_t component_count(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

glm::mat4 node_local_matrix(const Reader& r, const json& node, const std::string& where) {
    auto it = node.find("matrix");
    if (it != node.end()) {
        if (!it->is_array() || it->size() != 16) r.fail(where + ": 'matrix' must have 16 numbers");
        float m[16];
        for (std::size_t i = 0; i < 16; ++i) {
            if (!(*it)[i].is_number()) r.fail(where + ": 'matrix' must hold numbers");
            m[i] = (*it)[i].get<float>();
        }
        return glm::make_mat4(m);  // column-major in glTF and glm alike
    }
    const glm::vec3 t = r.vec<3>(node, "translation", glm::vec3(0.0f), where);
    const glm::vec4 q = r.vec<4>(node, "rotation", glm::vec4(0, 0, 0, 1), where);
    const glm::vec3 s = r.vec<3>(node, "scale", glm::vec3(1.0f), where);
    glm::quat rot(q.w, q.x, q.y, q.z);
    const float len = glm::length(glm::vec4(q));
    rot = len > 0.0f ? rot / len : glm::quat(1, 0, 0, 0);
    glm::mat4 m(1.0f);
    m = glm::translate(m, t);
    m *= glm::mat4_cast(rot);
    m = glm::scale(m, s);
    return m;
}

}  // namespace

namespace {

// A glTF sampler: wrapS / wrapT / magFilter / minFilter as GL enum values. A value the spec does
// not allow is a warning (the default is used), not an error: the file still renders.
TextureSampler read_sampler(const Reader& r, const json& s, const std::string& where,
                            std::vector<std::string>& warnings) {
    TextureSampler out;
    auto wrap = [&](const char* key, TextureWrap& w) {
        const auto v = r.index(s, key, where);
        if (v < 0 || v == 10497)
            w = TextureWrap::Repeat;
        else if (v == 33071)
            w = TextureWrap::ClampToEdge;
        else if (v == 33648)
            w = TextureWrap::MirroredRepeat;
        else
            warnings.push_back(
                log::format("{}: {} {} is not a glTF wrap mode; using REPEAT", where, key, v));
    };
    auto filter = [&](const char* key, TextureFilter& f, bool min) {
        const auto v = r.index(s, key, where);
        if (v < 0) return;
        static constexpr std::pair<std::int64_t, TextureFilter> kFilters[] = {
            {9728, TextureFilter::Nearest},
            {9729, TextureFilter::Linear},
            {9984, TextureFilter::NearestMipmapNearest},
            {9985, TextureFilter::LinearMipmapNearest},
            {9986, TextureFilter::NearestMipmapLinear},
            {9987, TextureFilter::LinearMipmapLinear}};
        for (const auto& [code, value] : kFilters)
            if (code == v && (min || code <= 9729)) {
                f = value;
                return;
            }
        warnings.push_back(log::format("{}: {} {} is not a glTF {} filter; using the default",
                                       where, key, v, min ? "minification" : "magnification"));
    };
    wrap("wrapS", out.wrap_s);
    wrap("wrapT", out.wrap_t);
    filter("magFilter", out.mag_filter, false);
    filter("minFilter", out.min_filter, true);
    return out;
}

}  // namespace

glm::mat3 texture_transform_matrix(glm::vec2 offset, float rotation, glm::vec2 scale) {
    // KHR_texture_transform: uv' = T * R * S * uv, where R rotates the uvs counter-clockwise as
    // seen with v pointing down: u' = c u + s v, v' = -s u + c v.
    const float c = std::cos(rotation), s = std::sin(rotation);
    const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
    const glm::mat3 r(c, -s, 0, s, c, 0, 0, 0, 1);
    const glm::mat3 sc(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    return t * r * sc;
}

namespace {

// KHR_materials_ior, _specular, _clearcoat, _sheen, _transmission, _volume, _iridescence and
// _anisotropy of material `index`.
// A value outside the extension's range is an error naming its JSON pointer (the schema's bounds:
// Facet would otherwise shade something the file cannot mean, e.g. a negative coat).
template <class Tex>
void read_layered_extensions(const Reader& r, const json& ext, std::size_t index, Tex& tex,
                             GltfMaterialInfo& out) {
    const std::string base = log::format("/materials/{}/extensions/", index);
    auto object = [&](const char* name) -> const json* {
        auto it = ext.find(name);
        if (it == ext.end()) return nullptr;
        if (!it->is_object()) r.fail(base + name + ": must be an object");
        return &*it;
    };
    auto in_range = [&](float v, const std::string& pointer, float lo, float hi) {
        if (v < lo || v > hi)
            r.fail(log::format("{}: must be in [{}, {}] (is {})", pointer, lo, hi, v));
        return v;
    };
    auto unit = [&](const json& o, const char* ext_name, const char* key, float def) {
        const std::string w = base + ext_name;
        return in_range(float(r.number(o, key, def, w)), w + "/" + key, 0.0f, 1.0f);
    };
    if (const json* o = object("KHR_materials_ior")) {
        const std::string w = base + "KHR_materials_ior";
        out.ior = float(r.number(*o, "ior", 1.5, w));
        // The schema allows 0 (F0 = 1) or at least 1.
        if (out.ior != 0.0f && out.ior < 1.0f)
            r.fail(log::format("{}/ior: must be 0 or at least 1 (is {})", w, out.ior));
    }
    if (const json* o = object("KHR_materials_specular")) {
        const std::string w = base + "KHR_materials_specular";
        out.specular_strength = unit(*o, "KHR_materials_specular", "specularFactor", 1.0f);
        out.specular_color = r.vec<3>(*o, "specularColorFactor", glm::vec3(1.0f), w);
        for (int c = 0; c < 3; ++c)
            if (out.specular_color[c] < 0.0f)
                r.fail(log::format("{}/specularColorFactor/{}: must not be negative (is {})", w, c,
                                   out.specular_color[c]));
        tex(*o, "specularTexture", out.specular_texture);
        tex(*o, "specularColorTexture", out.specular_color_texture);
    }
    if (const json* o = object("KHR_materials_clearcoat")) {
        const std::string w = base + "KHR_materials_clearcoat";
        out.clearcoat_factor = unit(*o, "KHR_materials_clearcoat", "clearcoatFactor", 0.0f);
        out.clearcoat_roughness =
            unit(*o, "KHR_materials_clearcoat", "clearcoatRoughnessFactor", 0.0f);
        tex(*o, "clearcoatTexture", out.clearcoat_texture);
        tex(*o, "clearcoatRoughnessTexture", out.clearcoat_roughness_texture);
        tex(*o, "clearcoatNormalTexture", out.clearcoat_normal_texture);
        if (auto n = o->find("clearcoatNormalTexture"); n != o->end())
            out.clearcoat_normal_scale =
                float(r.number(*n, "scale", 1.0, w + "/clearcoatNormalTexture"));
    }
    if (const json* o = object("KHR_materials_sheen")) {
        const std::string w = base + "KHR_materials_sheen";
        out.sheen_color = r.vec<3>(*o, "sheenColorFactor", glm::vec3(0.0f), w);
        for (int c = 0; c < 3; ++c)
            in_range(out.sheen_color[c], log::format("{}/sheenColorFactor/{}", w, c), 0.0f, 1.0f);
        out.sheen_roughness = unit(*o, "KHR_materials_sheen", "sheenRoughnessFactor", 0.0f);
        tex(*o, "sheenColorTexture", out.sheen_color_texture);
        tex(*o, "sheenRoughnessTexture", out.sheen_roughness_texture);
    }
    if (const json* o = object("KHR_materials_transmission")) {
        out.transmission_factor =
            unit(*o, "KHR_materials_transmission", "transmissionFactor", 0.0f);
        tex(*o, "transmissionTexture", out.transmission_texture);
    }
    if (const json* o = object("KHR_materials_volume")) {
        const std::string w = base + "KHR_materials_volume";
        out.thickness_factor = float(r.number(*o, "thicknessFactor", 0.0, w));
        if (out.thickness_factor < 0.0f)
            r.fail(log::format("{}/thicknessFactor: must not be negative (is {})", w,
                               out.thickness_factor));
        tex(*o, "thicknessTexture", out.thickness_texture);
        // The schema: exclusiveMinimum 0, default +infinity (no absorption).
        if (o->contains("attenuationDistance")) {
            out.attenuation_distance = float(r.number(*o, "attenuationDistance", 0.0, w));
            if (!(out.attenuation_distance > 0.0f))
                r.fail(log::format("{}/attenuationDistance: must be greater than 0 (is {})", w,
                                   out.attenuation_distance));
        }
        out.attenuation_color = r.vec<3>(*o, "attenuationColor", glm::vec3(1.0f), w);
        for (int c = 0; c < 3; ++c)
            in_range(out.attenuation_color[c], log::format("{}/attenuationColor/{}", w, c), 0.0f,
                     1.0f);
    }
    if (const json* o = object("KHR_materials_iridescence")) {
        const std::string w = base + "KHR_materials_iridescence";
        out.iridescence_factor = unit(*o, "KHR_materials_iridescence", "iridescenceFactor", 0.0f);
        // The schema: ior ≥ 1, thicknesses ≥ 0 (nm); a minimum above the maximum is allowed (the
        // texture then runs from thick to thin).
        out.iridescence_ior = float(r.number(*o, "iridescenceIor", 1.3, w));
        if (!(out.iridescence_ior >= 1.0f))
            r.fail(log::format("{}/iridescenceIor: must be at least 1 (is {})", w,
                               out.iridescence_ior));
        out.iridescence_thickness_min =
            float(r.number(*o, "iridescenceThicknessMinimum", 100.0, w));
        out.iridescence_thickness_max =
            float(r.number(*o, "iridescenceThicknessMaximum", 400.0, w));
        for (const auto& [key, v] :
             {std::pair{"iridescenceThicknessMinimum", out.iridescence_thickness_min},
              std::pair{"iridescenceThicknessMaximum", out.iridescence_thickness_max}})
            if (!(v >= 0.0f)) r.fail(log::format("{}/{}: must not be negative (is {})", w, key, v));
        tex(*o, "iridescenceTexture", out.iridescence_texture);
        tex(*o, "iridescenceThicknessTexture", out.iridescence_thickness_texture);
    }
    if (const json* o = object("KHR_materials_anisotropy")) {
        const std::string w = base + "KHR_materials_anisotropy";
        // The schema: strength in [0, 1]; the rotation is any angle (radians), but a number.
        out.anisotropy_strength = unit(*o, "KHR_materials_anisotropy", "anisotropyStrength", 0.0f);
        out.anisotropy_rotation = float(r.number(*o, "anisotropyRotation", 0.0, w));
        if (!std::isfinite(out.anisotropy_rotation))
            r.fail(log::format("{}/anisotropyRotation: must be a finite angle in radians", w));
        tex(*o, "anisotropyTexture", out.anisotropy_texture);
    }
}

}  // namespace

GltfInfo read_gltf_info(std::span<const std::uint8_t> bytes, bool is_glb,
                        const std::filesystem::path& base_dir, const std::string& name) {
    Reader r(name);
    std::string_view json_text;
    std::size_t bin_size = 0, glb_bin_offset = 0;
    bool has_bin = false;
    if (is_glb) {
        if (bytes.size() < 12)
            r.fail(log::format("truncated .glb: {} bytes, a header needs 12", bytes.size()));
        if (read_u32(bytes.data()) != kGlbMagic) r.fail("not a binary glTF file (no 'glTF' magic)");
        const std::uint32_t version = read_u32(bytes.data() + 4);
        if (version != 2)
            r.fail(log::format("binary glTF version {} (only 2 is supported)", version));
        const std::uint32_t length = read_u32(bytes.data() + 8);
        if (length > bytes.size())
            r.fail(log::format("truncated .glb: the header says {} bytes, the file has {}", length,
                               bytes.size()));
        std::size_t pos = 12;
        bool first = true;
        while (pos + 8 <= length) {
            const std::uint32_t clen = read_u32(bytes.data() + pos);
            const std::uint32_t ctype = read_u32(bytes.data() + pos + 4);
            if (std::uint64_t(pos) + 8 + clen > length)
                r.fail(log::format("truncated .glb: chunk at byte {} needs {} bytes, {} remain",
                                   pos, clen, length - pos - 8));
            if (first) {
                if (ctype != kChunkJson) r.fail("malformed .glb: the first chunk is not JSON");
                json_text =
                    std::string_view(reinterpret_cast<const char*>(bytes.data() + pos + 8), clen);
            } else if (ctype == kChunkBin && !has_bin) {
                has_bin = true;
                bin_size = clen;
                glb_bin_offset = pos + 8;
            }
            first = false;
            pos += 8 + std::size_t(clen);
        }
        if (first) r.fail("malformed .glb: no JSON chunk");
    } else {
        json_text = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    }

    json doc;
    try {
        doc = json::parse(json_text.begin(), json_text.end());
    } catch (const json::exception& e) {
        std::string what = e.what();
        if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
        r.fail("malformed glTF JSON: " + what);
    }
    if (!doc.is_object()) r.fail("malformed glTF JSON: the top level is not an object");
    {
        auto asset = doc.find("asset");
        if (asset == doc.end() || !asset->is_object())
            r.fail("not a glTF 2.0 file: no 'asset' object");
        auto ver = asset->find("version");
        if (ver == asset->end() || !ver->is_string() || ver->get<std::string>().rfind("2", 0) != 0)
            r.fail("not a glTF 2.0 file: asset.version must be \"2.x\"");
    }

    GltfInfo info;
    info.glb_bin_offset = glb_bin_offset;
    info.features = scan_gltf_features(doc, name);

    // Buffers: every byte a view may reach must exist.
    const json& buffers = r.array(doc, "buffers");
    std::vector<std::uint64_t> buffer_len(buffers.size(), 0);
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        const json& b = r.object_at(buffers, i, "buffer");
        const std::string where = log::format("buffer {}", i);
        const auto declared = r.index(b, "byteLength", where);
        if (declared < 0) r.fail(where + ": no byteLength");
        buffer_len[i] = std::uint64_t(declared);
        auto uri = b.find("uri");
        info.buffer_uris.push_back(uri != b.end() && uri->is_string() ? uri->get<std::string>()
                                                                      : "");
        if (uri == b.end()) {
            // EXT_meshopt_compression's fallback buffer has no bytes; reading it is an error
            // naming the extension (gltf_accessor.cpp).
            if (b.contains("extensions") && b["extensions"].is_object() &&
                b["extensions"].contains("EXT_meshopt_compression"))
                continue;
            if (!is_glb || i != 0)
                r.fail(where + ": no uri (only a .glb's first buffer may omit it)");
            if (!has_bin) r.fail(where + ": the .glb has no BIN chunk");
            if (bin_size < buffer_len[i])
                r.fail(log::format("truncated .glb: buffer 0 needs {} bytes, the BIN chunk has {}",
                                   buffer_len[i], bin_size));
            continue;
        }
        if (!uri->is_string()) r.fail(where + ": 'uri' must be a string");
        const std::string u = uri->get<std::string>();
        if (u.rfind("data:", 0) == 0) {
            const auto comma = u.find(',');
            if (comma == std::string::npos || u.find(";base64") == std::string::npos ||
                u.find(";base64") > comma)
                r.fail(where + ": data uri is not base64");
            bool ok = true;
            const std::size_t n = base64_decoded_size(std::string_view(u).substr(comma + 1), ok);
            if (!ok) r.fail(where + ": data uri holds invalid base64");
            if (n < buffer_len[i])
                r.fail(log::format("{}: data uri holds {} bytes, byteLength is {}", where, n,
                                   buffer_len[i]));
            continue;
        }
        if (base_dir.empty())
            r.fail(
                log::format("{}: external buffer '{}' cannot be resolved from memory", where, u));
        const std::filesystem::path p = base_dir / std::filesystem::u8path(u);
        std::error_code ec;
        if (!std::filesystem::is_regular_file(p, ec))
            r.fail(log::format("{}: buffer file '{}' is missing", where, u));
        const auto size = std::filesystem::file_size(p, ec);
        if (ec) r.fail(log::format("{}: cannot read buffer file '{}'", where, u));
        if (size < buffer_len[i])
            r.fail(log::format("{}: buffer file '{}' is truncated: {} bytes, byteLength is {}",
                               where, u, size, buffer_len[i]));
    }

    const json& views = r.array(doc, "bufferViews");
    std::vector<std::uint64_t> view_len(views.size(), 0);
    std::vector<std::int64_t> view_stride(views.size(), 0);
    std::vector<std::pair<int, std::uint64_t>> view_start(
        views.size());  // buffer, offset (for images)
    for (std::size_t i = 0; i < views.size(); ++i) {
        const json& v = r.object_at(views, i, "bufferView");
        const std::string where = log::format("bufferView {}", i);
        const auto buf = r.ref(v, "buffer", buffers.size(), where, "buffer");
        if (buf < 0) r.fail(where + ": no buffer");
        const auto off = std::max<std::int64_t>(0, r.index(v, "byteOffset", where));
        const auto len = r.index(v, "byteLength", where);
        if (len < 0) r.fail(where + ": no byteLength");
        if (std::uint64_t(off) + std::uint64_t(len) > buffer_len[std::size_t(buf)])
            r.fail(log::format("{}: bytes {}..{} lie outside buffer {} ({} bytes)", where, off,
                               off + len, buf, buffer_len[std::size_t(buf)]));
        view_len[i] = std::uint64_t(len);
        view_start[i] = {int(buf), std::uint64_t(off)};
        view_stride[i] = std::max<std::int64_t>(0, r.index(v, "byteStride", where));
    }

    const json& accessors = r.array(doc, "accessors");
    std::vector<std::string> accessor_type(accessors.size());
    std::vector<std::int64_t> accessor_ctype(accessors.size());
    for (std::size_t i = 0; i < accessors.size(); ++i) {
        const json& a = r.object_at(accessors, i, "accessor");
        const std::string where = log::format("accessor {}", i);
        const auto ctype = r.index(a, "componentType", where);
        const std::size_t csize = gltf_component_bytes(ctype);
        if (!csize) r.fail(log::format("{}: invalid componentType {}", where, ctype));
        auto t = a.find("type");
        if (t == a.end() || !t->is_string()) r.fail(where + ": no type");
        const std::size_t ncomp = component_count(t->get<std::string>());
        if (!ncomp) r.fail(log::format("{}: invalid type '{}'", where, t->get<std::string>()));
        accessor_type[i] = t->get<std::string>();
        accessor_ctype[i] = ctype;
        const auto count = r.index(a, "count", where);
        if (count < 0) r.fail(where + ": no count");
        const auto view = r.ref(a, "bufferView", views.size(), where, "bufferView");
        const auto off = std::max<std::int64_t>(0, r.index(a, "byteOffset", where));
        const std::uint64_t elem = csize * ncomp;
        if (view < 0) {
            if (std::uint64_t(count) > kMaxUnbackedCount)
                r.fail(log::format("{}: count {} without a bufferView", where, count));
            continue;
        }
        if (count == 0) continue;
        const std::uint64_t stride =
            view_stride[std::size_t(view)] ? std::uint64_t(view_stride[std::size_t(view)]) : elem;
        const std::uint64_t need = std::uint64_t(off) + stride * std::uint64_t(count - 1) + elem;
        if (need > view_len[std::size_t(view)])
            r.fail(log::format("{}: {} elements need {} bytes, bufferView {} has {}", where, count,
                               need, view, view_len[std::size_t(view)]));
    }

    const json& images = r.array(doc, "images");
    for (std::size_t i = 0; i < images.size(); ++i) {
        const json& im = r.object_at(images, i, "image");
        const auto view =
            r.ref(im, "bufferView", views.size(), log::format("image {}", i), "bufferView");
        GltfImage& out = info.images.emplace_back();
        if (view >= 0) {
            out.buffer = view_start[std::size_t(view)].first;
            out.offset = view_start[std::size_t(view)].second;
            out.length = view_len[std::size_t(view)];
        } else if (auto uri = im.find("uri"); uri != im.end() && uri->is_string()) {
            out.uri = uri->get<std::string>();
        }
    }
    const json& samplers = r.array(doc, "samplers");
    std::vector<TextureSampler> sampler_states(samplers.size());
    for (std::size_t i = 0; i < samplers.size(); ++i)
        sampler_states[i] = read_sampler(r, r.object_at(samplers, i, "sampler"),
                                         log::format("sampler {}", i), info.warnings);
    const json& textures = r.array(doc, "textures");
    std::vector<TextureSampler> texture_samplers(textures.size());
    std::vector<int> texture_images(textures.size(), -1);
    for (std::size_t i = 0; i < textures.size(); ++i) {
        const json& t = r.object_at(textures, i, "texture");
        const std::string where = log::format("texture {}", i);
        texture_images[i] = int(r.ref(t, "source", images.size(), where, "image"));
        const auto sampler = r.ref(t, "sampler", samplers.size(), where, "sampler");
        if (sampler >= 0) texture_samplers[i] = sampler_states[std::size_t(sampler)];
    }

    const json& materials = r.array(doc, "materials");
    info.materials.resize(materials.size());
    for (std::size_t i = 0; i < materials.size(); ++i) {
        const json& m = r.object_at(materials, i, "material");
        const std::string where = log::format("material {}", i);
        GltfMaterialInfo& out = info.materials[i];
        auto tex = [&](const json& owner, const char* key, GltfTextureRef& ref) {
            auto it = owner.find(key);
            if (it == owner.end()) return;
            if (!it->is_object()) r.fail(log::format("{}: '{}' must be an object", where, key));
            const auto idx = r.ref(*it, "index", textures.size(), where + "." + key, "texture");
            if (idx < 0) r.fail(log::format("{}: '{}' has no index", where, key));
            ref.present = true;
            ref.image = texture_images[std::size_t(idx)];
            ref.sampler = texture_samplers[std::size_t(idx)];
            ref.tex_coord =
                int(std::max<std::int64_t>(0, r.index(*it, "texCoord", where + "." + key)));
            auto ext = it->find("extensions");
            if (ext != it->end() && ext->is_object()) {
                auto tt = ext->find("KHR_texture_transform");
                if (tt != ext->end() && tt->is_object()) {
                    const std::string w = where + "." + key + ".KHR_texture_transform";
                    ref.uv_transform =
                        texture_transform_matrix(r.vec<2>(*tt, "offset", glm::vec2(0.0f), w),
                                                 float(r.number(*tt, "rotation", 0.0, w)),
                                                 r.vec<2>(*tt, "scale", glm::vec2(1.0f), w));
                    const auto tc = r.index(*tt, "texCoord", w);
                    if (tc >= 0) ref.tex_coord = int(tc);
                }
            }
            // Sets beyond 1 are remapped into Facet's two uv slots by gltf_geometry.cpp.
        };
        auto pbr = m.find("pbrMetallicRoughness");
        if (pbr != m.end()) {
            if (!pbr->is_object()) r.fail(where + ": 'pbrMetallicRoughness' must be an object");
            tex(*pbr, "baseColorTexture", out.base_color);
            tex(*pbr, "metallicRoughnessTexture", out.metallic_roughness);
            const std::string w = where + ".pbrMetallicRoughness";
            out.base_color_factor = r.vec<4>(*pbr, "baseColorFactor", glm::vec4(1.0f), w);
            out.metallic_factor = float(r.number(*pbr, "metallicFactor", 1.0, w));
            out.roughness_factor = float(r.number(*pbr, "roughnessFactor", 1.0, w));
        }
        tex(m, "normalTexture", out.normal);
        tex(m, "occlusionTexture", out.occlusion);
        tex(m, "emissiveTexture", out.emissive);
        out.name = m.contains("name") && m["name"].is_string() ? m["name"].get<std::string>() : "";
        out.emissive_factor = r.vec<3>(m, "emissiveFactor", glm::vec3(0.0f), where);
        if (auto n = m.find("normalTexture"); n != m.end())
            out.normal_scale = float(r.number(*n, "scale", 1.0, where + ".normalTexture"));
        if (auto o = m.find("occlusionTexture"); o != m.end())
            out.occlusion_strength =
                float(r.number(*o, "strength", 1.0, where + ".occlusionTexture"));
        if (auto a = m.find("alphaMode"); a != m.end() && a->is_string())
            out.alpha_mode = *a == "MASK"    ? AlphaMode::Mask
                             : *a == "BLEND" ? AlphaMode::Blend
                                             : AlphaMode::Opaque;
        out.alpha_cutoff = float(r.number(m, "alphaCutoff", 0.5, where));
        if (auto d = m.find("doubleSided"); d != m.end() && d->is_boolean())
            out.double_sided = d->get<bool>();
        auto ext = m.find("extensions");
        if (ext != m.end() && ext->is_object()) {
            auto es = ext->find("KHR_materials_emissive_strength");
            if (es != ext->end() && es->is_object())
                out.emissive_strength =
                    std::max(0.0f, float(r.number(*es, "emissiveStrength", 1.0, where)));
            auto ul = ext->find("KHR_materials_unlit");
            if (ul != ext->end()) {
                if (!ul->is_object())
                    r.fail(where + ".extensions: 'KHR_materials_unlit' must be an object");
                out.unlit = true;
            }
            auto sg = ext->find("KHR_materials_pbrSpecularGlossiness");
            if (sg != ext->end()) {
                const std::string w = where + ".KHR_materials_pbrSpecularGlossiness";
                if (!sg->is_object()) r.fail(w + " must be an object");
                out.specular_glossiness = true;
                // The extension's ranges: every component in [0, 1].
                auto unit = [&](float v, const char* key) {
                    if (v < 0.0f || v > 1.0f)
                        r.fail(log::format("{}: '{}' must be in [0, 1] (is {})", w, key, v));
                    return v;
                };
                out.diffuse_factor = r.vec<4>(*sg, "diffuseFactor", glm::vec4(1.0f), w);
                out.specular_factor = r.vec<3>(*sg, "specularFactor", glm::vec3(1.0f), w);
                for (int c = 0; c < 4; ++c)
                    unit(out.diffuse_factor[c], "diffuseFactor");
                for (int c = 0; c < 3; ++c)
                    unit(out.specular_factor[c], "specularFactor");
                out.glossiness_factor =
                    unit(float(r.number(*sg, "glossinessFactor", 1.0, w)), "glossinessFactor");
                tex(*sg, "diffuseTexture", out.diffuse);
                tex(*sg, "specularGlossinessTexture", out.specular_glossiness_texture);
            }
            read_layered_extensions(r, *ext, i, tex, out);
        }
    }

    bool quantized = false;
    for (const auto& f : info.features)
        quantized |= f.kind == "extension" && f.name == "KHR_mesh_quantization";
    const json& meshes = r.array(doc, "meshes");
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        const json& m = r.object_at(meshes, i, "mesh");
        const json& prims = r.array(m, "primitives");
        for (std::size_t p = 0; p < prims.size(); ++p) {
            const json& prim = r.object_at(prims, p, "primitive");
            const std::string where = log::format("mesh {} primitive {}", i, p);
            auto attrs = prim.find("attributes");
            if (attrs == prim.end() || !attrs->is_object()) r.fail(where + ": no attributes");
            for (auto it = attrs->begin(); it != attrs->end(); ++it) {
                if (!it.value().is_number_integer() || it.value().get<std::int64_t>() < 0 ||
                    std::size_t(it.value().get<std::int64_t>()) >= accessors.size())
                    r.fail(log::format("{}: attribute {} refers to a missing accessor", where,
                                       it.key()));
            }
            if (attrs->find("POSITION") == attrs->end()) r.fail(where + ": no POSITION attribute");
            const auto pos = attrs->at("POSITION").get<std::int64_t>();
            // KHR_mesh_quantization allows (normalized) 8- and 16-bit positions too.
            const auto pct = accessor_ctype[std::size_t(pos)];
            if (accessor_type[std::size_t(pos)] != "VEC3" ||
                (pct != 5126 && !(quantized && pct >= 5120 && pct <= 5123)))
                r.fail(where +
                       (quantized ? ": POSITION must be a VEC3 accessor of floats, bytes or shorts"
                                  : ": POSITION must be a float VEC3 accessor (other types need "
                                    "KHR_mesh_quantization)"));
            const auto ind = r.ref(prim, "indices", accessors.size(), where, "accessor");
            if (ind >= 0) {
                const auto ct = accessor_ctype[std::size_t(ind)];
                if (accessor_type[std::size_t(ind)] != "SCALAR" ||
                    (ct != 5121 && ct != 5123 && ct != 5125))
                    r.fail(where + ": indices must be an unsigned integer SCALAR accessor");
            }
            r.ref(prim, "material", materials.size(), where, "material");
        }
    }

    const json& cameras = r.array(doc, "cameras");
    // KHR_lights_punctual: every definition validated (core/scene/gltf_lights.h), placed below by
    // the nodes that use them.
    const std::vector<Light> light_defs = read_gltf_light_definitions(doc, name, info.warnings);
    const std::size_t light_count = light_defs.size();

    // Nodes: references in range, a strict tree (one parent, no cycles), bounded depth.
    const json& nodes = r.array(doc, "nodes");
    std::vector<int> parent(nodes.size(), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const json& n = r.object_at(nodes, i, "node");
        const std::string where = log::format("node {}", i);
        r.ref(n, "mesh", meshes.size(), where, "mesh");
        r.ref(n, "camera", cameras.size(), where, "camera");
        r.ref(n, "skin", r.array(doc, "skins").size(), where, "skin");
        const json& children = r.array(n, "children");
        for (const auto& c : children) {
            if (!c.is_number_integer() || c.get<std::int64_t>() < 0 ||
                std::size_t(c.get<std::int64_t>()) >= nodes.size())
                r.fail(where + ": a child refers to a missing node");
            const auto ci = std::size_t(c.get<std::int64_t>());
            if (ci == i) r.fail(where + ": is its own child");
            if (parent[ci] >= 0)
                r.fail(log::format("node {} has two parents ({} and {})", ci, parent[ci], i));
            parent[ci] = int(i);
        }
        auto ext = n.find("extensions");
        if (ext != n.end() && ext->is_object()) {
            auto lp = ext->find("KHR_lights_punctual");
            if (lp != ext->end() && lp->is_object())
                r.ref(*lp, "light", light_count, where, "light");
        }
    }

    const json& scenes = r.array(doc, "scenes");
    std::int64_t scene_index = r.ref(doc, "scene", scenes.size(), "glTF", "scene");
    if (scenes.empty()) r.fail("the file has no scene to display");
    if (scene_index < 0) scene_index = 0;
    const json& scene = r.object_at(scenes, std::size_t(scene_index), "scene");
    const json& roots = r.array(scene, "nodes");

    // Walk the tree from the roots (iteratively: the depth is checked, not trusted).
    struct Item {
        std::size_t node;
        glm::mat4 parent_world;
        int depth;
    };
    std::vector<Item> stack;
    std::vector<char> seen(nodes.size(), 0);
    // Lights in node order, whatever order the walk meets them in: the i-th light is the i-th
    // shadow map and the i-th row of the panel, so it should read like the file.
    std::vector<std::pair<std::size_t, Light>> placed_lights;
    for (const auto& root : roots) {
        if (!root.is_number_integer() || root.get<std::int64_t>() < 0 ||
            std::size_t(root.get<std::int64_t>()) >= nodes.size())
            r.fail(log::format("scene {}: refers to a missing node", scene_index));
        stack.push_back({std::size_t(root.get<std::int64_t>()), glm::mat4(1.0f), 0});
    }
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (seen[item.node])
            r.fail(log::format("node {} is reached twice (a cycle, or a root that is also a child)",
                               item.node));
        seen[item.node] = 1;
        if (item.depth > kMaxNodeDepth)
            r.fail(log::format("the node tree is deeper than {}", kMaxNodeDepth));
        const json& n = nodes[item.node];
        const std::string where = log::format("node {}", item.node);
        const glm::mat4 world = item.parent_world * node_local_matrix(r, n, where);
        const std::string node_name =
            n.contains("name") && n["name"].is_string() ? n["name"].get<std::string>() : where;

        if (const auto cam = r.index(n, "camera", where); cam >= 0) {
            const json& c = r.object_at(cameras, std::size_t(cam), "camera");
            const std::string cw = log::format("camera {}", cam);
            auto type = c.find("type");
            const bool ortho =
                type != c.end() && type->is_string() && type->get<std::string>() == "orthographic";
            if (!ortho) {  // orthographic ones are in the feature report
                auto pit = c.find("perspective");
                if (pit == c.end() || !pit->is_object()) r.fail(cw + ": no 'perspective' object");
                GltfCameraInfo ci;
                Camera& out = ci.camera;
                out.name = c.contains("name") && c["name"].is_string()
                               ? c["name"].get<std::string>()
                               : node_name;
                out.position = glm::vec3(world * glm::vec4(0, 0, 0, 1));
                glm::vec3 fwd = glm::vec3(world * glm::vec4(0, 0, -1, 0));
                glm::vec3 up = glm::vec3(world * glm::vec4(0, 1, 0, 0));
                fwd = glm::length(fwd) > 0.0f ? glm::normalize(fwd) : glm::vec3(0, 0, -1);
                up = glm::length(up) > 0.0f ? glm::normalize(up) : glm::vec3(0, 1, 0);
                out.target = out.position + fwd;
                out.up = up;
                out.yfov = float(r.number(*pit, "yfov", 0.8, cw));
                if (!(out.yfov > 0.0f) || out.yfov >= 3.14159f)
                    r.fail(cw + ": yfov must be in (0, pi)");
                out.znear = float(r.number(*pit, "znear", 0.01, cw));
                if (!(out.znear > 0.0f)) r.fail(cw + ": znear must be > 0");
                if (pit->contains("aspectRatio")) {
                    const float a = float(r.number(*pit, "aspectRatio", 1.0, cw));
                    if (a > 0.0f) out.aspect = a;
                }
                if (pit->contains("zfar")) {
                    const float f = float(r.number(*pit, "zfar", 0.0, cw));
                    if (f > out.znear) ci.zfar = f;
                }
                info.cameras.push_back(ci);
            }
        }
        auto ext = n.find("extensions");
        if (ext != n.end() && ext->is_object()) {
            auto lp = ext->find("KHR_lights_punctual");
            if (lp != ext->end() && lp->is_object()) {
                const auto li = r.index(*lp, "light", where);
                if (li >= 0)
                    placed_lights.push_back(
                        {item.node,
                         place_gltf_light(light_defs[std::size_t(li)], world, node_name)});
            }
        }
        for (const auto& c : r.array(n, "children"))
            stack.push_back({std::size_t(c.get<std::int64_t>()), world, item.depth + 1});
    }

    std::stable_sort(placed_lights.begin(), placed_lights.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [node, light] : placed_lights)
        info.lights.push_back(std::move(light));

    // Replay Assimp's loading order (the tree is known to be valid and shallow by now).
    for (std::size_t i = 0; i < materials.size(); ++i) {
        const json& m = materials[i];
        info.material_names.push_back(
            m.contains("name") && m["name"].is_string() ? m["name"].get<std::string>() : "");
    }
    std::vector<char> mesh_seen(meshes.size(), 0), mat_seen(materials.size(), 0),
        node_seen(nodes.size(), 0);
    std::function<void(std::size_t)> visit = [&](std::size_t ni) {
        if (node_seen[ni]) return;
        node_seen[ni] = 1;
        const json& n = nodes[ni];
        for (const auto& c : r.array(n, "children"))
            visit(std::size_t(c.get<std::int64_t>()));
        const auto mi = r.index(n, "mesh", "node");
        if (mi < 0 || mesh_seen[std::size_t(mi)]) return;
        mesh_seen[std::size_t(mi)] = 1;
        const json& prims = r.array(meshes[std::size_t(mi)], "primitives");
        for (std::size_t p = 0; p < prims.size(); ++p) {
            const json& prim = prims[p];
            info.assimp_primitives.emplace_back(int(mi), int(p));
            const json& attrs = prim["attributes"];
            const auto color = attrs.find("COLOR_0");
            info.assimp_mesh_color_vec3.push_back(
                color != attrs.end() &&
                accessor_type[std::size_t(color->get<std::int64_t>())] == "VEC3");
            const auto mat = r.index(prim, "material", "primitive");
            if (mat >= 0 && !mat_seen[std::size_t(mat)]) {
                mat_seen[std::size_t(mat)] = 1;
                info.assimp_material_order.push_back(int(mat));
            }
        }
    };
    for (const auto& root : roots)
        visit(std::size_t(root.get<std::int64_t>()));
    read_gltf_variants(doc, name, info);
    return info;
}

}  // namespace facet
