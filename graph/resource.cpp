#include "graph/resource.h"

#include <algorithm>
#include <array>

namespace facet::graph {
namespace {
struct FormatInfo {
    Format format;
    std::string_view name;
    int bytes;
    bool depth, floating;
};
constexpr std::array kFormats = {
    FormatInfo{Format::RGBA8, "rgba8", 4, false, false},
    FormatInfo{Format::SRGBA8, "srgba8", 4, false, false},
    FormatInfo{Format::RGBA16F, "rgba16f", 8, false, true},
    FormatInfo{Format::RGBA32F, "rgba32f", 16, false, true},
    FormatInfo{Format::RG16F, "rg16f", 4, false, true},
    FormatInfo{Format::R32F, "r32f", 4, false, true},
    FormatInfo{Format::R8, "r8", 1, false, false},
    FormatInfo{Format::Depth32F, "depth32f", 4, true, true},
    FormatInfo{Format::Depth24, "depth24", 4, true, false},
};
const FormatInfo& info(Format f) {
    for (const auto& i : kFormats)
        if (i.format == f) return i;
    return kFormats[0];
}
}  // namespace

std::string_view format_name(Format f) {
    return info(f).name;
}
std::optional<Format> parse_format(std::string_view name) {
    for (const auto& i : kFormats)
        if (i.name == name) return i.format;
    return std::nullopt;
}
const std::vector<Format>& all_formats() {
    static const std::vector<Format> formats = [] {
        std::vector<Format> v;
        for (const auto& i : kFormats)
            v.push_back(i.format);
        return v;
    }();
    return formats;
}
bool is_depth(Format f) {
    return info(f).depth;
}
bool is_float(Format f) {
    return info(f).floating;
}
int bytes_per_pixel(Format f) {
    return info(f).bytes;
}

int full_mip_count(int width, int height) {
    int n = 1;
    for (int m = std::max(width, height); m > 1; m >>= 1)
        ++n;
    return n;
}

ResourceDesc buffer_desc(std::uint64_t bytes) {
    ResourceDesc d;
    d.buffer = true;
    d.buffer_bytes = bytes;
    return d;
}

std::uint64_t ResolvedDesc::bytes() const {
    if (buffer) return buffer_bytes;
    std::uint64_t texels = 0;
    for (int l = 0; l < std::max(1, mips); ++l) {
        const ResolvedDesc d = level_desc(*this, l);
        texels += std::uint64_t(d.width) * std::uint64_t(d.height);
    }
    return texels * std::uint64_t(samples) * std::uint64_t(layers) *
           std::uint64_t(bytes_per_pixel(format));
}

ResolvedDesc level_desc(const ResolvedDesc& d, int level) {
    ResolvedDesc r = d;
    r.width = std::max(1, d.width >> level);
    r.height = std::max(1, d.height >> level);
    r.mips = 1;
    return r;
}

ResolvedDesc resolve(const ResourceDesc& desc, Extent screen) {
    ResolvedDesc r{desc.format, 0, 0, desc.samples, desc.layers, desc.cube, false, 1};
    if (desc.buffer) {
        r.buffer = true;
        r.buffer_bytes = desc.buffer_bytes;
        return r;
    }
    switch (desc.size.kind) {
    case SizeSpec::Kind::Screen:
        r.width = screen.width;
        r.height = screen.height;
        break;
    case SizeSpec::Kind::Fixed:
        r.width = desc.size.width;
        r.height = desc.size.height;
        break;
    case SizeSpec::Kind::Scale: {
        // Clamped before the conversion: a hostile scale must not overflow an int (the
        // compiler then reports the size as out of range).
        auto scaled = [&](int v) {
            const double s = double(v) * desc.size.scale + 0.5;
            if (!(s >= 1.0)) return 1;  // also NaN
            return s > 1e9 ? 1000000000 : int(s);
        };
        r.width = scaled(screen.width);
        r.height = scaled(screen.height);
        break;
    }
    case SizeSpec::Kind::ScreenPow2: {
        const double m = double(std::max({screen.width, screen.height, 1})) * desc.size.scale;
        int p = 1;
        while (double(p) < m && p < (1 << 30))
            p <<= 1;
        r.width = r.height =
            std::clamp(p, desc.size.width, std::max(desc.size.width, desc.size.height));
        break;
    }
    }
    // Beyond the chain is the compiler's error (E026); here it is only kept in range.
    r.mips = desc.mips == kFullMipChain ? full_mip_count(r.width, r.height)
                                        : std::clamp(desc.mips, 1, kMaxMips);
    return r;
}

std::string describe(const ResolvedDesc& d) {
    if (d.buffer) return "buffer " + std::to_string(d.buffer_bytes) + " B";
    std::string s = std::to_string(d.width) + "x" + std::to_string(d.height) + " " +
                    std::string(format_name(d.format));
    if (d.samples > 1) s += " x" + std::to_string(d.samples);
    if (d.cube)
        s += d.layers > 6 ? " [" + std::to_string(d.layers / 6) + " cubes]" : " cube";
    else if (d.layers > 1 || d.array)
        s += " [" + std::to_string(d.layers) + " layers]";
    if (d.mips > 1) {
        s += ' ';
        s += std::to_string(d.mips);
        s += " mips";
    }
    return s;
}

}  // namespace facet::graph
