#pragma once
// The shading floor: what one pixel of the default forward pass must cost at least on this GL,
// measured by a stand-alone fullscreen pass (shaders/bench/floor.frag: five trilinear 2048² map
// lookups, two-light GGX BRDF, 2 × 9 shadow-compare taps) in the same run, and every forward
// pass's time per covered pixel against it (`facet bench`, floor.csv / floor.md).
#include <filesystem>
#include <ostream>

#include "graph/resource.h"

namespace facet::app::bench {

struct FloorTiming {
    int samples = 1;  // MSAA samples of the target (the driver's actual count)
    // One fullscreen draw on the wall clock, glFinish before and after: on llvmpipe a
    // GL_TIME_ELAPSED query around a lone draw ends before the tiles are rasterized (it read
    // 10 ms where the wall clock read 223 ms at 1280×720), so the wall clock is the measure.
    double median_ms = 0.0;
    double min_ms = 0.0, max_ms = 0.0;
    double ns_per_pixel = 0.0;
    double query_ms = 0.0;  // the GL_TIME_ELAPSED median, for the record
};

// Times the floor shader over a size.width × size.height target with `samples` samples, `frames`
// draws after `warmup`. Needs a current GL 4.5 context.
FloorTiming time_floor(graph::Extent size, int samples, int warmup, int frames);

// The floor at 1× and 4×, then PBRForward of the default pipeline on the built-in scene and the
// asset scenes present: its GPU time per covered pixel against the floor's per pixel. Writes
// floor.csv and floor.md into out_dir.
void run_floor(const std::filesystem::path& out_dir, graph::Extent size, int warmup, int frames,
               std::ostream& out);

}  // namespace facet::app::bench
