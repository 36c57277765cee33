// `facet bench`: speed against accuracy (bench/lib/bench.h). Headless, like `facet render`.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "app/errors.h"
#include "app/options.h"
#include "bench/lib/bench.h"
#include "core/gl/context.h"

namespace facet::app {

namespace {
const CommandSpec& bench_spec() {
    static const CommandSpec spec = [] {
        CommandSpec s;
        s.name = "bench";
        s.summary = "Speed against accuracy: sweep shadow settings × MSAA, error against an exact "
                    "reference, charts.";
        s.synopsis = {
            "bench [--quick] [--out DIR] [--size WxH] [--frames N] [--warmup N] [--scene NAME]...",
            "bench [--asset-quick] [--scaling-frames N] [--no-sweep] [--no-scaling] "
            "[--no-graph-cost]",
            "bench [--no-stability] [--no-shadow-fit] [--no-floor] [--no-ibl] [--no-assets] "
            "[--no-plot]",
            "bench --resummarize [--out DIR] [--scene NAME]...",
            "bench --retime R [--frames N] [--out DIR] [--scene NAME]..."};
        s.options = {
            {"--quick", "",
             "4 sweep points, built-in scene, 480x270, small stability/IBL runs, no scaling or "
             "assets"},
            {"--out", "DIR",
             "where the CSV files, summary_<scene>.md and PNG charts go (default docs/bench)"},
            {"--size", "WxH", "image size of the sweep and the graph cost (default 1280x720)"},
            {"--frames", "N",
             "timed frames per sweep point, at least 20 (default 20); the median is reported"},
            {"--warmup", "N", "untimed frames before them (default 5)"},
            {"--scaling-frames", "N", "timed frames per point of the scaling series (default 20)"},
            {"--scene", "NAME", "sweep only this scene: builtin, damaged_helmet, sci_fi_case",
             true},
            {"--asset-quick", "",
             "only the 4 --quick points (not all 48) on DamagedHelmet and the sci-fi case"},
            {"--no-sweep", "",
             "skip the shadow resolution {512..4096} x filter {hard, pcf3, pcf5, poisson16} x "
             "MSAA {1,2,4} sweep"},
            {"--no-scaling", "",
             "skip the series: frame time against 0.25-8 megapixels, 0-8 lights, 10k-2M triangles"},
            {"--no-graph-cost", "",
             "skip compile time, executor overhead and transient memory with/without aliasing"},
            {"--no-stability", "",
             "skip acne/leak against elevation and error against shadow resolution"},
            {"--no-shadow-fit", "",
             "skip the model on a large ground: shadow-mask mismatch with ShadowDepth fit "
             "scene against view (shadow_fit.csv, shadow_fit.png), with 1-4 cascades "
             "(shadow_cascades.csv), and of a directional, spot and point light "
             "(shadow_kinds.csv)"},
            {"--no-floor", "",
             "skip the shading floor: a fullscreen pass doing the default forward pass's per-pixel "
             "work, against PBRForward's time per covered pixel (floor.csv, floor.md)"},
            {"--no-ibl", "",
             "skip the IBL precompute timing (each 1k HDR, cold and cached) and the prefilter "
             "convergence"},
            {"--no-assets", "", "only the built-in scene (not DamagedHelmet and the sci-fi case)"},
            {"--no-plot", "", "write the CSV files only (no scripts/plot_bench.py)"},
            {"--resummarize", "",
             "measure nothing: Pareto columns, summaries and charts again from the sweep CSVs in "
             "--out"},
            {"--retime", "R",
             "time every point of the sweep CSVs in --out again: R interleaved rounds, --frames in "
             "all"},
        };
        s.notes = "Each sweep point is timed without measuring passes (wall clock of a frame + "
                  "glFinish, median, with\n"
                  "per-pass GPU and CPU medians), then compared with a reference of 16 samples a "
                  "pixel and exact\n"
                  "visibility (Embree shadow rays on the CPU: seconds a frame): RMSE of linear "
                  "radiance clamped to\n"
                  "[0,1] (the Pareto axis), also clamped at 16 and raw, relative RMSE, PSNR of the "
                  "display image and\n"
                  "the shadow-mask mismatch. docs/bench/README.md defines each. On a terminal one "
                  "progress line shows\n"
                  "the current point and an ETA; otherwise one plain line a point.\n"
                  "Asset scenes come from ../shared/assets (FACET_ASSETS overrides); "
                  "FACET_BENCH_DUMP=DIR writes each\n"
                  "point's HDR image, the reference and an error image there.\n"
                  "Examples:\n"
                  "  facet bench --quick --out out/bench\n"
                  "  nice facet bench --out docs/bench\n"
                  "  facet bench --scene builtin --no-scaling --no-stability --out out/bench\n";
        return s;
    }();
    return spec;
}
}  // namespace

int cmd_bench(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    const CommandSpec& spec = bench_spec();
    const ParsedArgs a = parse_args(spec, args);
    if (a.help) {
        out << format_help(spec);
        return kExitOk;
    }
    bench::BenchOptions o;
    o.quick = a.has("--quick");
    if (auto v = a.get("--out")) o.out_dir = *v;
    if (auto v = a.get("--size")) o.size = parse_size(*v, "--size");
    if (auto v = a.get("--frames")) o.frames = parse_int(*v, "--frames", 20, 100000);
    if (auto v = a.get("--warmup")) o.warmup = parse_int(*v, "--warmup", 0, 100000);
    if (auto v = a.get("--scaling-frames"))
        o.scaling_frames = parse_int(*v, "--scaling-frames", 1, 100000);
    o.asset_quick = a.has("--asset-quick");
    o.sweep = !a.has("--no-sweep");
    o.scaling = !a.has("--no-scaling");
    o.graph_cost = !a.has("--no-graph-cost");
    o.stability = !a.has("--no-stability");
    o.shadow_fit = !a.has("--no-shadow-fit");
    o.floor = !a.has("--no-floor");
    o.assets = !a.has("--no-assets");
    o.scenes = a.all("--scene");
    o.ibl = !a.has("--no-ibl");
    o.plot = !a.has("--no-plot");
    o.resummarize = a.has("--resummarize");
    if (auto v = a.get("--retime")) o.retime_rounds = parse_int(*v, "--retime", 1, 100);
    if (o.resummarize || o.retime_rounds > 0)
        o.ibl = o.shadow_fit = o.floor = false;  // only the sweep CSVs
    o.tty = &out == &std::cout && isatty(fileno(stdout));
    o.command_line = "facet bench";
    for (const auto& s : args)
        o.command_line += " " + s;

    std::unique_ptr<gl::Context> context;
    try {
        context = gl::create_headless_context();
    } catch (const gl::ContextError& e) {
        throw runtime_error(e.what());
    }
    try {
        const int rc = bench::run_bench(o, out, err);
        if (rc == kExitOk && o.ibl) bench::run_ibl(o, out);  // bench/lib/bench_ibl.cpp
        return rc;
    } catch (const CliError&) {
        throw;
    } catch (const std::exception& e) {
        throw runtime_error(std::string("bench: ") + e.what());
    }
}

}  // namespace facet::app
