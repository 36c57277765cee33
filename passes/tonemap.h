#pragma once
// What Tonemap's optional `stats` buffer output holds (std430, written by the shader).
#include <cstdint>

namespace facet::passes {

struct TonemapStats {
    std::uint32_t nonfinite_pixels = 0;  // HDR pixels of the frame with a NaN or Inf channel
};
static_assert(sizeof(TonemapStats) == 4);

}  // namespace facet::passes
