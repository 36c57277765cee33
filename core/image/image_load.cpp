// Image decoding with stb_image (the patched copy in third_party/stb, built into facet_core by
// stb_image_impl.cpp). Sizes are checked from the header before decoding, so a hostile or huge
// file is refused without allocating.
#include "third_party/stb/stb_image.h"  // patched copy, see core/image/stb_image_impl.cpp

#include <cstring>
#include <fstream>
#include <limits>
#include <memory>

#include "core/image/image.h"
#include "core/log.h"

namespace facet {
namespace {

std::vector<std::uint8_t> read_file(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw ImageError(log::format("{}: file not found", path.string()));
    if (std::filesystem::is_directory(path, ec))
        throw ImageError(log::format("{}: is a directory, not an image", path.string()));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ImageError(log::format("{}: cannot open for reading", path.string()));
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::streamoff>(in.tellg());
    if (size < 0) throw ImageError(log::format("{}: cannot read", path.string()));
    in.seekg(0, std::ios::beg);
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
        throw ImageError(log::format("{}: read error", path.string()));
    return bytes;
}

struct StbFree {
    void operator()(void* p) const { stbi_image_free(p); }
};

}  // namespace

Image decode_image(std::span<const std::uint8_t> bytes, const std::string& name,
                   int desired_channels, bool force_float) {
    if (desired_channels < 0 || desired_channels > 4)
        throw ImageError(log::format("{}: invalid channel count {}", name, desired_channels));
    if (bytes.empty()) throw ImageError(log::format("{}: empty file, not an image", name));
    if (bytes.size() > std::size_t(std::numeric_limits<int>::max()))
        throw ImageError(log::format("{}: file too large ({} bytes)", name, bytes.size()));
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int len = static_cast<int>(bytes.size());

    int w = 0, h = 0, file_channels = 0;
    if (!stbi_info_from_memory(data, len, &w, &h, &file_channels)) {
        const char* why = stbi_failure_reason();
        throw ImageError(log::format("{}: not an image ({})", name, why ? why : "unknown format"));
    }
    if (w <= 0 || h <= 0) throw ImageError(log::format("{}: invalid image size {}x{}", name, w, h));
    if (w > kMaxImageEdge || h > kMaxImageEdge)
        throw ImageError(log::format("{}: image is {}x{}, larger than the {} pixel limit", name, w,
                                     h, kMaxImageEdge));

    Image img;
    const bool hdr = stbi_is_hdr_from_memory(data, len) != 0;
    int channels_in_file = 0;
    if (hdr || force_float) {
        std::unique_ptr<float, StbFree> px(
            stbi_loadf_from_memory(data, len, &w, &h, &channels_in_file, desired_channels));
        if (!px) {
            const char* why = stbi_failure_reason();
            throw ImageError(
                log::format("{}: corrupt image ({})", name, why ? why : "decode failed"));
        }
        img.is_float = true;
        img.channels = desired_channels ? desired_channels : channels_in_file;
        img.width = w;
        img.height = h;
        img.f32.assign(px.get(), px.get() + img.pixel_count() * std::size_t(img.channels));
    } else {
        std::unique_ptr<stbi_uc, StbFree> px(
            stbi_load_from_memory(data, len, &w, &h, &channels_in_file, desired_channels));
        if (!px) {
            const char* why = stbi_failure_reason();
            throw ImageError(
                log::format("{}: corrupt image ({})", name, why ? why : "decode failed"));
        }
        img.channels = desired_channels ? desired_channels : channels_in_file;
        img.width = w;
        img.height = h;
        img.u8.assign(px.get(), px.get() + img.pixel_count() * std::size_t(img.channels));
    }
    return img;
}

Image load_image(const std::filesystem::path& path, int desired_channels) {
    const auto bytes = read_file(path);
    return decode_image(bytes, path.string(), desired_channels);
}

}  // namespace facet
