// run_bench: the sweep, the scaling series, the graph's own cost and the stability chart data,
// as CSV files and a summary, then the charts (scripts/plot_bench.py).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <tuple>

#include "app/paths.h"
#include "bench/lib/bench.h"
#include "bench/lib/bench_floor.h"
#include "bench/lib/bench_front.h"
#include "bench/lib/bench_light_kinds.h"
#include "bench/lib/bench_measure.h"
#include "bench/lib/bench_progress.h"
#include "bench/lib/bench_shadow_fit.h"
#include "bench/lib/bench_stability.h"
#include "core/log.h"
#include "passes/registry.h"

namespace facet::app::bench {

namespace {

using Clock = std::chrono::steady_clock;

std::string num(double v, int precision = 4) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (std::isnan(v)) return "nan";
    std::ostringstream s;
    s << std::setprecision(precision) << std::fixed << v;
    return s.str();
}

class Csv {
public:
    Csv(const std::filesystem::path& path, const std::string& header) : path_(path), out_(path) {
        if (!out_) throw std::runtime_error("cannot write " + path.string());
        out_ << header << "\n";
    }
    template <typename... T> void row(const T&... cells) {
        std::size_t i = 0;
        ((out_ << (i++ ? "," : "") << cells), ...);
        out_ << "\n";
        out_.flush();
    }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    std::ofstream out_;
};

struct SceneSweep {
    std::string scene;
    Reference ref;
    std::vector<PointResult> points;
    std::vector<bool> front_rmse, front_mismatch;
};

graph::Extent megapixel_size(double mp) {
    const double h = std::sqrt(mp * 1e6 * 9.0 / 16.0);
    return {int(std::lround(h * 16.0 / 9.0)), int(std::lround(h))};
}

// The point the summary recommends instead of a default off the front: the front point with
// the lowest RMSE that is no slower than the default, else the fastest front point.
int recommend(const SceneSweep& s, int def) {
    int best = -1;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        if (!s.front_rmse[i]) continue;
        if (s.points[i].timing.median_ms > s.points[std::size_t(def)].timing.median_ms) continue;
        if (best < 0 || s.points[i].rmse_unit < s.points[std::size_t(best)].rmse_unit)
            best = int(i);
    }
    return best;
}

const char* const kSweepHeader =
    "scene,shadow_res,filter,msaa,msaa_actual,is_default,frame_ms,frame_min_ms,frame_max_ms,frames,"
    "frame_ms_sweep,"
    "gpu_ms,cpu_ms,"
    "executor_overhead_ms,rmse,rmse_clamp16,rmse_raw,rel_rmse,max_abs,psnr_db,mismatch_pct,pareto_"
    "rmse,"
    "pareto_mismatch,frame_q1_ms,frame_q3_ms,round_min_ms,round_max_ms";

// A spread column: empty where it was not recorded (CSVs from before these columns).
std::string opt_num(double v) {
    return v > 0.0 ? num(v) : std::string();
}

// The fronts (twins: the same shadow settings and the same actual sample count) and the CSV.
void finish_sweep(const BenchOptions& o, SceneSweep& s) {
    std::vector<double> t, e, m;
    std::vector<int> same;
    std::vector<std::tuple<int, std::string, int>> configs;
    for (const auto& pr : s.points) {
        t.push_back(pr.timing.median_ms);
        e.push_back(pr.rmse_unit);
        m.push_back(pr.mismatch.percent);
        const auto key = std::tuple{pr.point.shadow_res, pr.point.filter, pr.msaa_actual};
        auto it = std::find(configs.begin(), configs.end(), key);
        if (it == configs.end()) it = configs.insert(configs.end(), key);
        same.push_back(int(it - configs.begin()));
    }
    s.front_rmse = pareto_front(t, e, same);
    s.front_mismatch = pareto_front(t, m, same);
    Csv csv(o.out_dir / ("sweep_" + s.scene + ".csv"), kSweepHeader);
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        const auto& pr = s.points[i];
        const auto& rep = pr.timing.report;
        csv.row(s.scene, pr.point.shadow_res, pr.point.filter, pr.point.msaa, pr.msaa_actual,
                pr.point == default_point() ? 1 : 0, num(pr.timing.median_ms),
                num(pr.timing.min_ms), num(pr.timing.max_ms), pr.timing.frames,
                num(pr.sweep_ms > 0 ? pr.sweep_ms : pr.timing.median_ms), num(rep.frame_gpu_ms),
                num(rep.frame_cpu_ms), num(rep.executor_overhead_ms), num(pr.rmse_unit, 6),
                num(pr.rmse.rmse, 6), num(pr.rmse_raw, 6), num(pr.rel_rmse, 6),
                num(pr.rmse.max_abs, 4), num(pr.psnr_db, 3), num(pr.mismatch.percent, 4),
                s.front_rmse[i] ? 1 : 0, s.front_mismatch[i] ? 1 : 0, opt_num(pr.timing.q1_ms),
                opt_num(pr.timing.q3_ms), opt_num(pr.timing.round_min_ms),
                opt_num(pr.timing.round_max_ms));
    }
}

