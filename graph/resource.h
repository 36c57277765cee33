#pragma once
// Resource descriptions: what a transient texture is (format, size, samples, layers, mip
// levels) or a buffer (its bytes), before and after the screen size is known. Plain C++, no GL.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facet::graph {

enum class Format { RGBA8, SRGBA8, RGBA16F, RGBA32F, RG16F, R32F, R8, Depth32F, Depth24 };

std::string_view format_name(Format f);                     // "rgba16f"
std::optional<Format> parse_format(std::string_view name);  // inverse of format_name
const std::vector<Format>& all_formats();                   // every format, in declaration order
bool is_depth(Format f);
bool is_float(Format f);
int bytes_per_pixel(Format f);

// "screen", [w, h] or {"scale": s}.
struct SizeSpec {
    // ScreenPow2: a square whose side follows the screen, the next power of two of
    // max(width, height) × scale, clamped to [width, height] (the smallest and largest side).
    // Only pass types declare it (a map whose resolution follows the output); the file cannot.
    enum class Kind { Screen, Fixed, Scale, ScreenPow2 } kind = Kind::Screen;
    int width = 0, height = 0;  // Fixed; ScreenPow2: the clamp
    double scale = 1.0;         // Scale (of the screen); ScreenPow2: of the screen's larger side
    bool operator==(const SizeSpec&) const = default;
};

struct ResourceDesc {
    Format format = Format::RGBA8;
    SizeSpec size;
    int samples = 1;
    int layers = 1;
    // A cube map: `layers` counts faces (6 per cube). Only pass types declare it (a cube-map
    // output); the file cannot.
    bool cube = false;
    // Mip levels: 1 (one level), n, or kFullMipChain (down to 1x1 at the resolved size). Each
    // level is a sub-resource the passes of a file name as "x.mip[k]" or "x.mip[a..b]".
    int mips = 1;
    // A buffer (SSBO/UBO-sized data a pass writes and later passes read: a view matrix, a
    // parameter block) instead of a texture: `buffer_bytes` long; the texture fields are unused.
    bool buffer = false;
    std::uint64_t buffer_bytes = 0;
    bool operator==(const ResourceDesc&) const = default;
};
inline constexpr int kFullMipChain = 0;
// The largest buffer a file or a pass type may describe (a typo, not a need, beyond this).
inline constexpr std::uint64_t kMaxBufferBytes = 64ull << 20;

// A buffer of `bytes` bytes (a pass type's default_desc for a buffer output).
ResourceDesc buffer_desc(std::uint64_t bytes);
inline constexpr int kMaxMips = 15;  // a 16384 texture has 15 levels

// Levels of the full chain of a width x height texture (1 for 1x1).
int full_mip_count(int width, int height);

struct Extent {
    int width = 0, height = 0;
    bool operator==(const Extent&) const = default;
};

// A description with the screen size applied: what the GL texture will be.
struct ResolvedDesc {
    Format format = Format::RGBA8;
    int width = 0, height = 0;
    int samples = 1;
    int layers = 1;
    bool cube = false;  // faces in `layers`, 6 per cube
    // A layered target even with one layer (or one cube): the texture holding every element of
    // an array written by a repeated pass, so a shader's sampler type does not follow the count.
    bool array = false;
    int mips = 1;         // levels, each half the size of the one above (at least 1x1)
    bool buffer = false;  // a buffer of buffer_bytes (ResourceDesc::buffer)
    std::uint64_t buffer_bytes = 0;
    bool operator==(const ResolvedDesc&) const = default;
    std::uint64_t bytes() const;  // every level; a buffer's size
};

ResolvedDesc resolve(const ResourceDesc& desc, Extent screen);
// Level `level` of `d` as a texture of its own: the size of that level, one level.
ResolvedDesc level_desc(const ResolvedDesc& d, int level);
std::string describe(const ResolvedDesc& d);  // "1280x720 rgba16f x4", "256x256 rgba16f 9 mips",
                                              // "buffer 304 B"

}  // namespace facet::graph
