#include "passes/ibl_cache.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/log.h"
#include "graph/runtime/gl_format.h"
#include "passes/ibl_common.h"

namespace facet::passes {
namespace {

constexpr char kMagic[8] = {'F', 'A', 'C', 'E', 'T', 'I', 'B', 'L'};
// The payload holds every mip level, level 0 first (every product has one level today, so
// this is the same layout as before levels existed).
constexpr std::uint32_t kVersion = 1;

struct Header {
    char magic[8];
    std::uint32_t version, width, height, layers, format, key_bytes;
    std::uint64_t payload_bytes;
};

// Readback/upload in the storage's own precision: half floats as GL_HALF_FLOAT.
struct Transfer {
    GLenum format, type;
    std::size_t texel_bytes;  // one texel of one layer
    std::size_t bytes;        // every layer of every level
    std::size_t level_bytes(const graph::ResolvedDesc& d, int level) const {
        const graph::ResolvedDesc l = graph::level_desc(d, level);
        return std::size_t(l.width) * std::size_t(l.height) * std::size_t(std::max(1, d.layers)) *
               texel_bytes;
    }
};
Transfer transfer_of(const graph::ResolvedDesc& d) {
    const graph::GlFormat f = graph::gl_format(d.format);
    const bool half = d.format == graph::Format::RGBA16F || d.format == graph::Format::RG16F;
    const std::size_t component = half ? 2 : (f.pixel_type == GL_UNSIGNED_BYTE ? 1 : 4);
    Transfer t{f.pixel_format, GLenum(half ? GL_HALF_FLOAT : f.pixel_type),
               std::size_t(f.channels) * component, 0};
    for (int level = 0; level < std::max(1, d.mips); ++level)
        t.bytes += t.level_bytes(d, level);
    return t;
}

}  // namespace

std::filesystem::path ibl_cache_dir() {
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    std::filesystem::path base;
    if (xdg && *xdg) {
        base = xdg;
    } else {
        const char* home = std::getenv("HOME");
        base = std::filesystem::path(home && *home ? home : ".") / ".cache";
    }
    return base / "facet" / "ibl";
}

bool ibl_cache_disabled_by_env() {
    const char* v = std::getenv("FACET_NO_CACHE");
    return v && *v && std::strcmp(v, "0") != 0;
}

std::filesystem::path ibl_cache_file(const std::string& key) {
    return ibl_cache_dir() / (hash_hex(key) + ".bin");
}

bool ibl_cache_load(const std::string& key, const graph::TextureView& tex) {
    std::ifstream in(ibl_cache_file(key), std::ios::binary);
    if (!in) return false;
    Header h{};
    if (!in.read(reinterpret_cast<char*>(&h), sizeof h)) return false;
    const graph::ResolvedDesc& d = tex.desc;
    const Transfer t = transfer_of(d);
    if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.version != kVersion ||
        h.width != std::uint32_t(d.width) || h.height != std::uint32_t(d.height) ||
        h.layers != std::uint32_t(std::max(1, d.layers)) || h.format != std::uint32_t(d.format) ||
        h.payload_bytes != t.bytes || h.key_bytes != key.size())
        return false;
    std::string stored(key.size(), '\0');
    if (!in.read(stored.data(), std::streamsize(stored.size())) || stored != key) return false;
    std::vector<char> payload(t.bytes);
    if (!in.read(payload.data(), std::streamsize(payload.size()))) return false;
    std::size_t at = 0;
    for (int level = 0; level < std::max(1, d.mips); ++level) {
        const graph::ResolvedDesc l = graph::level_desc(d, level);
        if (tex.target == GL_TEXTURE_2D)
            glTextureSubImage2D(tex.texture, tex.level + level, 0, 0, l.width, l.height, t.format,
                                t.type, payload.data() + at);
        else
            glTextureSubImage3D(tex.texture, tex.level + level, 0, 0, 0, l.width, l.height,
                                std::max(1, d.layers), t.format, t.type, payload.data() + at);
        at += t.level_bytes(d, level);
    }
    return true;
}

void ibl_cache_store(const std::string& key, const graph::TextureView& tex) {
    const graph::ResolvedDesc& d = tex.desc;
    const Transfer t = transfer_of(d);
    std::vector<char> payload(t.bytes);
    std::size_t at = 0;
    for (int level = 0; level < std::max(1, d.mips); ++level) {
        const std::size_t n = t.level_bytes(d, level);
        glGetTextureImage(tex.texture, tex.level + level, t.format, t.type, GLsizei(n),
                          payload.data() + at);
        at += n;
    }
    Header h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.version = kVersion;
    h.width = std::uint32_t(d.width);
    h.height = std::uint32_t(d.height);
    h.layers = std::uint32_t(std::max(1, d.layers));
    h.format = std::uint32_t(d.format);
    h.key_bytes = std::uint32_t(key.size());
    h.payload_bytes = t.bytes;
    const std::filesystem::path file = ibl_cache_file(key);
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    const std::filesystem::path tmp = file.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(&h), sizeof h);
        out.write(key.data(), std::streamsize(key.size()));
        out.write(payload.data(), std::streamsize(payload.size()));
        if (!out) {
            log::warn("IBL cache: cannot write {}", tmp.string());
            std::filesystem::remove(tmp, ec);
            return;
        }
    }
    std::filesystem::rename(tmp, file, ec);
    if (ec) log::warn("IBL cache: cannot write {}: {}", file.string(), ec.message());
}

}  // namespace facet::passes