void run_sweeps(const BenchOptions& o, std::vector<BenchScene>& scenes, Progress& progress,
                std::ostream& out, std::vector<SceneSweep>& results) {
    for (auto& bs : scenes) {
        const bool few = o.quick || (o.asset_quick && bs.name != "builtin");
        const auto points = few ? quick_sweep() : full_sweep();
        // One set of files per scene, so scenes can be run (and re-run) separately.
        Csv passes_csv(o.out_dir / ("sweep_passes_" + bs.name + ".csv"),
                       "scene,shadow_res,filter,msaa,pass,type,gpu_ms,cpu_ms");
        Csv ref_csv(o.out_dir / ("reference_" + bs.name + ".csv"),
                    "scene,width,height,samples_per_pixel,seconds,triangles,lights");
        Renderer r(bs.scene, bs.camera);
        SceneSweep s;
        s.scene = bs.name;
        out << "bench: " << bs.name << ": reference (" << o.size.width << "x" << o.size.height
            << ", 16 spp, exact visibility)...\n"
            << std::flush;
        s.ref = render_reference(r, o.size);
        out << "bench: " << bs.name << ": reference took " << num(s.ref.seconds, 2) << " s\n";
        ref_csv.row(bs.name, o.size.width, o.size.height, 16, num(s.ref.seconds, 3),
                    bs.scene.triangle_count(), bs.scene.lights.size());
        progress.begin("sweep " + bs.name, int(points.size()));
        for (const auto& p : points) {
            progress.step(point_label(p));
            PointResult pr = measure_point(r, p, o.size, s.ref, o.warmup, o.frames);
            pr.msaa_actual = actual_samples(p.msaa);
            progress.done(num(pr.timing.median_ms, 1) + " ms, RMSE " + num(pr.rmse_unit, 4) +
                          " (<=16 " + num(pr.rmse.rmse, 4) + ", raw " + num(pr.rmse_raw, 4) +
                          ", rel " + num(pr.rel_rmse, 4) + "), PSNR " + num(pr.psnr_db, 1) +
                          " dB, mismatch " + num(pr.mismatch.percent, 2) + "%");
            for (const auto& pt : pr.timing.report.passes)
                passes_csv.row(bs.name, p.shadow_res, p.filter, p.msaa, pt.pass, pt.type,
                               num(pt.gpu_ms), num(pt.cpu_ms));
            s.points.push_back(std::move(pr));
        }
        progress.end();
        finish_sweep(o, s);
        results.push_back(std::move(s));
    }
}

// --resummarize: the sweeps as their CSV files have them (a run's measurements), fronts again.
std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::vector<std::map<std::string, std::string>> rows;
    std::string line;
    std::vector<std::string> header;
    auto split = [](const std::string& l) {
        std::vector<std::string> cells;
        std::stringstream ss(l);
        for (std::string c; std::getline(ss, c, ',');)
            cells.push_back(c);
        return cells;
    };
    if (!std::getline(in, line)) return rows;
    header = split(line);
    while (std::getline(in, line)) {
        const auto cells = split(line);
        std::map<std::string, std::string> row;
        for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i)
            row[header[i]] = cells[i];
        rows.push_back(std::move(row));
    }
    return rows;
}

