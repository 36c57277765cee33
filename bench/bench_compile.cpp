// bench_compile: how long the render-graph compiler takes, with and without parsing the JSON.
// Rows, each over --runs repetitions in --rounds interleaved rounds (every pipeline takes its
// share of each round, every other round in reverse order; compile and parse + compile
// alternate), so that all of them see the same machine load:
//   - synthetic pipelines of 250..2000 passes against the REAL pass registry
//     (passes::builtin_registry()): shadow maps, an MSAA forward pass and its resolve, then a
//     chain of Downsample passes (factor 1, or 2 into a declared half-size target), sometimes
//     branching off one of the last few results, Skybox passes drawing onto earlier targets,
//     dead branches (culled) and disabled passes, then Tonemap;
//   - the same sizes against the compiler tests' fake registry (tests/graph/synthetic.h; the
//     figure this bench printed before, kept for comparison);
//   - every shipped pipeline in pipelines/ (real registry; reference.json needs the reference
//     pass types, passes::builtin_registry()).
// Columns: wall-clock median, min, quartiles and max of compile alone and of parse + compile
// (parse_pipeline: JSON text in memory -> PipelineDesc; reading the file is not included), the
// lowest and highest round median, and this thread's CPU time for both (median; what a busy
// machine inflates least).
// Release build:
//   cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C build bench_compile
//   nice build/bin/bench_compile [--runs N] [--rounds R] [--only PASSES] [--csv FILE]
// docs/bench/compile.csv is `nice build/bin/bench_compile --csv docs/bench/compile.csv`.
// The compiler must stay under 2 ms for 1000 passes (real registry, wall median).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/build_paths.h"
#include "graph/compiler.h"
#include "passes/registry.h"
#include "tests/graph/synthetic.h"
#include "tests/graph/test_registry.h"

namespace {

using namespace facet::graph;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// CPU time of this thread: unlike wall time, not inflated when a busy machine preempts us.
double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// Quantile by linear interpolation between order statistics (q = 0.5: the median).
double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const double pos = q * double(v.size() - 1);
    const std::size_t lo = std::size_t(pos);
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
}

struct Spread {
    double median, min, q1, q3, max;
};

Spread spread_of(const std::vector<double>& v) {
    return {quantile(v, 0.5), quantile(v, 0.0), quantile(v, 0.25), quantile(v, 0.75),
            quantile(v, 1.0)};
}

// A synthetic pipeline of `passes` passes made only of real pass types with valid wiring.
std::string real_synthetic_pipeline(int passes, unsigned seed = 1) {
    std::mt19937 rng(seed);
    auto chance = [&](int percent) { return int(rng() % 100) < percent; };
    std::string j;
    j.reserve(std::size_t(passes) * 160);
    j += R"({"pipeline": "synthetic_real", "resources": {)"
         R"("hdr_ms": {"format": "rgba16f", "size": "screen", "samples": 4},)"
         R"("depth_ms": {"format": "depth32f", "size": "screen", "samples": 4})";
    // Half-size targets of the factor-2 Downsample passes (declared, as a file would).
    std::string half;
    for (int i = 3; i < passes - 1; ++i)
        if (i % 7 == 3 && i % 10 != 0)
            half += ",\n\"r" + std::to_string(i) +
                    R"(": {"format": "rgba16f", "size": {"scale": 0.5}})";
    j += half + "},\n\"passes\": [\n";
    j +=
        R"({"name": "shadow", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "shadow_map[]", "view": "shadow_view[]"}, "params": {"resolution": 1024}},)"
        "\n";
    j +=
        R"({"name": "forward", "type": "PBRForward", "inputs": {"shadow_maps": "shadow_map[]", "shadow_views": "shadow_view[]"}, "outputs": {"color": "hdr_ms", "depth": "depth_ms"}},)"
        "\n";
    j +=
        R"({"name": "resolve", "type": "MSAAResolve", "inputs": {"src": "hdr_ms", "depth_src": "depth_ms"}, "outputs": {"dst": "r2", "depth_dst": "d2"}})";
    std::vector<std::string> recent = {"r2"};
    const int body = passes - 4;  // shadow, forward, resolve ... tonemap
    for (int i = 3; i < 3 + body; ++i) {
        const std::string name = std::string("p").append(std::to_string(i));
        j += ",\n";
        // Real post-processing types take one input, so what stays alive is the chain that ends
        // in Tonemap: mostly the latest result, sometimes one of the 6 before it (the results
        // skipped are a dead branch the compiler culls, as are the unread results below).
        const auto pick = [&]() {
            if (chance(85)) return recent.back();
            return recent[recent.size() - 1 - rng() % std::min<std::size_t>(recent.size(), 6)];
        };
        if (i % 10 == 0) {  // draws onto the latest full-size target (a new version of it)
            std::string dst = recent.back();
            for (std::size_t k = recent.size(); k-- > 0;)
                if (half.find("\"" + recent[k] + "\"") == std::string::npos) {
                    dst = recent[k];
                    break;
                }
            j +=
                R"({"name": ")" + name +
                R"(", "type": "Skybox", "params": {"background": "color"}, "outputs": {"color": ")" +
                dst + R"(", "depth": "d2"}})";
            continue;
        }
        const std::string out = std::string("r").append(std::to_string(i));
        const bool halve = i % 7 == 3;  // i % 10 == 0 is a Skybox (above)
        j += R"({"name": ")" + name + R"(", "type": "Downsample")";
        if (i % 50 == 7) j += R"(, "enabled": false)";
        j += R"(, "inputs": {"src": ")" + pick() + R"("}, "outputs": {"dst": ")" + out +
             R"("}, "params": {"factor": )" + (halve ? "2" : "1") + "}}";
        // Some results are never read again: dead branches the compiler culls.
        if (i % 50 != 7 && !chance(8)) recent.push_back(out);
    }
    j += ",\n"
         R"({"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": ")" +
         recent.back() +
         R"("}, "outputs": {"ldr": "ldr"}, "params": {"operator": "reinhard"}}],)"
         "\n\"output\": \"ldr\"}\n";
    return j;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// One pipeline being timed: its text, registry and every sample.
