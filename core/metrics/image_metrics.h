#pragma once
// Error of an image against a reference, as the benchmark reports it. No GL.
//  - RMSE in linear radiance: sqrt(mean over pixels and R,G,B of (a - b)²), on the HDR images
//    (before tone mapping). Pixels where either image is non-finite are left out and counted.
//  - PSNR in dB: 20·log10(peak / RMSE) on the display images (tone-mapped, encoded, in [0, 1]:
//    peak 1), the usual 8-bit image PSNR; +∞ for identical images.
//  - Shadow-mask mismatch: the share of pixels whose shadowed/lit class differs for at least
//    one light. A sample is lit when its visibility is ≥ 0.5 (PCF gives fractions).
#include <cstddef>
#include <limits>
#include <span>

#include "core/image/image.h"

namespace facet::metrics {

struct Rmse {
    double rmse = 0.0;
    double max_abs = 0.0;       // largest per-channel difference
    std::size_t pixels = 0;     // compared
    std::size_t nonfinite = 0;  // left out (NaN/Inf in either image)
};

// Same size, ≥ 3 channels (float or 8-bit; 8-bit reads as k/255). Throws std::invalid_argument.
// Values are clamped to [.., clamp_max] before differencing (max_abs is measured unclamped): the
// benchmark uses 16, where the tone curve has saturated, so that one mirror highlight of radiance
// 200 (sharp in the 1-sample shading, spread by 16 samples) does not outweigh every shadow.
Rmse rmse_rgb(const Image& a, const Image& b,
              float clamp_max = std::numeric_limits<float>::infinity());
// Relative RMSE: sqrt(mean over pixels and R,G,B of (a - b)² / (b² + eps)), b the reference —
// the "relMSE" of the rendering literature, so a 10 % error weighs the same in a dark shadow
// as on a lit wall, and no single bright pixel dominates. Non-finite pixels are left out.
double rel_rmse_rgb(const Image& a, const Image& reference, double eps = 0.01);
double psnr_db(double rmse, double peak = 1.0);
// rmse_rgb then psnr_db with peak 1.
double psnr_display(const Image& a, const Image& b);

struct Mismatch {
    std::size_t differing = 0, pixels = 0;
    double percent = 0.0;
};
// a[l], b[l]: the visibility of light l (channel 0), every image the same size.
Mismatch shadow_mismatch(std::span<const Image> a, std::span<const Image> b);

// Visibility class of one sample (channel 0 of pixel i).
bool lit(const Image& visibility, std::size_t pixel);

}  // namespace facet::metrics
