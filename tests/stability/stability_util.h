#pragma once
// Shared by the stability tests: small renders through the benchmark's Renderer.
#include <cmath>
#include <string>
#include <vector>

#include "bench/lib/bench.h"
#include "bench/lib/bench_measure.h"
#include "bench/lib/bench_runner.h"
#include "core/image/image.h"

namespace facet::stability {

inline bool all_finite(const Image& img) {
    for (float v : img.f32)
        if (!std::isfinite(v)) return false;
    return true;
}

// Real-time shadow mask (default settings unless `p` says otherwise) against exact visibility,
// both at pixel centres of a size.width × size.height image.
inline metrics::Mismatch realtime_vs_exact(app::bench::Renderer& r, graph::Extent size,
                                           app::bench::SweepPoint p = app::bench::default_point()) {
    p.msaa = 1;
    const auto ref = app::bench::reference_visibility(r, size);
    return app::bench::mask_mismatch(r, p, size, ref);
}

// An image of one pipeline resource after one frame of the default pipeline (forward.json).
inline Image render_default(app::bench::Renderer& r, graph::Extent size,
                            const std::string& resource = "hdr") {
    r.use(app::bench::point_desc(app::bench::default_point()), size);
    r.render();
    return r.read(resource);
}

}  // namespace facet::stability
