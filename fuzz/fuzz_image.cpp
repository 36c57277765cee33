// libFuzzer target: bytes → decode_image, the way the loaders call it. The first byte picks the
// call (desired channels 0..4, and float or not), the rest is the file: textures are decoded with
// 0 channels, `facet compare` asks for 3, environment maps force float.
//
// The only exception decode_image may throw is ImageError; anything else escapes and is a finding.
#include <cstddef>
#include <cstdint>
#include <span>

#include "third_party/stb/stb_image.h"  // patched copy, see core/image/stb_image_impl.cpp

#include "core/image/image.h"
#include "fuzz_common.h"

namespace {
// Skip inputs whose header claims more than this many pixels: a 40-byte header may legally ask
// for 16384², and the decoders (TGA, PNM, HDR) then fill the missing data with zeros, which costs
// seconds and gigabytes under the sanitizers without exercising different code.
constexpr long long kMaxFuzzPixels = 1 << 20;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    facet::fuzz::quiet_logs();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const int desired_channels = data[0] % 5;
    const bool force_float = (data[0] & 0x80) != 0;
    const std::span<const std::uint8_t> bytes(data + 1, size - 1);

    int w = 0, h = 0, c = 0;
    if (!bytes.empty() && stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &c) &&
        (long long)w * h > kMaxFuzzPixels)
        return 0;

    try {
        const facet::Image img = facet::decode_image(bytes, "fuzz", desired_channels, force_float);
        // The result must be self-consistent: what the GPU upload trusts.
        const std::size_t expect = img.pixel_count() * std::size_t(img.channels);
        if (img.channels < 1 || img.channels > 4 || img.width <= 0 || img.height <= 0 ||
            img.width > facet::kMaxImageEdge || img.height > facet::kMaxImageEdge ||
            (desired_channels != 0 && img.channels != desired_channels) ||
            (img.is_float ? img.f32.size() : img.u8.size()) != expect ||
            (force_float && !img.is_float))
            __builtin_trap();
    } catch (const facet::ImageError&) {
    }
    return 0;
}