std::vector<SceneSweep> read_sweeps(const BenchOptions& o) {
    std::vector<SceneSweep> out;
    for (const char* scene : {"builtin", "damaged_helmet", "sci_fi_case"}) {
        if (!o.scenes.empty() &&
            std::find(o.scenes.begin(), o.scenes.end(), scene) == o.scenes.end())
            continue;
        const auto rows = read_csv(o.out_dir / (std::string("sweep_") + scene + ".csv"));
        if (rows.empty()) continue;
        SceneSweep s;
        s.scene = scene;
        for (const auto& ref : read_csv(o.out_dir / (std::string("reference_") + scene + ".csv")))
            s.ref.seconds = std::stod(ref.at("seconds"));
        auto get = [](const std::map<std::string, std::string>& r, const char* k,
                      const char* fallback = "0") {
            const auto it = r.find(k);
            return it == r.end() ? std::string(fallback) : it->second;
        };
        for (const auto& r : rows) {
            PointResult p;
            p.point = {std::stoi(get(r, "shadow_res")), get(r, "filter"),
                       std::stoi(get(r, "msaa"))};
            p.msaa_actual = r.count("msaa_actual") ? std::stoi(get(r, "msaa_actual"))
                                                   : actual_samples(p.point.msaa);
            p.timing.median_ms = std::stod(get(r, "frame_ms"));
            p.timing.min_ms = std::stod(get(r, "frame_min_ms"));
            p.timing.max_ms = std::stod(get(r, "frame_max_ms"));
            p.timing.frames = std::stoi(get(r, "frames"));
            const auto opt = [&](const char* k) {
                const std::string v = get(r, k);
                return v.empty() ? 0.0 : std::stod(v);
            };
            p.timing.q1_ms = opt("frame_q1_ms");
            p.timing.q3_ms = opt("frame_q3_ms");
            p.timing.round_min_ms = opt("round_min_ms");
            p.timing.round_max_ms = opt("round_max_ms");
            p.sweep_ms = std::stod(get(r, "frame_ms_sweep", get(r, "frame_ms").c_str()));
            p.timing.report.frame_gpu_ms = std::stod(get(r, "gpu_ms"));
            p.timing.report.frame_cpu_ms = std::stod(get(r, "cpu_ms"));
            p.timing.report.executor_overhead_ms = std::stod(get(r, "executor_overhead_ms"));
            p.rmse_unit = std::stod(get(r, "rmse"));
            p.rmse.rmse = std::stod(get(r, "rmse_clamp16"));
            p.rmse_raw = std::stod(get(r, "rmse_raw"));
            p.rel_rmse = std::stod(get(r, "rel_rmse"));
            p.rmse.max_abs = std::stod(get(r, "max_abs"));
            p.psnr_db = std::stod(get(r, "psnr_db"));
            p.mismatch.percent = std::stod(get(r, "mismatch_pct"));
            s.points.push_back(std::move(p));
        }
        finish_sweep(o, s);
        out.push_back(std::move(s));
    }
    return out;
}

void run_scaling(const BenchOptions& o, Progress& progress) {
    const int warm = std::max(1, std::min(2, o.warmup)), frames = o.scaling_frames;
    {
        Csv csv(o.out_dir / "scaling_resolution.csv",
                "megapixels,width,height,frame_ms,gpu_ms,cpu_ms");
        const double mps[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0};
        BenchScene bs = builtin_scene();
        Renderer r(bs.scene, bs.camera);
        const auto desc = point_desc(default_point());
        progress.begin("scaling resolution", 6);
        for (double mp : mps) {
            const auto size = megapixel_size(mp);
            progress.step(std::to_string(size.width) + "x" + std::to_string(size.height));
            r.use(desc, size);
            const auto t = r.time_frames(warm, frames);
            csv.row(num(mp, 2), size.width, size.height, num(t.median_ms),
                    num(t.report.frame_gpu_ms), num(t.report.frame_cpu_ms));
            progress.done(num(t.median_ms, 1) + " ms");
        }
        progress.end();
    }
    {
        Csv csv(o.out_dir / "scaling_lights.csv", "lights,frame_ms,gpu_ms,cpu_ms,shadow_gpu_ms");
        BenchScene bs = builtin_scene();
        Renderer r(bs.scene, bs.camera);
        const auto desc = point_desc(default_point());
        progress.begin("scaling lights", 9);
        for (int n = 0; n <= 8; ++n) {
            progress.step(std::to_string(n) + " lights");
            r.set_scene(lights_scene(n));
            r.use(desc, o.size);
            const auto t = r.time_frames(warm, frames);
            double shadow = 0.0;
            for (const auto& p : t.report.passes)
                if (p.type == "ShadowDepth") shadow += p.gpu_ms;
            csv.row(n, num(t.median_ms), num(t.report.frame_gpu_ms), num(t.report.frame_cpu_ms),
                    num(shadow));
            progress.done(num(t.median_ms, 1) + " ms");
        }
        progress.end();
    }
    {
        Csv csv(o.out_dir / "scaling_triangles.csv",
                "target_triangles,triangles,instances,frame_ms,gpu_ms,cpu_ms");
        const std::size_t targets[] = {10000, 30000, 100000, 300000, 1000000, 2000000};
        Scene first = triangles_scene(targets[0]);
        Camera cam = first.cameras.front();
        Renderer r(first, cam);
        const auto desc = point_desc(default_point());
        progress.begin("scaling triangles", 6);
        for (std::size_t target : targets) {
            progress.step(std::to_string(target) + " triangles");
            Scene s = triangles_scene(target);
            const std::size_t tris = s.triangle_count(), inst = s.instances.size();
            r.camera() = s.cameras.front();
            r.set_scene(std::move(s));
            r.use(desc, o.size);
            const auto t = r.time_frames(warm, frames);
            csv.row(target, tris, inst, num(t.median_ms), num(t.report.frame_gpu_ms),
                    num(t.report.frame_cpu_ms));
            progress.done(num(t.median_ms, 1) + " ms");
        }
        progress.end();
    }
}

