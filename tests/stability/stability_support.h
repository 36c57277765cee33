#pragma once
// Tiny handmade inputs for the stability tests, built in code (no files): PNGs of any size
// (stored deflate blocks, so no zlib is needed) and a one-triangle GLB around an embedded image.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace facet::test {

inline std::uint32_t crc32(const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k)
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}

inline void put_be32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8)
        out.push_back(std::uint8_t(v >> s));
}
inline void put_le32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int s = 0; s < 32; s += 8)
        out.push_back(std::uint8_t(v >> s));
}

inline void png_chunk(std::vector<std::uint8_t>& out, const char* type,
                      const std::vector<std::uint8_t>& data) {
    put_be32(out, std::uint32_t(data.size()));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put_be32(out, crc32(out.data() + start, out.size() - start));
}

// An 8-bit grayscale PNG, every pixel `value`, with a valid zlib stream and CRCs.
inline std::vector<std::uint8_t> png_gray(std::uint32_t width, std::uint32_t height,
                                          std::uint8_t value = 128) {
    std::vector<std::uint8_t> raw;
    raw.reserve(std::size_t(width + 1) * height);
    for (std::uint32_t y = 0; y < height; ++y) {
        raw.push_back(0);  // filter: none
        raw.insert(raw.end(), width, value);
    }
    std::vector<std::uint8_t> z = {0x78, 0x01};
    for (std::size_t pos = 0; pos < raw.size() || pos == 0;) {
        const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
        const bool last = pos + n == raw.size();
        z.push_back(last ? 1 : 0);
        z.push_back(std::uint8_t(n));
        z.push_back(std::uint8_t(n >> 8));
        z.push_back(std::uint8_t(~n));
        z.push_back(std::uint8_t(~n >> 8));
        z.insert(z.end(), raw.begin() + std::ptrdiff_t(pos), raw.begin() + std::ptrdiff_t(pos + n));
        pos += n;
        if (last) break;
    }
    std::uint32_t a = 1, b = 0;
    for (const std::uint8_t c : raw) {
        a = (a + c) % 65521;
        b = (b + a) % 65521;
    }
    put_be32(z, (b << 16) | a);

    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<std::uint8_t> ihdr;
    put_be32(ihdr, width);
    put_be32(ihdr, height);
    ihdr.insert(ihdr.end(), {8, 0, 0, 0, 0});  // 8-bit, grayscale, deflate, filter 0, no interlace
    png_chunk(png, "IHDR", ihdr);
    png_chunk(png, "IDAT", z);
    png_chunk(png, "IEND", {});
    return png;
}

// A GLB: one triangle whose material's base colour texture is `image` (embedded, image/png).
inline std::vector<std::uint8_t> glb_quad_with_png(const std::vector<std::uint8_t>& image) {
    std::vector<std::uint8_t> bin;
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const float uv[6] = {0, 1, 1, 1, 0, 0};
    bin.resize(sizeof pos + sizeof uv);
    std::memcpy(bin.data(), pos, sizeof pos);
    std::memcpy(bin.data() + sizeof pos, uv, sizeof uv);
    const std::size_t image_offset = bin.size();
    bin.insert(bin.end(), image.begin(), image.end());
    while (bin.size() % 4)
        bin.push_back(0);
    const std::string json =
        R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
        R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"material":0}]}],)"
        R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
        R"("textures":[{"source":0}],"images":[{"bufferView":2,"mimeType":"image/png"}],)"
        R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
        R"("min":[0,0,0],"max":[1,1,0]},{"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"}],)"
        R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},)"
        R"({"buffer":0,"byteOffset":36,"byteLength":24},{"buffer":0,"byteOffset":)" +
        std::to_string(image_offset) + R"(,"byteLength":)" + std::to_string(image.size()) +
        R"(}],"buffers":[{"byteLength":)" + std::to_string(bin.size()) + "}]}";
    std::string padded = json;
    while (padded.size() % 4)
        padded += ' ';

    std::vector<std::uint8_t> glb = {'g', 'l', 'T', 'F'};
    put_le32(glb, 2);
    put_le32(glb, std::uint32_t(12 + 8 + padded.size() + 8 + bin.size()));
    put_le32(glb, std::uint32_t(padded.size()));
    put_le32(glb, 0x4E4F534A);  // JSON
    glb.insert(glb.end(), padded.begin(), padded.end());
    put_le32(glb, std::uint32_t(bin.size()));
    put_le32(glb, 0x004E4942);  // BIN
    glb.insert(glb.end(), bin.begin(), bin.end());
    return glb;
}

}  // namespace facet::test
