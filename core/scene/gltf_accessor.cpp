// glTF buffers and accessors as floats (normalized integers, sparse substitution), bounds-checked.
#include "core/scene/gltf_accessor.h"

#include <algorithm>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/log.h"
#include "core/scene/gltf_meshopt.h"
#include "core/scene/import.h"

namespace facet {

using json = nlohmann::json;

bool decode_base64(std::string_view text, std::vector<std::uint8_t>& out) {
    out.clear();
    out.reserve(text.size() * 3 / 4);
    std::uint32_t acc = 0;
    int bits = 0;
    for (char c : text) {
        int v;
        if (c >= 'A' && c <= 'Z')
            v = c - 'A';
        else if (c >= 'a' && c <= 'z')
            v = c - 'a' + 26;
        else if (c >= '0' && c <= '9')
            v = c - '0' + 52;
        else if (c == '+' || c == '-')
            v = 62;
        else if (c == '/' || c == '_')
            v = 63;
        else if (c == '=' || c == '\n' || c == '\r' || c == ' ')
            continue;
        else
            return false;
        acc = (acc << 6) | std::uint32_t(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(std::uint8_t(acc >> bits));
        }
    }
    return true;
}

namespace {

std::uint32_t le32(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

int type_components(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

// One component as a float; normalized integers as glTF 2.0 §3.11 maps them.
float read_component(const std::uint8_t* p, std::int64_t type, bool normalized) {
    switch (type) {
    case 5120: {
        const auto v = std::int8_t(*p);
        return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case 5121: {
        const auto v = *p;
        return normalized ? float(v) / 255.0f : float(v);
    }
    case 5122: {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case 5123: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? float(v) / 65535.0f : float(v);
    }
    case 5125: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return float(v);
    }
    default: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    }
}

std::uint32_t read_index(const std::uint8_t* p, std::int64_t type) {
    if (type == 5121) return *p;
    if (type == 5123) {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

}  // namespace

std::size_t gltf_component_bytes(std::int64_t type) {
    switch (type) {
    case 5120:
    case 5121:
        return 1;
    case 5122:
    case 5123:
        return 2;
    case 5125:
    case 5126:
        return 4;
    default:
        return 0;
    }
}

std::int64_t json_int_or(const nlohmann::json& obj, const char* key, std::int64_t def) {
    auto it = obj.find(key);
    if (it == obj.end() || !(it->is_number_integer() || it->is_number_unsigned())) return def;
    return it->get<std::int64_t>();
}

GltfBuffers load_gltf_buffers(const json& doc, std::span<const std::uint8_t> bytes, bool is_glb,
                              const std::filesystem::path& base_dir, const std::string& name) {
    GltfBuffers out;
    std::span<const std::uint8_t> bin;
    if (is_glb && bytes.size() >= 12) {
        // read_gltf_info validated the chunk layout already; the first BIN chunk is buffer 0.
        const std::size_t length = std::min<std::size_t>(le32(bytes.data() + 8), bytes.size());
        std::size_t pos = 12;
        bool first = true;
        while (pos + 8 <= length) {
            const std::uint32_t clen = le32(bytes.data() + pos);
            if (pos + 8 + std::size_t(clen) > length) break;
            if (!first && le32(bytes.data() + pos + 4) == 0x004E4942) {
                bin = bytes.subspan(pos + 8, clen);
                break;
            }
            first = false;
            pos += 8 + std::size_t(clen);
        }
    }
    auto it = doc.find("buffers");
    if (it == doc.end() || !it->is_array()) return out;
    out.data.resize(it->size());
    out.missing.assign(it->size(), 0);
    for (std::size_t i = 0; i < it->size(); ++i) {
        const json& b = (*it)[i];
        auto uri = b.find("uri");
        const std::string where = log::format("{}: /buffers/{}", name, i);
        const bool meshopt_fallback = b.contains("extensions") && b["extensions"].is_object() &&
                                      b["extensions"].contains("EXT_meshopt_compression");
        if (uri == b.end() || !uri->is_string()) {
            if (is_glb && i == 0 && !meshopt_fallback)
                out.data[i].assign(bin.begin(), bin.end());
            else
                out.missing[i] = 1;
            continue;
        }
        const std::string u = uri->get<std::string>();
        if (u.rfind("data:", 0) == 0) {
            const auto comma = u.find(',');
            if (comma == std::string::npos ||
                !decode_base64(std::string_view(u).substr(comma + 1), out.data[i]))
                throw SceneError(where + "/uri: expected a base64 data uri");
            continue;
        }
        if (base_dir.empty())
            throw SceneError(where + "/uri: external buffer '" + u +
                             "' cannot be resolved from memory");
        std::ifstream in(base_dir / std::filesystem::u8path(u), std::ios::binary);
        if (!in) throw SceneError(where + "/uri: cannot read buffer file '" + u + "'");
        out.data[i].assign(std::istreambuf_iterator<char>(in), {});
    }
    return out;
}

GltfAccessors::GltfAccessors(const json& doc, const GltfBuffers& buffers, std::string name)
    : doc_(doc), buffers_(buffers), name_(std::move(name)) {}

void GltfAccessors::fail(const std::string& pointer, const std::string& what) const {
    throw SceneError(name_ + ": " + pointer + ": " + what);
}

namespace {

struct ViewBytes {
    const std::uint8_t* data = nullptr;
    std::size_t size = 0;
    std::size_t stride = 0;  // 0: tightly packed
};

}  // namespace

// The bytes of bufferView `view` (checked to lie in its buffer), for reading by `use`.
static ViewBytes view_bytes(const json& doc, const GltfBuffers& buffers, std::int64_t view,
                            const GltfAccessors& a, const std::string& use) {
    const json* views = doc.contains("bufferViews") && doc["bufferViews"].is_array()
                            ? &doc["bufferViews"]
                            : nullptr;
    if (!views || view < 0 || std::size_t(view) >= views->size())
        a.fail(use, log::format("refers to bufferView {}, which does not exist", view));
    const json& v = (*views)[std::size_t(view)];
    const std::string vp = log::format("/bufferViews/{}", view);
    if (!v.is_object()) a.fail(vp, "expected an object");
    const std::int64_t buf = json_int_or(v, "buffer", -1);
    if (buf < 0 || std::size_t(buf) >= buffers.data.size())
        a.fail(vp + "/buffer", "expected a buffer index");
    const std::int64_t off = std::max<std::int64_t>(0, json_int_or(v, "byteOffset", 0));
    const std::int64_t len = json_int_or(v, "byteLength", -1);
    if (v.contains("extensions") && v["extensions"].is_object() &&
        v["extensions"].contains("EXT_meshopt_compression")) {
        // Decoded from the compressed buffer; the view's own buffer is only the fallback.
        auto it = buffers.decoded_views.find(view);
        if (it == buffers.decoded_views.end())
            it = buffers.decoded_views
                     .emplace(view, decode_meshopt_view(v["extensions"]["EXT_meshopt_compression"],
                                                        buffers, a.name(),
                                                        vp + "/extensions/EXT_meshopt_compression"))
                     .first;
        if (len < 0 || std::uint64_t(len) > it->second.size())
            a.fail(vp,
                   log::format(
                       "byteLength {} is more than the {} bytes EXT_meshopt_compression decodes to",
                       len, it->second.size()));
        ViewBytes out;
        out.data = it->second.data();
        out.size = std::size_t(len);
        out.stride = std::size_t(std::max<std::int64_t>(0, json_int_or(v, "byteStride", 0)));
        return out;
    }
    if (buffers.missing[std::size_t(buf)])
        a.fail(vp, log::format("buffer {} has no data (no uri)", buf));
    const auto& bytes = buffers.data[std::size_t(buf)];
    if (len < 0 || std::uint64_t(off) + std::uint64_t(len) > bytes.size())
        a.fail(vp, log::format("bytes {}..{} lie outside buffer {} ({} bytes)", off, off + len, buf,
                               bytes.size()));
    ViewBytes out;
    out.data = bytes.data() + off;
    out.size = std::size_t(len);
    out.stride = std::size_t(std::max<std::int64_t>(0, json_int_or(v, "byteStride", 0)));
    return out;
}

FloatAccessor GltfAccessors::floats(std::int64_t index, const char* expect_type,
                                    const std::string& use) const {
    const json* accessors =
        doc_.contains("accessors") && doc_["accessors"].is_array() ? &doc_["accessors"] : nullptr;
    if (!accessors || index < 0 || std::size_t(index) >= accessors->size())
        fail(use, log::format("refers to accessor {}, which does not exist", index));
    const json& a = (*accessors)[std::size_t(index)];
    const std::string ap = log::format("/accessors/{}", index);
    if (!a.is_object()) fail(ap, "expected an object");
    const std::string type =
        a.contains("type") && a["type"].is_string() ? a["type"].get<std::string>() : "";
    if (*expect_type && type != expect_type)
        fail(ap + "/type",
             log::format("{} needs a {} accessor, this one is '{}'", use, expect_type, type));
    const std::int64_t ctype = json_int_or(a, "componentType", 0);
    const std::size_t csize = gltf_component_bytes(ctype);
    const int ncomp = type_components(type);
    if (!csize || !ncomp) fail(ap, "expected a valid componentType and type");
    const bool normalized =
        a.contains("normalized") && a["normalized"].is_boolean() && a["normalized"].get<bool>();
    const std::int64_t count = json_int_or(a, "count", -1);
    if (count < 0) fail(ap + "/count", "expected a non-negative integer");

    FloatAccessor out;
    out.components = ncomp;
    out.count = std::size_t(count);
    out.values.assign(out.count * std::size_t(ncomp),
                      0.0f);  // no bufferView: zeros (sparse may fill)

    // Matrices of 1- and 2-byte components pad each column to 4 bytes (§3.6.2.4).
    const int rows = type == "MAT2" ? 2 : type == "MAT3" ? 3 : type == "MAT4" ? 4 : ncomp;
    const int cols = ncomp / rows;
    const std::size_t col_bytes = type.rfind("MAT", 0) == 0
                                      ? (std::size_t(rows) * csize + 3) / 4 * 4
                                      : std::size_t(rows) * csize;
    const std::size_t elem = col_bytes * std::size_t(cols);
    auto read_element = [&](const std::uint8_t* p, float* dst) {
        for (int c = 0; c < cols; ++c)
            for (int r = 0; r < rows; ++r)
                dst[c * rows + r] = read_component(
                    p + std::size_t(c) * col_bytes + std::size_t(r) * csize, ctype, normalized);
    };

    if (const std::int64_t view = json_int_or(a, "bufferView", -1); view >= 0 && count > 0) {
        const ViewBytes vb = view_bytes(doc_, buffers_, view, *this, ap + "/bufferView");
        const std::size_t off =
            std::size_t(std::max<std::int64_t>(0, json_int_or(a, "byteOffset", 0)));
        const std::size_t stride = vb.stride ? vb.stride : elem;
        if (off + stride * (out.count - 1) + elem > vb.size)
            fail(ap,
                 log::format(
                     "{} elements of {} bytes from byte {} need more than bufferView {}'s {} bytes",
                     count, elem, off, view, vb.size));
        for (std::size_t i = 0; i < out.count; ++i)
            read_element(vb.data + off + i * stride, &out.values[i * std::size_t(ncomp)]);
    }

    if (auto sp = a.find("sparse"); sp != a.end()) {
        const std::string spp = ap + "/sparse";
        if (!sp->is_object()) fail(spp, "expected an object");
        const std::int64_t n = json_int_or(*sp, "count", -1);
        if (n < 0 || n > count)
            fail(spp + "/count", log::format("expected 0..{} substitutions", count));
        auto ind = sp->find("indices");
        auto val = sp->find("values");
        if (ind == sp->end() || !ind->is_object()) fail(spp + "/indices", "expected an object");
        if (val == sp->end() || !val->is_object()) fail(spp + "/values", "expected an object");
        const std::int64_t itype = json_int_or(*ind, "componentType", 0);
        if (itype != 5121 && itype != 5123 && itype != 5125)
            fail(spp + "/indices/componentType", "expected 5121, 5123 or 5125 (unsigned integers)");
        const ViewBytes ib = view_bytes(doc_, buffers_, json_int_or(*ind, "bufferView", -1), *this,
                                        spp + "/indices/bufferView");
        const ViewBytes vb = view_bytes(doc_, buffers_, json_int_or(*val, "bufferView", -1), *this,
                                        spp + "/values/bufferView");
        const std::size_t ioff =
            std::size_t(std::max<std::int64_t>(0, json_int_or(*ind, "byteOffset", 0)));
        const std::size_t voff =
            std::size_t(std::max<std::int64_t>(0, json_int_or(*val, "byteOffset", 0)));
        const std::size_t isize = gltf_component_bytes(itype);
        if (ioff + isize * std::size_t(n) > ib.size)
            fail(spp + "/indices", "the indices lie outside their bufferView");
        if (voff + elem * std::size_t(n) > vb.size)
            fail(spp + "/values", "the values lie outside their bufferView");
        for (std::size_t k = 0; k < std::size_t(n); ++k) {
            const std::uint32_t target = read_index(ib.data + ioff + k * isize, itype);
            if (target >= out.count)
                fail(spp + "/indices",
                     log::format("substitution {} targets element {}, the accessor has {}", k,
                                 target, count));
            read_element(vb.data + voff + k * elem,
                         &out.values[std::size_t(target) * std::size_t(ncomp)]);
        }
    }
    return out;
}

std::span<const std::uint8_t> GltfAccessors::view(std::int64_t index,
                                                  const std::string& use) const {
    const ViewBytes vb = view_bytes(doc_, buffers_, index, *this, use);
    return {vb.data, vb.size};
}

std::vector<std::uint32_t> GltfAccessors::indices(std::int64_t index,
                                                  const std::string& use) const {
    const FloatAccessor f = floats(index, "SCALAR", use);
    const json& a = doc_["accessors"][std::size_t(index)];
    const std::int64_t ctype = json_int_or(a, "componentType", 0);
    if (ctype != 5121 && ctype != 5123 && ctype != 5125)
        fail(log::format("/accessors/{}/componentType", index),
             "indices must be unsigned integers (5121, 5123, 5125)");
    std::vector<std::uint32_t> out(f.count);
    // Floats hold every 24-bit integer exactly; larger 32-bit indices are re-read exactly.
    for (std::size_t i = 0; i < f.count; ++i)
        out[i] = std::uint32_t(f.values[i]);
    if (ctype == 5125 && !a.contains("sparse") && a.contains("bufferView")) {
        const ViewBytes vb =
            view_bytes(doc_, buffers_, json_int_or(a, "bufferView", -1), *this, use);
        const std::size_t off =
            std::size_t(std::max<std::int64_t>(0, json_int_or(a, "byteOffset", 0)));
        const std::size_t stride = vb.stride ? vb.stride : 4;
        for (std::size_t i = 0; i < f.count; ++i)
            out[i] = read_index(vb.data + off + i * stride, 5125);
    }
    return out;
}

}  // namespace facet