void run_graph_cost(const BenchOptions& o, std::ostream& out) {
    Csv csv(o.out_dir / "graph_cost.csv",
            "pipeline,passes,resources,physical_textures,compile_us_median,compile_us_min,executor_"
            "overhead_ms,"
            "frame_cpu_ms,bytes_aliased,bytes_unaliased,aliasing_saving_pct");
    BenchScene bs = builtin_scene();
    Renderer r(bs.scene, bs.camera);
    // The shipped pipelines, and one where the memory plan has something to share: aliasing only
    // reuses a texture of the same format, size, samples and layers whose lifetime does not
    // overlap, and in forward.json nothing qualifies (the shadow maps: one depth32f 2048² texture
    // per light, alike but all read by PBRForward; hdr_ms, depth_ms, hdr, ldr all differ), so it
    // saves nothing there. A post-processing chain of full-screen HDR steps (Downsample with
    // factor 1, a copy, stands in for bloom/exposure/colour passes) ping-pongs between two.
    std::vector<std::pair<std::string, graph::PipelineDesc>> pipelines;
    for (const char* file : {"forward.json", "forward_nomsaa.json", "debug.json", "reference.json"})
        pipelines.emplace_back(file, load_desc(pipeline_path(file)));
    pipelines.emplace_back("post_chain", parse_desc(R"({"pipeline": "post_chain",
        "passes": [
          {"name": "shadow", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "shadow_map[]", "view": "shadow_view[]"}},
          {"name": "forward", "type": "PBRForward", "inputs": {"shadow_maps": "shadow_map[]", "shadow_views": "shadow_view[]"},
           "outputs": {"color": "hdr0", "depth": "depth"}},
          {"name": "post1", "type": "Downsample", "inputs": {"src": "hdr0"}, "outputs": {"dst": "hdr1"}, "params": {"factor": 1}},
          {"name": "post2", "type": "Downsample", "inputs": {"src": "hdr1"}, "outputs": {"dst": "hdr2"}, "params": {"factor": 1}},
          {"name": "post3", "type": "Downsample", "inputs": {"src": "hdr2"}, "outputs": {"dst": "hdr3"}, "params": {"factor": 1}},
          {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hdr3"}, "outputs": {"ldr": "ldr"}}],
        "output": "ldr"})",
                                                    "<post_chain>"));
    for (const auto& [name, desc] : pipelines) {
        const std::string file = name;
        graph::CompileOptions co;
        co.screen = o.size;
        co.repeat_sets = passes::builtin_registry().set_sizes(&bs.scene);
        std::vector<double> us;
        const int reps = o.quick ? 50 : 300;
        std::optional<graph::CompiledGraph> g;
        for (int i = 0; i < reps; ++i) {
            const auto t0 = Clock::now();
            auto res = graph::compile(desc, passes::builtin_registry(), co);
            us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
            if (!res.ok()) throw std::runtime_error(file + " does not compile");
            if (!g) g = std::move(*res.graph);
        }
        // The executor's own per-frame CPU time, from frames of the real pipeline (the reference
        // is seconds a frame: one frame is enough to show its overhead is not the graph's).
        const bool is_ref = file == "reference.json";
        r.use(desc, o.size);
        const auto t = r.time_frames(is_ref ? 0 : 2, is_ref ? 1 : std::min(o.frames, 10));
        const double saving =
            g->bytes_unaliased
                ? 100.0 * (1.0 - double(g->bytes_aliased) / double(g->bytes_unaliased))
                : 0.0;
        csv.row(file, g->passes.size(), g->resources.size(), g->physical.size(), num(median(us), 1),
                num(*std::min_element(us.begin(), us.end()), 1),
                num(t.report.executor_overhead_ms, 4), num(t.report.frame_cpu_ms, 4),
                g->bytes_aliased, g->bytes_unaliased, num(saving, 1));
        out << "bench: graph cost " << file << ": compile " << num(median(us), 0)
            << " us, executor overhead " << num(t.report.executor_overhead_ms, 3)
            << " ms/frame, transients " << g->bytes_aliased / (1 << 20) << " MiB aliased vs "
            << g->bytes_unaliased / (1 << 20) << " MiB\n";
    }
}

