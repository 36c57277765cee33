// `facet compare A.png B.png`: how far two images are apart, for checks such as "the windowed
// screenshot equals the headless render". Exit 0 within tolerance, 1 when they differ, 2 when
// an image cannot be read.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/cli.h"
#include "app/command_util.h"
#include "app/commands.h"
#include "app/errors.h"
#include "app/options.h"
#include "core/image/image.h"

namespace facet::app {

const CommandSpec& compare_spec() {
    static const CommandSpec spec = [] {
        CommandSpec s;
        s.name = "compare";
        s.summary = "Compare two images pixel by pixel (RGB, 8-bit): prints the largest channel\n"
                    "difference, the RMSE and the share of pixels beyond the tolerance.";
        s.synopsis = {"compare A.png B.png [--tolerance T] [--max-fraction F] [--diff FILE.png]"};
        s.positionals = {"A.png", "B.png"};
        s.options = {
            {"--tolerance", "T",
             "largest per-channel difference (0..255) that still counts as equal (default 0)"},
            {"--max-fraction", "F",
             "share of pixels (0..1) allowed beyond the tolerance (default 0)"},
            {"--diff", "FILE.png", "write |A - B| scaled x8 as an image"},
        };
        s.notes = "Exit codes: 0 within tolerance, 1 the images differ (or differ in size), 2 "
                  "unreadable input.\n";
        return s;
    }();
    return spec;
}

int cmd_compare(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    const CommandSpec& spec = compare_spec();
    const ParsedArgs a = parse_args(spec, args);
    if (a.help) {
        out << format_help(spec);
        return kExitOk;
    }
    const int tolerance =
        a.has("--tolerance") ? parse_int(*a.get("--tolerance"), "--tolerance", 0, 255) : 0;
    float max_fraction = 0.0f;
    if (auto f = a.get("--max-fraction")) {
        max_fraction = parse_float(*f, "--max-fraction");
        if (max_fraction < 0.0f || max_fraction > 1.0f)
            throw input_error("--max-fraction " + *f + ": must be between 0 and 1");
    }
    Image img[2];
    for (int i = 0; i < 2; ++i) {
        try {
            img[i] = load_image(a.positionals[std::size_t(i)], 3);
        } catch (const std::exception& e) {
            throw input_error(std::string("cannot read image: ") + e.what());
        }
        if (img[i].is_float) {  // .hdr: compare as 8-bit like the PNGs
            Image q;
            q.width = img[i].width;
            q.height = img[i].height;
            q.channels = 3;
            q.u8.resize(img[i].f32.size());
            for (std::size_t k = 0; k < q.u8.size(); ++k)
                q.u8[k] = std::uint8_t(std::lround(std::clamp(img[i].f32[k], 0.0f, 1.0f) * 255.0f));
            img[i] = std::move(q);
        }
    }
    if (img[0].width != img[1].width || img[0].height != img[1].height) {
        err << "facet compare: sizes differ: " << img[0].width << "x" << img[0].height << " vs "
            << img[1].width << "x" << img[1].height << "\n";
        return kExitRuntime;
    }
    const std::size_t n = img[0].pixel_count();
    int max_diff = 0;
    double sq = 0.0;
    std::size_t beyond = 0;
    Image diff;
    if (a.has("--diff")) {
        diff.width = img[0].width;
        diff.height = img[0].height;
        diff.channels = 3;
        diff.u8.resize(n * 3);
    }
    for (std::size_t p = 0; p < n; ++p) {
        int pixel_max = 0;
        for (std::size_t c = 0; c < 3; ++c) {
            const int d = std::abs(int(img[0].u8[p * 3 + c]) - int(img[1].u8[p * 3 + c]));
            pixel_max = std::max(pixel_max, d);
            sq += double(d) * double(d);
            if (!diff.u8.empty()) diff.u8[p * 3 + c] = std::uint8_t(std::min(255, d * 8));
        }
        max_diff = std::max(max_diff, pixel_max);
        if (pixel_max > tolerance) ++beyond;
    }
    const double rmse = n ? std::sqrt(sq / double(n * 3)) : 0.0;
    const double fraction = n ? double(beyond) / double(n) : 0.0;
    char line[256];
    std::snprintf(line, sizeof line,
                  "max channel difference %d, RMSE %.3f, %.4f%% of pixels beyond tolerance %d",
                  max_diff, rmse, fraction * 100.0, tolerance);
    out << line << "\n";
    if (auto d = a.get("--diff")) write_png(*d, diff, out);
    if (fraction > double(max_fraction)) {
        err << "facet compare: the images differ\n";
        return kExitRuntime;
    }
    return kExitOk;
}

}  // namespace facet::app
