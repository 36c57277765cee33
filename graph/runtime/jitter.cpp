// Halton (2, 3) jitter of the projection (see jitter.h).
#include "graph/runtime/jitter.h"

#include <algorithm>

namespace facet::graph {

float halton(std::uint32_t index, std::uint32_t base) {
    float f = 1.0f, r = 0.0f;
    while (index > 0) {
        f /= float(base);
        r += f * float(index % base);
        index /= base;
    }
    return r;
}

glm::vec2 jitter_offset(std::uint64_t frame) {
    const auto i = std::uint32_t(frame % kJitterCycle) + 1;
    return {halton(i, 2) - 0.5f, halton(i, 3) - 0.5f};
}

bool wants_jitter(const CompiledGraph& plan) {
    return std::any_of(plan.passes.begin(), plan.passes.end(),
                       [](const CompiledPass& p) { return p.type && p.type->jitter; });
}

void apply_jitter(FrameData& frame, bool on) {
    frame.unjittered_projection = frame.projection;
    frame.jitter = glm::vec2(0.0f);
    if (!on || frame.screen.width < 1 || frame.screen.height < 1) return;
    frame.jitter = jitter_offset(frame.frame_index);
    // Clip x' = x + dx * w moves the image by dx in NDC after the divide (2 * pixels / size):
    // row 0 (and 1) of the projection gain dx (dy) times row 3, for any projection.
    const glm::vec2 ndc(2.0f * frame.jitter.x / float(frame.screen.width),
                        2.0f * frame.jitter.y / float(frame.screen.height));
    glm::mat4& p = frame.projection;
    for (int c = 0; c < 4; ++c) {
        p[c][0] += ndc.x * p[c][3];
        p[c][1] += ndc.y * p[c][3];
    }
}

}  // namespace facet::graph
