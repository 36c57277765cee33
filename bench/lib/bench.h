#pragma once
// `facet bench` (and bench/bench_speed_accuracy): speed against accuracy.
//  - the sweep: shadow resolution × filter × MSAA for each scene, frame time and per-pass times
//    over ≥ 20 frames after warm-up, error against the exact reference (RMSE in linear radiance
//    clamped to [0, 1], also clamped at 16 and raw, relative RMSE, PSNR of the display image,
//    shadow-mask mismatch), the Pareto front and where the default is;
//  - scaling series: frame time against resolution, shadow-casting lights and triangles;
//  - the render graph's own cost: compile time, executor overhead, transient memory;
//  - stability: acne and leak against light elevation for bias settings, error against shadow
//    resolution 64² … 8192².
// Writes CSV files (and, through scripts/plot_bench.py, PNG charts) into the output folder.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "graph/resource.h"

namespace facet::app::bench {

struct BenchOptions {
    graph::Extent size{1280, 720};
    bool quick = false;  // 4 sweep points, built-in scene, smaller image, no scaling series
    int warmup = 5, frames = 20;
    int scaling_frames =
        20;  // timed frames per scaling point (8 MP frames are slow in software GL)
    bool asset_quick =
        false;  // the 4 quick points (not all 48) on DamagedHelmet and the sci-fi case
    std::filesystem::path out_dir = "docs/bench";
    bool sweep = true, scaling = true, graph_cost = true, stability = true;
    bool shadow_fit = true;  // the model-on-a-large-ground study (bench/lib/bench_shadow_fit.h)
    bool floor =
        true;  // the shading floor against PBRForward per covered pixel (bench/lib/bench_floor.h)
    bool assets = true;  // DamagedHelmet and the sci-fi case when ../shared/assets has them
    std::vector<std::string>
        scenes;        // only these (builtin, damaged_helmet, sci_fi_case); empty = all
    bool ibl = true;   // the IBL precompute and prefilter convergence (bench/lib/bench_ibl.cpp)
    bool plot = true;  // run scripts/plot_bench.py on the CSVs
    bool resummarize = false;  // rebuild the Pareto columns and summaries from the sweep CSVs only
    int retime_rounds =
        0;  // > 0: time every point of the sweep CSVs again, interleaved, in this many rounds
    bool tty = false;          // progress line rewritten in place
    std::string command_line;  // recorded in the summary
};

int run_bench(const BenchOptions& options, std::ostream& out, std::ostream& err);
// IBL: precompute ms per 1k HDR (cold, cache hit), prefilter convergence (bench/lib/bench_ibl.cpp).
void run_ibl(const BenchOptions& options, std::ostream& out);

// ---- pieces, also used by the stability tests ----
struct BenchScene {
    std::string name;  // "builtin", "damaged_helmet", "sci_fi_case"
    Scene scene;
    Camera camera;
};
BenchScene builtin_scene();
// The asset scenes present under the assets folder (none without it).
std::vector<BenchScene> asset_scenes(const std::filesystem::path& assets_dir);
std::filesystem::path default_assets_dir();

// One sweep point's settings.
struct SweepPoint {
    int shadow_res = 2048;
    std::string filter = "pcf3";  // hard, pcf3, pcf5, poisson16
    int msaa = 4;
    bool operator==(const SweepPoint&) const = default;
};
SweepPoint default_point();  // what pipelines/forward.json sets
std::vector<SweepPoint> full_sweep();
std::vector<SweepPoint> quick_sweep();
// The forward pipeline desc for a point (forward.json, or forward_nomsaa.json for MSAA 1).
std::vector<std::string> point_sets(const SweepPoint& p);  // the --set edits of a point
std::string point_label(const SweepPoint& p);              // "2048 pcf3 4x"

// Scene builders for the scaling series.
Scene lights_scene(int lights);  // the built-in scene with N shadow-casting lights
Scene triangles_scene(std::size_t triangles, int grid = 8);  // grid² spheres of ~triangles total

// Pareto front on (x, y), both smaller-is-better: true for points no other point dominates.
// With `same` (one id per point), points of equal id are one configuration measured twice (on
// llvmpipe MSAA 2x gets 4 samples: the 2x and 4x rows are the same frame) and do not dominate
// each other: otherwise timing noise alone would push one of the twins off the front.
std::vector<bool> pareto_front(const std::vector<double>& x, const std::vector<double>& y,
                               const std::vector<int>& same = {});
// The sample count the driver gives for `requested` (the smallest supported count ≥ it, for
// RGBA16F multisample textures). Needs a current GL context.
int actual_samples(int requested);

}  // namespace facet::app::bench

namespace facet::app {
// `facet bench [--quick] [--out DIR] ...` (the command table in app/cli.cpp calls it;
// bench/bench_speed_accuracy.cpp is the same as a separate executable).
int cmd_bench(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
}  // namespace facet::app
