#pragma once
// Sub-pixel jitter of the projection for temporal anti-aliasing: the host asks the plan whether
// a pass needs it (PassType::jitter) and, if so, offsets each frame's projection by a point of
// the Halton (2, 3) sequence, so that N still frames sample N distinct positions in each pixel.
#include <cstdint>

#include <glm/glm.hpp>

#include "graph/pass.h"
#include "graph/plan.h"

namespace facet::graph {

// Offsets cycle through this many Halton points (then repeat): enough for the accumulation of
// a still camera to keep improving well past the 32 frames the bench measures.
inline constexpr int kJitterCycle = 128;

// Point `index` (>= 1) of the radical-inverse sequence in `base`, in [0, 1).
float halton(std::uint32_t index, std::uint32_t base);
// The offset of frame `frame`, in pixels, in [-0.5, 0.5)²: Halton (2, 3) point frame % cycle + 1.
glm::vec2 jitter_offset(std::uint64_t frame);
// Whether a pass of the plan asks for jitter.
bool wants_jitter(const CompiledGraph& plan);
// Sets frame.unjittered_projection to frame.projection and, when `on`, jitters frame.projection
// by jitter_offset(frame.frame_index) pixels of frame.screen (frame.jitter; zero when off).
void apply_jitter(FrameData& frame, bool on);

}  // namespace facet::graph
