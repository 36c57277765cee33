// facet bench, image-based lighting: the one-time precompute of pipelines/forward_ibl.json
// (EnvironmentCubemap, DiffuseIrradiance, SpecularPrefilter, BRDFLut at their default params)
// for each 1k HDR under ../shared/assets/hdri, cold (no cache) and as a disk-cache hit, and the
// SpecularPrefilter convergence series (N samples against a 4096-sample reference). Writes
// ibl_precompute.csv and ibl_prefilter.csv (scripts/plot_ibl.py charts the second).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

#include "app/environment_setup.h"
#include "app/host.h"
#include "app/paths.h"
#include "bench/lib/bench.h"
#include "core/log.h"
#include "passes/ibl_bake.h"
#include "passes/ibl_common.h"

namespace facet::app::bench {
namespace {

double median_of(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One precompute: a Host on forward_ibl.json with this environment renders one small frame;
// the IBL producers log what they did (ms per product, cache hit or not).
std::vector<passes::IblBakeRecord> precompute(const std::string& env, bool no_cache,
                                              const std::vector<std::string>& sets,
                                              std::unique_ptr<Host>* keep = nullptr) {
    HostConfig config;
    config.pipeline.path = default_ibl_pipeline_path().string();
    config.pipeline.env = env;
    config.pipeline.no_cache = no_cache;
    config.pipeline.sets = sets;
    config.screen = {64, 64};
    auto host = std::make_unique<Host>(config);
    const std::size_t first = passes::ibl_bake_log().size();
    host->start_gpu();
    host->render_frame();
    const auto& log = passes::ibl_bake_log();
    std::vector<passes::IblBakeRecord> records(log.begin() + std::ptrdiff_t(first), log.end());
    if (keep) *keep = std::move(host);
    return records;
}

// Points the disk cache at a folder of its own for the run (the user's stays untouched).
class ScopedCache {
public:
    explicit ScopedCache(const std::filesystem::path& dir) {
        if (const char* v = std::getenv("XDG_CACHE_HOME")) saved_ = v;
        had_ = std::getenv("XDG_CACHE_HOME") != nullptr;
        std::filesystem::create_directories(dir);
        setenv("XDG_CACHE_HOME", dir.c_str(), 1);
    }
    ~ScopedCache() {
        if (had_)
            setenv("XDG_CACHE_HOME", saved_.c_str(), 1);
        else
            unsetenv("XDG_CACHE_HOME");
    }

private:
    std::string saved_;
    bool had_ = false;
};

const char* kProducts[] = {"EnvironmentCubemap", "DiffuseIrradiance", "SpecularPrefilter",
                           "BRDFLut"};

}  // namespace

void run_ibl(const BenchOptions& o, std::ostream& out) {
    std::filesystem::create_directories(o.out_dir);
    const auto hdri = default_assets_dir() / "hdri";
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(hdri, ec))
        if (e.path().extension() == ".hdr") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (o.quick && files.size() > 1) files.resize(1);
    const int repeats = o.quick ? 1 : 3;
    const log::Level level = log::level();
    log::set_level(log::Level::Warn);  // the per-bake info lines would drown the progress
    ScopedCache cache(std::filesystem::temp_directory_path() / "facet-bench-ibl-cache");

