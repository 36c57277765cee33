#include "core/metrics/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace facet::metrics {

namespace {
float value(const Image& img, std::size_t pixel, int channel) {
    const std::size_t i = pixel * std::size_t(img.channels) + std::size_t(channel);
    return img.is_float ? img.f32[i] : float(img.u8[i]) / 255.0f;
}
void check_same(const Image& a, const Image& b, int min_channels, const char* what) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument(std::string(what) + ": images of different sizes (" +
                                    std::to_string(a.width) + "x" + std::to_string(a.height) +
                                    " and " + std::to_string(b.width) + "x" +
                                    std::to_string(b.height) + ")");
    if (a.channels < min_channels || b.channels < min_channels)
        throw std::invalid_argument(std::string(what) + ": too few channels");
}
}  // namespace

Rmse rmse_rgb(const Image& a, const Image& b, float clamp_max) {
    check_same(a, b, 3, "rmse_rgb");
    Rmse r;
    double sum = 0.0;
    for (std::size_t p = 0; p < a.pixel_count(); ++p) {
        double d2 = 0.0, m = 0.0;
        bool finite = true;
        for (int c = 0; c < 3; ++c) {
            const float x = value(a, p, c), y = value(b, p, c);
            if (!std::isfinite(x) || !std::isfinite(y)) finite = false;
            const double d = double(std::min(x, clamp_max)) - double(std::min(y, clamp_max));
            d2 += d * d;
            m = std::max(m, std::abs(double(x) - double(y)));
        }
        if (!finite) {
            ++r.nonfinite;
            continue;
        }
        sum += d2;
        r.max_abs = std::max(r.max_abs, m);
        ++r.pixels;
    }
    r.rmse = r.pixels ? std::sqrt(sum / double(3 * r.pixels)) : 0.0;
    return r;
}

double rel_rmse_rgb(const Image& a, const Image& b, double eps) {
    check_same(a, b, 3, "rel_rmse_rgb");
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t p = 0; p < a.pixel_count(); ++p) {
        double s = 0.0;
        bool finite = true;
        for (int c = 0; c < 3; ++c) {
            const double x = value(a, p, c), y = value(b, p, c);
            if (!std::isfinite(x) || !std::isfinite(y)) finite = false;
            s += (x - y) * (x - y) / (y * y + eps);
        }
        if (!finite) continue;
        sum += s;
        ++n;
    }
    return n ? std::sqrt(sum / double(3 * n)) : 0.0;
}

double psnr_db(double rmse, double peak) {
    if (!(rmse > 0.0)) return std::numeric_limits<double>::infinity();
    return 20.0 * std::log10(peak / rmse);
}

double psnr_display(const Image& a, const Image& b) {
    return psnr_db(rmse_rgb(a, b).rmse, 1.0);
}

bool lit(const Image& visibility, std::size_t pixel) {
    return value(visibility, pixel, 0) >= 0.5f;
}

Mismatch shadow_mismatch(std::span<const Image> a, std::span<const Image> b) {
    if (a.size() != b.size())
        throw std::invalid_argument("shadow_mismatch: different light counts");
    Mismatch m;
    if (a.empty()) return m;
    for (std::size_t l = 0; l < a.size(); ++l) {
        check_same(a[l], b[l], 1, "shadow_mismatch");
        check_same(a[l], a[0], 1, "shadow_mismatch");
    }
    m.pixels = a[0].pixel_count();
    for (std::size_t p = 0; p < m.pixels; ++p) {
        bool differs = false;
        for (std::size_t l = 0; l < a.size() && !differs; ++l)
            differs = lit(a[l], p) != lit(b[l], p);
        m.differing += differs ? 1 : 0;
    }
    m.percent = m.pixels ? 100.0 * double(m.differing) / double(m.pixels) : 0.0;
    return m;
}

}  // namespace facet::metrics
