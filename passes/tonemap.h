#pragma once
// Tonemap's one query beyond the frame: how many HDR pixels it met with a NaN or Inf channel.
#include <cstdint>
#include <optional>
#include <string_view>

namespace facet::passes {

// Non-finite pixels in the most recent frame of the live Tonemap pass instance `pass_name`
// (reads a 4-byte GPU counter: call it when needed, not every frame). nullopt if no Tonemap
// instance of that name exists.
std::optional<std::uint32_t> tonemap_nonfinite_pixels(std::string_view pass_name);

}  // namespace facet::passes
