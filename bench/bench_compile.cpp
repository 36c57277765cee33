// bench_compile: median time to compile synthetic pipelines of 250..2000 passes (parse not
// included; printed separately), so the growth with size is visible: wall time (median and
// best run) and this thread's CPU time (median; what a busy machine does not inflate).
// Release build:
//   cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C build bench_compile
//   build/bin/bench_compile [--runs N]
// The compiler must stay under 2 ms for 1000 passes.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include "graph/compiler.h"
#include "tests/graph/synthetic.h"
#include "tests/graph/test_registry.h"

namespace {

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

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace facet::graph;
    int runs = 101, only = 0;
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], "--runs") == 0) runs = std::max(1, std::atoi(argv[i + 1]));
        if (std::strcmp(argv[i], "--only") == 0)
            only = std::atoi(argv[i + 1]);  // one size (profiling)
    }
    const PassRegistry registry = test::make_test_registry();
    CompileOptions options;
    options.screen = {1920, 1080};
    options.shadow_lights = 4;
    std::printf("%8s %10s %10s %8s %10s %8s %8s %12s %10s\n", "passes", "instances", "resources",
                "culled", "wall_ms", "min_ms", "cpu_ms", "cpu_us/inst", "parse_ms");
    bool ok = true;
    for (const int n : {250, 500, 1000, 2000}) {
        if (only && n != only) continue;
        const std::string json = test::synthetic_pipeline(n);
        std::vector<Diagnostic> diags;
        std::vector<double> parse_ms, compile_ms, cpu_ms;
        std::optional<PipelineDesc> desc;
        for (int r = 0; r < std::max(1, runs / 10); ++r) {
            diags.clear();
            const auto t0 = Clock::now();
            desc = parse_pipeline(json, "synthetic.json", diags);
            parse_ms.push_back(ms_since(t0));
        }
        if (!desc) {
            std::fprintf(stderr, "%s", format_all(diags).c_str());
            return 1;
        }
        CompileResult result;
        double best = 1e30;
        for (int r = 0; r < runs; ++r) {
            const double c0 = thread_cpu_ms();
            const auto t0 = Clock::now();
            CompileResult current = compile(*desc, registry, options);
            const double t = ms_since(t0);
            cpu_ms.push_back(thread_cpu_ms() - c0);
            compile_ms.push_back(t);
            best = std::min(best, t);
            result = std::move(current);  // the previous plan is freed outside the timing
        }
        if (!result.ok()) {
            std::fprintf(stderr, "%s", format_all(result.diagnostics).c_str());
            return 1;
        }
        const auto& g = *result.graph;
        const std::size_t instances = g.passes.size() + g.culled.size();
        const double m = median(compile_ms);
        const double cpu = median(cpu_ms);
        std::printf("%8d %10zu %10zu %8zu %10.3f %8.3f %8.3f %12.3f %10.3f\n", n, instances,
                    g.resources.size(), g.culled.size(), m, best, cpu,
                    1000.0 * cpu / double(instances), median(parse_ms));
        if (n == 1000 && m >= 2.0) ok = false;
    }
    std::printf(
        "%s\n",
        ok ? "1000 passes: under the 2 ms budget (wall median)"
           : "1000 passes: OVER the 2 ms budget (wall median; on a busy machine compare cpu_ms, "
             "or run under `chrt -f 10` so other processes do not preempt it)");
    return 0;
}