struct Case {
    std::string pipeline, registry_name, json;
    const PassRegistry* registry = nullptr;
    std::optional<PipelineDesc> desc;
    std::vector<double> compile_ms, parse_compile_ms, cpu_ms, parse_compile_cpu_ms;
    std::vector<double> compile_round, parse_compile_round;  // the median of each round
    std::size_t instances = 0, resources = 0, culled = 0;
};

// `reps` compiles and `reps` parse + compiles of one case, interleaved (one round's share).
bool time_round(Case& c, const CompileOptions& options, int reps) {
    std::vector<double> comp, both;
    CompileResult result;
    for (int r = 0; r < reps; ++r) {
        {
            const double c0 = thread_cpu_ms();
            const auto t0 = Clock::now();
            CompileResult current = compile(*c.desc, *c.registry, options);
            comp.push_back(ms_since(t0));
            c.cpu_ms.push_back(thread_cpu_ms() - c0);
            result = std::move(current);  // the previous plan is freed outside the timing
        }
        {
            std::vector<Diagnostic> d;
            const double c0 = thread_cpu_ms();
            const auto t0 = Clock::now();
            std::optional<PipelineDesc> parsed = parse_pipeline(c.json, c.pipeline, d);
            CompileResult current = compile(*parsed, *c.registry, options);
            both.push_back(ms_since(t0));
            c.parse_compile_cpu_ms.push_back(thread_cpu_ms() - c0);
            result = std::move(current);
        }
    }
    if (!result.ok()) {
        std::fprintf(stderr, "%s: %s", c.pipeline.c_str(), format_all(result.diagnostics).c_str());
        return false;
    }
    const auto& g = *result.graph;
    c.instances = g.passes.size() + g.culled.size();
    c.resources = g.resources.size();
    c.culled = g.culled.size();
    c.compile_ms.insert(c.compile_ms.end(), comp.begin(), comp.end());
    c.parse_compile_ms.insert(c.parse_compile_ms.end(), both.begin(), both.end());
    c.compile_round.push_back(quantile(comp, 0.5));
    c.parse_compile_round.push_back(quantile(both, 0.5));
    return true;
}

