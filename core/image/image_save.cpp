// Image output: 8-bit PNG (stb_image_write), 16-bit grayscale PNG (a tiny writer of our own:
// stb has no 16-bit PNG), and 32-bit float EXR through tinyexr, so values above 1 survive.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <stb_image_write.h>
#include <tinyexr.h>

#include "core/image/image.h"

namespace facet {
namespace {

void check_shape(const std::filesystem::path& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4)
        throw ImageError(path.string() + ": cannot save an image of " +
                         std::to_string(image.width) + "x" + std::to_string(image.height) +
                         " with " + std::to_string(image.channels) + " channels");
    const std::size_t n = image.pixel_count() * std::size_t(image.channels);
    if ((image.is_float ? image.f32.size() : image.u8.size()) != n)
        throw ImageError(path.string() + ": image data size does not match its dimensions");
}

std::uint8_t quantize(float v) {
    if (!(v > 0.0f)) return 0;  // also NaN
    if (v >= 1.0f) return 255;
    return std::uint8_t(std::lround(v * 255.0f));
}

// --- 16-bit PNG: zlib "stored" blocks (no compression) are valid and need no library. ---
std::uint32_t crc32(const std::uint8_t* data, std::size_t n, std::uint32_t crc = 0) {
    static const auto table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int k = 0; k < 8; ++k)
                c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[i] = c;
        }
        return t;
    }();
    crc = ~crc;
    for (std::size_t i = 0; i < n; ++i)
        crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
    return ~crc;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    out.push_back(std::uint8_t(v >> 24));
    out.push_back(std::uint8_t(v >> 16));
    out.push_back(std::uint8_t(v >> 8));
    out.push_back(std::uint8_t(v));
}

void put_chunk(std::vector<std::uint8_t>& out, const char type[4],
               const std::vector<std::uint8_t>& data) {
    put_u32(out, std::uint32_t(data.size()));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put_u32(out, crc32(out.data() + start, out.size() - start));
}

std::vector<std::uint8_t> zlib_stored(const std::vector<std::uint8_t>& raw) {
    std::vector<std::uint8_t> z = {0x78, 0x01};
    std::size_t pos = 0;
    do {
        const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
        const bool last = pos + n == raw.size();
        z.push_back(last ? 1 : 0);
        z.push_back(std::uint8_t(n & 0xFF));
        z.push_back(std::uint8_t(n >> 8));
        z.push_back(std::uint8_t(~n & 0xFF));
        z.push_back(std::uint8_t((~n >> 8) & 0xFF));
        z.insert(z.end(), raw.begin() + std::ptrdiff_t(pos), raw.begin() + std::ptrdiff_t(pos + n));
        pos += n;
    } while (pos < raw.size());
    std::uint32_t a = 1, b = 0;
    for (std::uint8_t v : raw) {
        a = (a + v) % 65521;
        b = (b + a) % 65521;
    }
    put_u32(z, (b << 16) | a);
    return z;
}

// EXR channel names, and the order they must appear in (alphabetical).
std::vector<std::pair<std::string, int>> exr_channels(int channels) {
    switch (channels) {
    case 1:
        return {{"Y", 0}};
    case 2:
        return {{"G", 1}, {"R", 0}};
    case 3:
        return {{"B", 2}, {"G", 1}, {"R", 0}};
    default:
        return {{"A", 3}, {"B", 2}, {"G", 1}, {"R", 0}};
    }
}

std::string take_error(const char* err) {
    std::string s = err ? err : "unknown error";
    if (err) FreeEXRErrorMessage(err);
    return s;
}

}  // namespace

void save_png(const std::filesystem::path& path, const Image& image) {
    check_shape(path, image);
    const std::uint8_t* data = image.u8.data();
    std::vector<std::uint8_t> bytes;
    if (image.is_float) {
        bytes.resize(image.f32.size());
        std::transform(image.f32.begin(), image.f32.end(), bytes.begin(), quantize);
        data = bytes.data();
    }
    if (!stbi_write_png(path.string().c_str(), image.width, image.height, image.channels, data,
                        image.width * image.channels))
        throw ImageError(path.string() + ": cannot write PNG");
}

void save_png16(const std::filesystem::path& path, int width, int height,
                std::span<const std::uint16_t> gray) {
    if (width <= 0 || height <= 0 || gray.size() != std::size_t(width) * std::size_t(height))
        throw ImageError(path.string() + ": 16-bit PNG data size does not match " +
                         std::to_string(width) + "x" + std::to_string(height));
    std::vector<std::uint8_t> raw;
    raw.reserve(std::size_t(height) * (1 + 2 * std::size_t(width)));
    for (int y = 0; y < height; ++y) {
        raw.push_back(0);  // filter: none
        for (int x = 0; x < width; ++x) {
            const std::uint16_t v = gray[std::size_t(y) * std::size_t(width) + std::size_t(x)];
            raw.push_back(std::uint8_t(v >> 8));
            raw.push_back(std::uint8_t(v & 0xFF));
        }
    }
    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<std::uint8_t> ihdr;
    put_u32(ihdr, std::uint32_t(width));
    put_u32(ihdr, std::uint32_t(height));
    ihdr.insert(ihdr.end(),
                {16, 0, 0, 0, 0});  // 16 bit, grayscale, deflate, no filter set, no interlace
    put_chunk(png, "IHDR", ihdr);
    put_chunk(png, "IDAT", zlib_stored(raw));
    put_chunk(png, "IEND", {});
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    if (!out) throw ImageError(path.string() + ": cannot write PNG");
}

