#pragma once
// Measuring one scene: its exact reference, and a sweep point's frame time and error against it.
#include <string>
#include <vector>

#include "bench/lib/bench.h"
#include "bench/lib/bench_runner.h"
#include "core/metrics/image_metrics.h"

namespace facet::app::bench {

struct Reference {
    Image hdr, ldr;          // 16 samples a pixel, exact visibility
    std::vector<Image> vis;  // exact visibility at pixel centres, one per light
    double seconds = 0.0;    // one reference frame, wall clock
};

// Radiance above this is clamped before the RMSE (see metrics::rmse_rgb).
inline constexpr float kRmseClamp = 16.0f;

struct PointResult {
    SweepPoint point;
    int msaa_actual = 0;  // the samples the driver gave (llvmpipe: 2 → 4)
    FrameTiming timing;
    double sweep_ms =
        0.0;             // the frame time the sweep measured (= timing.median_ms unless re-timed)
    metrics::Rmse rmse;  // linear radiance clamped at kRmseClamp (16)
    double rmse_raw = 0.0;   // linear radiance, unclamped
    double rmse_unit = 0.0;  // linear radiance clamped to [0, 1]
    double rel_rmse = 0.0;   // metrics::rel_rmse_rgb (eps 0.01)
    double psnr_db = 0.0;
    metrics::Mismatch mismatch;
};

// Lights whose visibility is compared (the shadow-casting ones among the first 8).
int compared_lights(const Scene& scene);

// The pipeline files' folder (<root>/pipelines).
std::string pipeline_path(const std::string& file);

// The default-style pipeline for a point: forward.json (MSAA 2/4, sample counts edited) or
// forward_nomsaa.json (MSAA 1), with the point's --set edits.
graph::PipelineDesc point_desc(const SweepPoint& p);
// `desc` plus a side-effect ShadowMask pass writing `bench_mask` with the same filter settings
// as its `forward` pass (its sample values are what PBRForward multiplies light by).
graph::PipelineDesc with_mask(graph::PipelineDesc desc, const SweepPoint& p);
// Exact visibility only (ReferenceShadow at the screen size).
graph::PipelineDesc reference_mask_desc();

Reference render_reference(Renderer& r, graph::Extent size);
PointResult measure_point(Renderer& r, const SweepPoint& p, graph::Extent size,
                          const Reference& ref, int warmup, int frames);
// Only the shadow-mask mismatch of a point (no timing, no reference image).
metrics::Mismatch mask_mismatch(Renderer& r, const SweepPoint& p, graph::Extent size,
                                const std::vector<Image>& reference_vis);
std::vector<Image> reference_visibility(Renderer& r, graph::Extent size);

// With FACET_BENCH_DUMP=DIR: writes DIR/<tag>_{hdr,ref}.exr and <tag>_err.png (|a - b| summed
// over R,G,B, ×4, grey) and logs where the squared radiance error comes from (share of the
// brightest-error pixels, mean signed difference: a systematic offset shows there).
void dump_error(const std::string& tag, const Image& hdr, const Image& ref_hdr);

}  // namespace facet::app::bench