    // ---- one-time precompute, cold and from the cache ----
    std::ofstream csv(o.out_dir / "ibl_precompute.csv");
    csv << "hdr,mode,repeat,environment_ms,irradiance_ms,prefilter_ms,brdf_lut_ms,total_ms\n";
    std::vector<std::string> envs;
    for (const auto& f : files)
        envs.push_back(f.string());
    if (envs.empty()) envs.push_back("sky");  // no assets: the procedural sky still says something
    for (const auto& env : envs) {
        const std::string name =
            env == "sky" ? "sky" : std::filesystem::path(env).filename().string();
        std::map<std::string, std::vector<double>> totals;
        for (const bool cold : {true, false}) {
            for (int r = 0; r < repeats; ++r) {
                const auto records = precompute(env, cold, {});
                std::map<std::string, double> ms;
                double total = 0.0;
                for (const auto& rec : records) {
                    ms[rec.type] += rec.ms;
                    total += rec.ms;
                }
                csv << name << "," << (cold ? "cold" : "cache") << "," << r;
                for (const char* p : kProducts)
                    csv << "," << ms[p];
                csv << "," << total << "\n";
                totals[cold ? "cold" : "cache"].push_back(total);
                if (cold)
                    out << log::format("bench: IBL {} cold: environment {} ms, irradiance {} ms, "
                                       "prefilter {} ms, BRDF LUT {} ms = {} ms\n",
                                       name, std::lround(ms["EnvironmentCubemap"]),
                                       std::lround(ms["DiffuseIrradiance"]),
                                       std::lround(ms["SpecularPrefilter"]),
                                       std::lround(ms["BRDFLut"]), std::lround(total));
            }
        }
        out << log::format("bench: IBL precompute {}: {} ms cold, {} ms from the disk cache "
                           "(median of {})\n",
                           name, std::lround(median_of(totals["cold"])),
                           std::round(median_of(totals["cache"]) * 10.0) / 10.0, repeats);
    }

    // ---- SpecularPrefilter convergence: N samples against 4096 ----
    // On the first HDR and on the procedural sky, whose small bright sun is the harder case
    // (the default N is chosen for it).
    std::ofstream pcsv(o.out_dir / "ibl_prefilter.csv");
    pcsv << "samples,rms_relative,max_level_error,bake_ms,environment,size,levels,reference\n";
    std::vector<std::string> series_envs = {envs.front()};
    if (envs.front() != "sky") series_envs.push_back("sky");
    for (const auto& env : series_envs) {
        std::unique_ptr<Host> host;
        const std::vector<std::string> sets =
            o.quick ? std::vector<std::string>{"environment.size=64"} : std::vector<std::string>{};
        precompute(env, false, sets, &host);
        const int r = host->plan().find_resource("env_cube");
        const graph::TextureView env_view = host->executor().view(r);
        // 128 × 6 levels: the pass's defaults (32: the smallest chain with 6 levels).
        const int size = o.quick ? 32 : 128, levels = 6;
        const std::vector<int> ns = {16, 32, 64, 128, 256, 512, 1024};
        const auto series = passes::specular_convergence(env_view, size, levels, ns, 4096);
        const std::string name =
            env == "sky" ? "sky" : std::filesystem::path(env).filename().string();
        for (const auto& p : series) {
            pcsv << p.samples << "," << p.rms_relative << "," << p.max_level_error << ","
                 << p.bake_ms << "," << name << "," << size << "," << levels << ",4096\n";
            out << log::format("bench: prefilter {} N={}: {}% RMS ({}% worst level), {} ms\n", name,
                               p.samples, std::round(p.rms_relative * 1000.0) / 10.0,
                               std::round(p.max_level_error * 1000.0) / 10.0,
                               std::lround(p.bake_ms));
        }
        out << log::format("bench: prefilter {}: the smallest N within 1% of the reference (worst "
                           "level) is {}\n",
                           name, passes::pick_samples(series, 0.01));
    }
    pcsv.close();  // complete on disk before the chart script reads it
    csv.close();
    log::set_level(level);
    if (o.plot) {
        const auto script = facet_root() / "scripts" / "plot_ibl.py";
        const char* py =
            std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
        const std::string cmd =
            std::string(py) + " \"" + script.string() + "\" \"" + o.out_dir.string() + "\"";
        if (std::system(cmd.c_str()) != 0)
            out << "bench: the IBL chart was not drawn (" << cmd
                << " failed; needs python3-matplotlib)\n";
    }
}

}  // namespace facet::app::bench