void save_exr(const std::filesystem::path& path, const Image& image) {
    check_shape(path, image);
    const std::size_t n = image.pixel_count();
    const auto names = exr_channels(image.channels);
    // Planar copies, one per channel, in the header's (alphabetical) order.
    std::vector<std::vector<float>> planes(names.size(), std::vector<float>(n));
    for (std::size_t c = 0; c < names.size(); ++c) {
        const int src = names[c].second;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t k = i * std::size_t(image.channels) + std::size_t(src);
            planes[c][i] = image.is_float ? image.f32[k] : float(image.u8[k]) / 255.0f;
        }
    }
    std::vector<unsigned char*> ptrs;
    for (auto& p : planes)
        ptrs.push_back(reinterpret_cast<unsigned char*>(p.data()));

    EXRHeader header;
    InitEXRHeader(&header);
    EXRImage exr;
    InitEXRImage(&exr);
    exr.num_channels = int(names.size());
    exr.images = ptrs.data();
    exr.width = image.width;
    exr.height = image.height;

    std::vector<EXRChannelInfo> infos(names.size());
    std::vector<int> types(names.size(), TINYEXR_PIXELTYPE_FLOAT);
    for (std::size_t c = 0; c < names.size(); ++c) {
        std::memset(&infos[c], 0, sizeof(EXRChannelInfo));
        std::snprintf(infos[c].name, sizeof(infos[c].name), "%s", names[c].first.c_str());
    }
    header.num_channels = int(names.size());
    header.channels = infos.data();
    header.pixel_types = types.data();
    header.requested_pixel_types = types.data();  // stored as 32-bit float: exact round trip
    header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;

    const char* err = nullptr;
    if (SaveEXRImageToFile(&exr, &header, path.string().c_str(), &err) != TINYEXR_SUCCESS)
        throw ImageError(path.string() + ": cannot write EXR: " + take_error(err));
}

Image load_exr(const std::filesystem::path& path) {
    const std::string file = path.string();
    EXRVersion version;
    if (ParseEXRVersionFromFile(&version, file.c_str()) != TINYEXR_SUCCESS)
        throw ImageError(file + ": not an OpenEXR file (or unreadable)");
    if (version.multipart || version.non_image)
        throw ImageError(file + ": multi-part / deep EXR is not supported");
    EXRHeader header;
    InitEXRHeader(&header);
    const char* err = nullptr;
    if (ParseEXRHeaderFromFile(&header, &version, file.c_str(), &err) != TINYEXR_SUCCESS)
        throw ImageError(file + ": bad EXR header: " + take_error(err));
    for (int c = 0; c < header.num_channels; ++c)
        header.requested_pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;
    EXRImage exr;
    InitEXRImage(&exr);
    if (LoadEXRImageFromFile(&exr, &header, file.c_str(), &err) != TINYEXR_SUCCESS) {
        FreeEXRHeader(&header);
        throw ImageError(file + ": cannot read EXR: " + take_error(err));
    }
    struct Cleanup {
        EXRHeader* h;
        EXRImage* i;
        ~Cleanup() {
            FreeEXRImage(i);
            FreeEXRHeader(h);
        }
    } cleanup{&header, &exr};
    if (!exr.images) throw ImageError(file + ": tiled EXR is not supported");

    // Map channel names to RGBA positions; a lone Y (or single channel) is grayscale.
    int index[4] = {-1, -1, -1, -1};
    for (int c = 0; c < header.num_channels; ++c) {
        const std::string name = header.channels[c].name;
        if (name == "R")
            index[0] = c;
        else if (name == "G")
            index[1] = c;
        else if (name == "B")
            index[2] = c;
        else if (name == "A")
            index[3] = c;
        else if (name == "Y" && index[0] < 0)
            index[0] = c;
    }
    Image out;
    out.width = exr.width;
    out.height = exr.height;
    out.is_float = true;
    if (index[0] < 0 && header.num_channels > 0) index[0] = 0;
    out.channels = index[3] >= 0 ? 4 : index[2] >= 0 ? 3 : index[1] >= 0 ? 2 : 1;
    out.f32.assign(out.pixel_count() * std::size_t(out.channels), 0.0f);
    for (int c = 0; c < out.channels; ++c) {
        if (index[c] < 0) continue;
        const float* plane = reinterpret_cast<const float*>(exr.images[index[c]]);
        for (std::size_t i = 0; i < out.pixel_count(); ++i)
            out.f32[i * std::size_t(out.channels) + std::size_t(c)] = plane[i];
    }
    return out;
}

void flip_vertical(Image& image) {
    const std::size_t row = std::size_t(image.width) * std::size_t(image.channels);
    for (int y = 0; y < image.height / 2; ++y) {
        const std::size_t a = std::size_t(y) * row, b = std::size_t(image.height - 1 - y) * row;
        if (image.is_float)
            std::swap_ranges(image.f32.begin() + std::ptrdiff_t(a),
                             image.f32.begin() + std::ptrdiff_t(a + row),
                             image.f32.begin() + std::ptrdiff_t(b));
        else
            std::swap_ranges(image.u8.begin() + std::ptrdiff_t(a),
                             image.u8.begin() + std::ptrdiff_t(a + row),
                             image.u8.begin() + std::ptrdiff_t(b));
    }
}

}  // namespace facet