void run_stability(const BenchOptions& o, Progress& progress) {
    const std::vector<float> elevations =
        o.quick ? std::vector<float>{2, 5, 30, 89}
                : std::vector<float>{2, 3, 5, 8, 10, 15, 20, 30, 45, 60, 75, 89};
    const auto biases = o.quick ? std::vector<BiasSetting>{default_bias()} : bias_settings();
    {
        Csv csv(o.out_dir / "stability_bias.csv",
                "bias,bias_constant,bias_slope,bias_normal,elevation_deg,acne_fraction,leak_texels,"
                "texel_world");
        progress.begin("stability bias", int(elevations.size() * biases.size()));
        for (const auto& b : biases)
            for (float e : elevations) {
                progress.step(b.name + " " + num(e, 0) + " deg");
                const AcneLeak a = measure_acne_leak(e, b);
                csv.row(b.name, num(b.constant, 2), num(b.slope, 2), num(b.normal, 2), num(e, 1),
                        num(a.acne_fraction, 5), num(a.leak_texels, 3), num(a.texel_world, 5));
                progress.done("acne " + num(100.0 * a.acne_fraction, 2) + "%, leak " +
                              num(a.leak_texels, 2) + " texels");
            }
        progress.end();
    }
    {
        // Error against shadow resolution, 64² … 8192² (PCF 3×3, no MSAA: the mask only).
        Csv csv(o.out_dir / "stability_resolution.csv", "shadow_res,mismatch_pct");
        BenchScene bs = builtin_scene();
        Renderer r(bs.scene, bs.camera);
        const graph::Extent size = o.quick ? graph::Extent{320, 180} : graph::Extent{640, 360};
        const auto ref = reference_visibility(r, size);
        const std::vector<int> res =
            o.quick ? std::vector<int>{64, 8192}
                    : std::vector<int>{64, 128, 256, 512, 1024, 2048, 4096, 8192};
        progress.begin("stability resolution", int(res.size()));
        for (int s : res) {
            progress.step(std::to_string(s) + "^2");
            const auto m = mask_mismatch(r, {s, "pcf3", 1}, size, ref);
            csv.row(s, num(m.percent, 4));
            progress.done(num(m.percent, 2) + "% mismatch");
        }
        progress.end();
    }
}

// "IQR 850–1010, rounds 960–1040, frames 820–1750" (the parts recorded).
std::string spread_text(const FrameTiming& t) {
    std::string s;
    if (t.q1_ms > 0.0) s += "IQR " + num(t.q1_ms, 0) + "–" + num(t.q3_ms, 0) + ", ";
    if (t.round_min_ms > 0.0)
        s += "rounds " + num(t.round_min_ms, 0) + "–" + num(t.round_max_ms, 0) + ", ";
    return s + "frames " + num(t.min_ms, 0) + "–" + num(t.max_ms, 0);
}

