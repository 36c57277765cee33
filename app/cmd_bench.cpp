// `facet bench`: speed against accuracy (app/bench.h). Headless, like `facet render`.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "app/bench.h"
#include "app/errors.h"
#include "app/options.h"
#include "core/gl/context.h"

namespace facet::app {

namespace {
const CommandSpec& bench_spec() {
    static const CommandSpec spec = [] {
        CommandSpec s;
        s.name = "bench";
        s.summary = "Speed against accuracy: sweep shadow settings × MSAA, error against an exact reference, charts.";
        s.synopsis = {"bench [--quick] [--out DIR] [--size WxH] [--frames N] [--warmup N]",
                      "            [--scene NAME]... [--no-sweep] [--no-scaling] [--no-graph-cost] [--no-stability] [--no-assets]",
                      "            [--no-ibl]",
                      "            [--no-plot]"};
        s.options = {
            {"--quick", "", "4 sweep points on the built-in scene at 640x360, no scaling series (under a minute)"},
            {"--out", "DIR", "where the CSV files, summary.md and charts go (default docs/bench)"},
            {"--size", "WxH", "image size of the sweep (default 1280x720)"},
            {"--frames", "N", "timed frames per point, at least 20 (default 20)"},
            {"--warmup", "N", "untimed frames before them (default 5)"},
            {"--no-sweep", "", "skip the shadow resolution × filter × MSAA sweep"},
            {"--no-scaling", "", "skip the resolution / lights / triangles series"},
            {"--no-graph-cost", "", "skip compile time, executor overhead and transient memory"},
            {"--no-stability", "", "skip acne/leak against elevation and error against shadow resolution"},
            {"--no-assets", "", "only the built-in scene (not DamagedHelmet and the sci-fi case)"},
            {"--scene", "NAME", "sweep only this scene: builtin, damaged_helmet, sci_fi_case (repeatable)", true},
            {"--no-ibl", "", "skip the IBL precompute timing (each 1k HDR, cold and cached) and the prefilter convergence"},
            {"--no-plot", "", "write the CSV files only (no scripts/plot_bench.py)"},
        };
        s.notes =
            "The reference renders 16 samples a pixel with exact visibility (Embree shadow rays on the CPU):\n"
            "seconds a frame. On a terminal a progress line shows the current point and an ETA.\n"
            "Examples:\n"
            "  facet bench --quick --out out/bench\n"
            "  nice facet bench --out docs/bench\n";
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
    o.sweep = !a.has("--no-sweep");
    o.scaling = !a.has("--no-scaling");
    o.graph_cost = !a.has("--no-graph-cost");
    o.stability = !a.has("--no-stability");
    o.assets = !a.has("--no-assets");
    o.scenes = a.all("--scene");
    o.ibl = !a.has("--no-ibl");
    o.plot = !a.has("--no-plot");
    o.tty = &out == &std::cout && isatty(fileno(stdout));
    o.command_line = "facet bench";
    for (const auto& s : args) o.command_line += " " + s;

    std::unique_ptr<gl::Context> context;
    try {
        context = gl::create_headless_context();
    } catch (const gl::ContextError& e) {
        throw runtime_error(e.what());
    }
    try {
        const int rc = bench::run_bench(o, out, err);
        if (rc == kExitOk && o.ibl) bench::run_ibl(o, out);  // app/bench_ibl.cpp
        return rc;
    } catch (const CliError&) {
        throw;
    } catch (const std::exception& e) {
        throw runtime_error(std::string("bench: ") + e.what());
    }
}

}  // namespace facet::app
