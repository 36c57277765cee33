#pragma once
// Resource descriptions: what a transient texture is (format, size, samples, layers), before
// and after the screen size is known. Plain C++, no GL.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facet::graph {

enum class Format { RGBA8, SRGBA8, RGBA16F, RGBA32F, RG16F, R32F, R8, Depth32F, Depth24 };

std::string_view format_name(Format f);                   // "rgba16f"
std::optional<Format> parse_format(std::string_view name);  // inverse of format_name
const std::vector<Format>& all_formats();                 // every format, in declaration order
bool is_depth(Format f);
bool is_float(Format f);
int bytes_per_pixel(Format f);

// "screen", [w, h] or {"scale": s}.
struct SizeSpec {
    enum class Kind { Screen, Fixed, Scale } kind = Kind::Screen;
    int width = 0, height = 0;  // Fixed
    double scale = 1.0;         // Scale (of the screen)
    bool operator==(const SizeSpec&) const = default;
};

struct ResourceDesc {
    Format format = Format::RGBA8;
    SizeSpec size;
    int samples = 1;
    int layers = 1;
    // A cube map: `layers` counts faces (6 per cube). Only pass types declare it (a point
    // light's shadow map); the file cannot.
    bool cube = false;
    bool operator==(const ResourceDesc&) const = default;
};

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
    bool cube = false;   // faces in `layers`, 6 per cube
    // A layered target even with one layer (or one cube): the texture holding every element of
    // an array written by a repeated pass, so a shader's sampler type does not follow the count.
    bool array = false;
    bool operator==(const ResolvedDesc&) const = default;
    std::uint64_t bytes() const;
};

ResolvedDesc resolve(const ResourceDesc& desc, Extent screen);
std::string describe(const ResolvedDesc& d);  // "1280x720 rgba16f x4"

}  // namespace facet::graph