void write_summary(const BenchOptions& o, const std::vector<SceneSweep>& sweeps,
                   std::ostream& out) {
    for (const auto& s : sweeps) {
        const auto md_path = o.out_dir / ("summary_" + s.scene + ".md");
        std::string command = "Command: `" + o.command_line + "`";
        std::ostringstream size_line;
        size_line
            << "Size " << o.size.width << "x" << o.size.height << ", " << o.frames
            << " timed frames after " << o.warmup
            << " warm-up frames per point. Frame time: wall clock of one frame including glFinish "
            << "(median).";
        std::string size_text = size_line.str();
        if (o.resummarize ||
            o.retime_rounds >
                0) {  // the run's own command line and settings, and how it was rebuilt
            std::ifstream old(md_path);
            for (std::string line; std::getline(old, line);) {
                if (line.rfind("Command: ", 0) == 0) command = line;
                if (line.rfind("Size ", 0) == 0) size_text = line;
            }
            if (command.find(o.command_line) == std::string::npos)
                command += " (then rebuilt from the CSV by `" + o.command_line + "`)";
        }
        std::ofstream md(md_path);
        md << command << "\n\n";
        md << size_text << "\n\n";
        if (!s.points.empty() && s.points.front().sweep_ms > 0.0 &&
            s.points.front().sweep_ms != s.points.front().timing.median_ms)
            md << "Frame times re-measured after the sweep (`--retime`): every point again in "
                  "interleaved rounds, "
                  "alternating order, median of "
               << s.points.front().timing.frames
               << " frames; `frame_ms_sweep` "
                  "in the CSV has the sweep's own (drifting with the shared machine's load).\n\n";
        md << "## " << s.scene << "\n\nReference: " << num(s.ref.seconds, 2) << " s a frame.\n\n"
           << "| point | frame ms | spread ms | RMSE [0,1] | RMSE ≤16 | RMSE raw | rel. RMSE | "
              "PSNR dB | "
              "mismatch % | Pareto (RMSE) | Pareto (mismatch) |\n"
           << "|---|---|---|---|---|---|---|---|---|---|---|\n";
        int def = -1;
        for (std::size_t i = 0; i < s.points.size(); ++i) {
            const auto& p = s.points[i];
            const bool is_def = p.point == default_point();
            if (is_def) def = int(i);
            if (!s.front_rmse[i] && !s.front_mismatch[i] && !is_def) continue;
            md << "| " << point_label(p.point) << (is_def ? " **(default)**" : "") << " | "
               << num(p.timing.median_ms, 2) << " | " << spread_text(p.timing) << " | "
               << num(p.rmse_unit, 5) << " | " << num(p.rmse.rmse, 5) << " | " << num(p.rmse_raw, 5)
               << " | " << num(p.rel_rmse, 4) << " | " << num(p.psnr_db, 2) << " | "
               << num(p.mismatch.percent, 3) << " | " << (s.front_rmse[i] ? "yes" : "") << " | "
               << (s.front_mismatch[i] ? "yes" : "") << " |\n";
        }
        md << "\n(Only Pareto points and the default are listed; sweep_" << s.scene
           << ".csv has all.)\n\n";
        for (int req : {2, 4})
            for (const auto& p : s.points)
                if (p.point.msaa == req && p.msaa_actual != req) {
                    md << "The driver gives " << p.msaa_actual << " samples for MSAA " << req
                       << "x: those rows render "
                       << "the same frame as the " << p.msaa_actual
                       << "x rows (equal error, timing noise apart) and "
                       << "are not counted as dominating them.\n\n";
                    break;
                }
        std::vector<ScenePoint> pts;
        for (const auto& p : s.points)
            pts.push_back(
                {p.point, p.msaa_actual, p.timing.median_ms, p.rmse_unit, p.mismatch.percent});
        const TwinNoise noise = twin_noise(pts);
        if (def >= 0 && noise.pairs > 0) {
            const auto& d = s.points[std::size_t(def)];
            md << "Timing noise: "
               << twin_noise_text(noise, "MSAA 2x and 4x where the driver gives the same samples")
               << "; single frames of the default took " << num(d.timing.min_ms, 0) << "–"
               << num(d.timing.max_ms, 0) << " ms around its median of "
               << num(d.timing.median_ms, 0) << " ms";
            if (d.sweep_ms > 0.0 && d.sweep_ms != d.timing.median_ms)
                md << " (the sweep's own median: " << num(d.sweep_ms, 0) << " ms)";
            md << ". A frame-time margin under " << num(noise.max_pct, 1)
               << " % is inside the noise.\n\n";
        }
        if (def >= 0) {
            const bool on = s.front_rmse[std::size_t(def)];
            std::string line = s.scene + ": the default (" + point_label(default_point()) +
                               ") is " + (on ? "on" : "NOT on") +
                               " the Pareto front (frame time vs RMSE [0,1])";
            if (!on) {
                const int rec = recommend(s, def);
                if (rec >= 0) {
                    const auto& r = s.points[std::size_t(rec)];
                    line += "; better: " + point_label(r.point);
                    const double t0 = s.points[std::size_t(def)].timing.median_ms,
                                 t1 = r.timing.median_ms;
                    if (noise.pairs > 0 && t1 > 0.0) {
                        const double margin = 100.0 * (t0 - t1) / t1;
                        line += " (" + num(margin, 1) +
                                " % faster: " + (margin > noise.max_pct ? "outside" : "inside") +
                                " the timing noise)";
                    }
                }
            }
            line += std::string(s.front_mismatch[std::size_t(def)] ? "; on" : "; not on") +
                    " the front of frame time vs shadow mismatch";
            md << line << ".\n\n";
            out << "bench: " << line << "\n";
        }
    }
}

