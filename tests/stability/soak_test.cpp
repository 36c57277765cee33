// Soak: many frames, and many hot reloads (half of them into a broken pipeline), through the
// app library's Host. After a warm-up, live GL objects (counted by GL itself, see gl_census.h)
// must not change at all and resident memory must stay flat.
//
// CI runs short versions; scripts/soak.sh runs the long ones (FACET_SOAK_FRAMES=5000,
// FACET_SOAK_RELOADS=200) and records the figures printed here (FACET_SOAK_LOG=FILE.csv also
// writes every sample).
#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/host.h"
#include "tests/app/app_test_support.h"
#include "tests/stability/gl_census.h"

using namespace facet;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif
#else
constexpr bool kAsan = false;
#endif

int env_int(const char* name, int fallback) {
    const char* v = std::getenv(name);
    return v && *v ? std::atoi(v) : fallback;
}

double rss_mib() {
    std::ifstream statm("/proc/self/statm");
    long pages_total = 0, pages_resident = 0;
    statm >> pages_total >> pages_resident;
    return double(pages_resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct Sample {
    int step = 0;
    double rss = 0;
    test::GlCensus gl;
};

class SampleLog {
public:
    explicit SampleLog(const std::string& what) {
        if (const char* path = std::getenv("FACET_SOAK_LOG")) {
            file_.open(path, std::ios::app);
            if (file_)
                file_ << "# " << what
                      << "\nstep,rss_mib,gl_total,textures,framebuffers,buffers,programs,queries\n";
        }
    }
    void add(const Sample& s) {
        samples.push_back(s);
        if (file_)
            file_ << s.step << "," << s.rss << "," << s.gl.total() << "," << s.gl.textures << ","
                  << s.gl.framebuffers << "," << s.gl.buffers << "," << s.gl.programs << ","
                  << s.gl.queries << "\n";
    }
    std::vector<Sample> samples;

private:
    std::ofstream file_;
};

// Resident memory may wobble (allocator caches, the driver's JIT) but not climb: the growth from
// the end of the warm-up to the last sample stays under `budget_mib` (peaks: 4x). Under ASan the
// quarantine keeps freed memory resident, so only GL objects are checked there.
void check_flat(const std::vector<Sample>& samples, std::size_t warm, double budget_mib,
                const std::string& what) {  // a string: doctest prints a const char* as a pointer
    REQUIRE(samples.size() > warm);
    const Sample& base = samples[warm];
    double peak = base.rss;
    for (std::size_t i = warm; i < samples.size(); ++i) {
        INFO(what << ": step " << samples[i].step << " vs warm-up step " << base.step);
        CHECK_MESSAGE(samples[i].gl == base.gl, "GL objects changed: " << samples[i].gl.text()
                                                                       << " (was " << base.gl.text()
                                                                       << ")");
        peak = std::max(peak, samples[i].rss);
    }
    const Sample& last = samples.back();
    MESSAGE(what << ": " << last.step << " steps; RSS " << samples.front().rss << " MiB at start, "
                 << base.rss << " MiB after warm-up, " << last.rss << " MiB at the end (peak "
                 << peak << "); GL objects " << base.gl.total() << " -> " << last.gl.total() << " ("
                 << last.gl.text() << ")");
    // A leak grows steadily, so the end must stay within the budget of the warm-up; transient
    // peaks (allocator and llvmpipe thread-pool churn on a loaded machine) get four times that.
    if (!kAsan) {
        CHECK_MESSAGE(last.rss - base.rss < budget_mib,
                      what << ": RSS grew " << last.rss - base.rss << " MiB");
        CHECK_MESSAGE(peak - base.rss < 4 * budget_mib,
                      what << ": RSS peaked " << peak - base.rss << " MiB above warm-up");
    }
}

app::HostConfig soak_config(const std::filesystem::path& pipeline) {
    app::HostConfig c;
    c.pipeline.path = pipeline.string();
    c.pipeline.sets = {"shadow.resolution=256"};  // the leak hunt does not need big shadow maps
    c.screen = {96, 64};
    return c;
}

}  // namespace

TEST_CASE("soak: frames keep GL objects and resident memory flat") {
    test::GlErrorGuard guard;
    const int frames = std::max(40, env_int("FACET_SOAK_FRAMES", kAsan ? 60 : 300));
    const int every = std::max(1, frames / 20);
    app::Host host(soak_config(test::source_root() / "pipelines" / "forward.json"));
    host.start_gpu();

    SampleLog log("soak: frames");
    const auto t0 = std::chrono::steady_clock::now();
    for (int f = 1; f <= frames; ++f) {
        host.render_frame();
        if (f % every == 0 || f == 1) log.add({f, rss_mib(), test::gl_census()});
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    MESSAGE("soak: " << frames << " frames in " << seconds << " s");
    CHECK(host.frames_rendered() == std::uint64_t(frames));
    // Warm-up: the first half (timer query pools, the driver's shader cache, allocator arenas of
    // llvmpipe's threads: a clean-clone CI run saw RSS still settling at frame 60, +7 MiB by 300,
    // while 5000-frame runs level off by ~1000, docs/hardening.md). A leak still shows in the
    // second half.
    // Budget: 4 MiB for the long runs (scripts/soak.sh, 5000 frames: flat within it after
    // ~1000). A short CI run is still settling in its second half — clean-clone runs saw +4.3 MiB
    // between frames 150 and 300 with the GL census flat — so it gets 8 MiB; GL objects must
    // not change at all in either.
    check_flat(log.samples, log.samples.size() / 2, frames >= 1000 ? 4.0 : 8.0, "frames");
}

TEST_CASE("soak: hot reload, half into a broken pipeline, keeps rendering and stays flat") {
    test::GlErrorGuard guard;
    const int reloads = std::max(20, env_int("FACET_SOAK_RELOADS", kAsan ? 40 : 200));
    const auto dir = test::temp_dir("stability-reload");
    const auto file = dir / "pipeline.json";
    const std::string msaa = test::read_text(test::source_root() / "pipelines" / "forward.json");
    const std::string no_msaa =
        test::read_text(test::source_root() / "pipelines" / "forward_nomsaa.json");
    auto unknown_type = nlohmann::json::parse(msaa);
    unknown_type["passes"][1]["type"] = "PBRForwardd";
    auto missing_input = nlohmann::json::parse(no_msaa);
    missing_input["passes"][2]["inputs"]["hdr"] = "nothing_writes_this";
    auto bad_param = nlohmann::json::parse(msaa);
    bad_param["passes"][3]["params"]["exposure"] = "very";
    // Good files alternate between two plans with different resources, so each good reload
    // really changes what the executor holds (MSAA targets come and go).
    const std::vector<std::string> good = {no_msaa, msaa};
    const std::vector<std::string> broken = {"{\"pipeline\": \"x\", \"passes\": [ oops ]}",
                                             unknown_type.dump(), missing_input.dump(),
                                             bad_param.dump(), ""};

    test::write_text(file, msaa);
    app::Host host(soak_config(file));
    host.start_gpu();
    host.render_frame();

    SampleLog log("soak: reloads");
    int good_ok = 0, broken_refused = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 1; r <= reloads; ++r) {
        const bool is_good = r % 2 == 0;
        test::write_text(file, is_good ? good[std::size_t(r / 2) % good.size()]
                                       : broken[std::size_t(r / 2) % broken.size()]);
        const bool ok = host.reload();
        if (is_good) {
            good_ok += ok ? 1 : 0;
            CHECK_MESSAGE(ok, "reload " << r << ": " << app::error_lines(host.errors()).size()
                                        << " errors");
            CHECK(host.errors().empty());
        } else {
            broken_refused += ok ? 0 : 1;
            CHECK_MESSAGE(!ok, "reload " << r << " accepted a broken pipeline");
            CHECK_FALSE(host.errors().empty());
        }
        host.render_frame();  // keeps rendering: the new plan, or the last good one
        // Sample after each good reload, when the plan is the 'msaa' one again (same resources).
        if (is_good && (r / 2) % good.size() == 1) log.add({r, rss_mib(), test::gl_census()});
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    MESSAGE("soak: " << reloads << " reloads (" << good_ok << " good, " << broken_refused
                     << " broken refused) in " << seconds << " s");
    CHECK(good_ok == reloads / 2);
    CHECK(broken_refused == reloads - reloads / 2);
    CHECK(host.reload_count() == std::uint64_t(good_ok));
    const Image img = host.output_image();
    CHECK(img.width == 96);
    CHECK(test::mean_luminance(img) > 5.0);  // still a real picture, not black
    check_flat(log.samples, std::min<std::size_t>(2, log.samples.size() - 1), 4.0, "reloads");
}