double min_of(const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
}
double max_of(const std::vector<double>& v) {
    return *std::max_element(v.begin(), v.end());
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 100, rounds = 5, only = 0;
    std::string csv_path;
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], "--runs") == 0) runs = std::max(1, std::atoi(argv[i + 1]));
        if (std::strcmp(argv[i], "--rounds") == 0) rounds = std::max(1, std::atoi(argv[i + 1]));
        if (std::strcmp(argv[i], "--only") == 0)
            only = std::atoi(argv[i + 1]);  // one size (profiling)
        if (std::strcmp(argv[i], "--csv") == 0) csv_path = argv[i + 1];
    }
    const int per_round = std::max(1, runs / rounds);
    const PassRegistry fake = test::make_test_registry();
    const PassRegistry& real = facet::passes::builtin_registry();
    CompileOptions options;
    options.screen = {1920, 1080};
    options.with_set("shadow_lights", 4)
        .with_set("transmissive_scene", 0)
        .with_set("sheen_scene", 0);

    std::vector<Case> cases;
    const auto add = [&](std::string name, std::string reg_name, std::string json,
                         const PassRegistry& registry) {
        Case c;
        c.pipeline = std::move(name);
        c.registry_name = std::move(reg_name);
        c.json = std::move(json);
        c.registry = &registry;
        cases.push_back(std::move(c));
    };
    for (const int n : {250, 500, 1000, 2000})
        if (!only || n == only)
            add("synthetic_" + std::to_string(n), "builtin", real_synthetic_pipeline(n), real);
    for (const int n : {250, 500, 1000, 2000})
        if (!only || n == only)
            add("synthetic_fake_" + std::to_string(n), "test", test::synthetic_pipeline(n), fake);
    if (!only) {
        const std::string dir = std::string(FACET_SOURCE_ROOT) + "/pipelines/";
        for (const char* file :
             {"forward.json", "forward_nomsaa.json", "forward_noshadow.json", "forward_ibl.json",
              "unlit_shadows.json", "debug.json", "reference.json"}) {
            const bool ref = std::strcmp(file, "reference.json") == 0;
            std::string json = read_text(dir + file);
            if (json.empty()) {
                std::fprintf(stderr, "bench_compile: cannot read %s%s\n", dir.c_str(), file);
                return 1;
            }
            add(file, ref ? "reference" : "builtin", std::move(json),
                ref ? facet::passes::builtin_registry() : real);
        }
    }
    for (Case& c : cases) {
        std::vector<Diagnostic> diags;
        c.desc = parse_pipeline(c.json, c.pipeline, diags);
        if (!c.desc) {
            std::fprintf(stderr, "%s", format_all(diags).c_str());
            return 1;
        }
    }

    double load_start[1] = {0}, load_end[1] = {0};
    getloadavg(load_start, 1);
    // Rounds, every other one in reverse order, so that every pipeline sees the same load.
    for (int round = 0; round < rounds; ++round)
        for (std::size_t k = 0; k < cases.size(); ++k) {
            Case& c = cases[round % 2 ? cases.size() - 1 - k : k];
            if (!time_round(c, options, per_round)) return 1;
        }
    getloadavg(load_end, 1);

    std::printf("load average %.2f at the start, %.2f at the end; %d rounds of %d runs; ms, wall "
                "clock unless cpu; round: lowest-highest round median\n",
                load_start[0], load_end[0], rounds, per_round);
    std::printf("%-22s %-9s %6s %6s %6s %9s %15s %8s %9s %15s %8s\n", "pipeline", "registry",
                "passes", "inst", "res", "compile", "round", "cpu", "parse+c", "round", "cpu");
    bool over_budget = false;
    for (const Case& c : cases) {
        const Spread comp = spread_of(c.compile_ms), both = spread_of(c.parse_compile_ms);
        std::printf("%-22s %-9s %6zu %6zu %6zu %9.3f %7.3f-%-7.3f %8.3f %9.3f %7.3f-%-7.3f %8.3f\n",
                    c.pipeline.c_str(), c.registry_name.c_str(), c.desc->passes.size(), c.instances,
                    c.resources, comp.median, min_of(c.compile_round), max_of(c.compile_round),
                    quantile(c.cpu_ms, 0.5), both.median, min_of(c.parse_compile_round),
                    max_of(c.parse_compile_round), quantile(c.parse_compile_cpu_ms, 0.5));
        if (c.registry_name == "builtin" && c.desc->passes.size() == 1000 && comp.median >= 2.0)
            over_budget = true;
    }
    if (!csv_path.empty()) {
        std::ofstream csv(csv_path);
        csv << "pipeline,registry,passes,instances,resources,culled,rounds,runs,load_avg_start,"
               "load_avg_end,compile_ms_median,compile_ms_min,compile_ms_q1,compile_ms_q3,"
               "compile_ms_max,compile_round_min_ms,compile_round_max_ms,compile_cpu_ms_median,"
               "parse_compile_ms_median,parse_compile_ms_min,parse_compile_ms_q1,"
               "parse_compile_ms_q3,parse_compile_ms_max,parse_compile_round_min_ms,"
               "parse_compile_round_max_ms,parse_compile_cpu_ms_median\n";
        char buf[768];
        for (const Case& c : cases) {
            const Spread a = spread_of(c.compile_ms), b = spread_of(c.parse_compile_ms);
            std::snprintf(buf, sizeof buf,
                          "%s,%s,%zu,%zu,%zu,%zu,%d,%zu,%.2f,%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,"
                          "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n",
                          c.pipeline.c_str(), c.registry_name.c_str(), c.desc->passes.size(),
                          c.instances, c.resources, c.culled, rounds, c.compile_ms.size(),
                          load_start[0], load_end[0], a.median, a.min, a.q1, a.q3, a.max,
                          min_of(c.compile_round), max_of(c.compile_round), quantile(c.cpu_ms, 0.5),
                          b.median, b.min, b.q1, b.q3, b.max, min_of(c.parse_compile_round),
                          max_of(c.parse_compile_round), quantile(c.parse_compile_cpu_ms, 0.5));
            csv << buf;
        }
        if (!csv) {
            std::fprintf(stderr, "bench_compile: cannot write %s\n", csv_path.c_str());
            return 1;
        }
        std::printf("wrote %s\n", csv_path.c_str());
    }
    std::printf("%s\n",
                !over_budget
                    ? "1000 passes (real registry): under the 2 ms budget (wall median)"
                    : "1000 passes (real registry): OVER the 2 ms budget (wall median; on a busy "
                      "machine compare cpu, or run under `chrt -f 10` so other processes do not "
                      "preempt it)");
    return 0;
}