// The scene set's front (bench_front.h) from every sweep CSV in --out of the same image size
// (the ones just written and those of earlier runs), when there are two or more.
void write_all_scenes_front(const BenchOptions& o, std::ostream& out) {
    BenchOptions all = o;
    all.scenes.clear();
    std::vector<std::vector<ScenePoint>> scenes;
    std::vector<std::string> names;
    std::string size;
    for (const auto& s : read_sweeps(all)) {
        std::string this_size;
        for (const auto& ref : read_csv(o.out_dir / ("reference_" + s.scene + ".csv")))
            this_size = ref.at("width") + "x" + ref.at("height");
        if (size.empty()) size = this_size;
        if (this_size != size) continue;
        std::vector<ScenePoint> pts;
        for (const auto& p : s.points)
            pts.push_back(
                {p.point, p.msaa_actual, p.timing.median_ms, p.rmse_unit, p.mismatch.percent});
        scenes.push_back(std::move(pts));
        names.push_back(s.scene);
    }
    const std::string verdict = write_all_scenes(o.out_dir, names, all_scenes_front(scenes));
    if (!verdict.empty()) out << "bench: " << verdict << "\n";
}

}  // namespace

// --retime R: the sweep's points in one order drift with the machine's load (a shared machine:
// other builds start and stop). Every point of the CSV is timed again in R rounds of
// ceil(frames / R) frames, round-robin, every other round in reverse order, and its frame time is
// the median of all of them; the errors are the sweep's (they do not depend on timing).
void retime_sweeps(const BenchOptions& o, std::vector<SceneSweep>& sweeps, Progress& progress) {
    std::vector<BenchScene> scenes;
    scenes.push_back(builtin_scene());
    for (auto& s : asset_scenes(default_assets_dir()))
        scenes.push_back(std::move(s));
    const int rounds = o.retime_rounds, per = std::max(1, (o.frames + rounds - 1) / rounds);
    for (auto& s : sweeps) {
        const auto it = std::find_if(scenes.begin(), scenes.end(),
                                     [&](const BenchScene& b) { return b.name == s.scene; });
        if (it == scenes.end()) continue;
        graph::Extent size = o.size;
        for (const auto& ref : read_csv(o.out_dir / ("reference_" + s.scene + ".csv")))
            size = {std::stoi(ref.at("width")), std::stoi(ref.at("height"))};
        Renderer r(it->scene, it->camera);
        const std::size_t n = s.points.size();
        std::vector<std::vector<double>> samples(n), gpu(n), cpu(n), overhead(n), round_ms(n);
        progress.begin("retime " + s.scene, int(n) * rounds);
        for (int round = 0; round < rounds; ++round)
            for (std::size_t k = 0; k < n; ++k) {
                const std::size_t i = round % 2 ? n - 1 - k : k;
                const auto& p = s.points[i].point;
                progress.step(point_label(p) + " (round " + std::to_string(round + 1) + ")");
                r.use(point_desc(p), size);
                const auto t = r.time_frames(1, per);
                samples[i].insert(samples[i].end(), t.samples.begin(), t.samples.end());
                round_ms[i].push_back(t.median_ms);
                gpu[i].push_back(t.report.frame_gpu_ms);
                cpu[i].push_back(t.report.frame_cpu_ms);
                overhead[i].push_back(t.report.executor_overhead_ms);
                progress.done(num(t.median_ms, 1) + " ms");
            }
        progress.end();
        for (std::size_t i = 0; i < n; ++i) {
            auto& pr = s.points[i];
            if (pr.sweep_ms <= 0.0) pr.sweep_ms = pr.timing.median_ms;
            pr.timing.median_ms = median(samples[i]);
            pr.timing.min_ms = *std::min_element(samples[i].begin(), samples[i].end());
            pr.timing.max_ms = *std::max_element(samples[i].begin(), samples[i].end());
            pr.timing.frames = int(samples[i].size());
            pr.timing.q1_ms = quantile(samples[i], 0.25);
            pr.timing.q3_ms = quantile(samples[i], 0.75);
            pr.timing.round_min_ms = *std::min_element(round_ms[i].begin(), round_ms[i].end());
            pr.timing.round_max_ms = *std::max_element(round_ms[i].begin(), round_ms[i].end());
            pr.timing.report.frame_gpu_ms = median(gpu[i]);
            pr.timing.report.frame_cpu_ms = median(cpu[i]);
            pr.timing.report.executor_overhead_ms = median(overhead[i]);
        }
        finish_sweep(o, s);
    }
}

int run_bench(const BenchOptions& opts, std::ostream& out, std::ostream& err) {
    BenchOptions o = opts;
    if (o.quick) {
        o.size = {480, 270};
        o.scaling = false;
        o.assets = false;
        o.warmup = std::min(o.warmup, 2);
    }
    std::filesystem::create_directories(o.out_dir);
    Progress progress(out, o.tty);
    const auto t0 = Clock::now();
    std::vector<SceneSweep> sweeps;
    if (o.resummarize || o.retime_rounds > 0) {  // only the fronts, summaries and charts again
        sweeps = read_sweeps(o);
        if (sweeps.empty())
            throw std::runtime_error("no sweep_<scene>.csv in " + o.out_dir.string());
        if (o.retime_rounds > 0) retime_sweeps(o, sweeps, progress);
        write_summary(o, sweeps, out);
        write_all_scenes_front(o, out);
        o.graph_cost = o.scaling = o.stability = false;
    } else if (o.sweep) {
        std::vector<BenchScene> scenes;
        auto wanted = [&](const std::string& name) {
            return o.scenes.empty() ||
                   std::find(o.scenes.begin(), o.scenes.end(), name) != o.scenes.end();
        };
        if (wanted("builtin")) scenes.push_back(builtin_scene());
        if (o.assets)
            for (auto& s : asset_scenes(default_assets_dir()))
                if (wanted(s.name)) scenes.push_back(std::move(s));
        run_sweeps(o, scenes, progress, out, sweeps);
        write_summary(o, sweeps, out);
        write_all_scenes_front(o, out);
    }
    if (o.graph_cost) run_graph_cost(o, out);
    if (o.scaling) run_scaling(o, progress);
    if (o.stability) run_stability(o, progress);
    if (o.shadow_fit) {
        const graph::Extent fit_size = o.quick ? graph::Extent{320, 180} : graph::Extent{640, 360};
        run_shadow_fit(o.out_dir, fit_size, out);
        run_light_kinds(o.out_dir, fit_size, out);
    }
    if (o.floor)
        run_floor(o.out_dir, o.quick ? graph::Extent{480, 270} : o.size, o.quick ? 1 : 2,
                  o.quick ? 3 : 8, out);
    out << "bench: done in "
        << Progress::format_duration(std::chrono::duration<double>(Clock::now() - t0).count())
        << "; CSV in " << o.out_dir.string() << "\n";
    if (o.plot) {
        const auto script = facet_root() / "scripts" / "plot_bench.py";
        const char* py =
            std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
        const std::string cmd =
            std::string(py) + " \"" + script.string() + "\" \"" + o.out_dir.string() + "\"";
        if (std::system(cmd.c_str()) != 0)
            err << "bench: the charts were not drawn (" << cmd
                << " failed; needs python3-matplotlib)\n";
    }
    return 0;
}

}  // namespace facet::app::bench
