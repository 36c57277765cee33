// core/metrics and the bench's Pareto front on hand-made inputs with known answers.
#include <cmath>
#include <sstream>

#include <doctest/doctest.h>

#include "bench/lib/bench.h"
#include "bench/lib/bench_front.h"
#include "core/metrics/image_metrics.h"
#include "tests/app/app_test_support.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {
Image flat(int w, int h, int channels, float v) {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = channels;
    img.is_float = true;
    img.f32.assign(std::size_t(w * h * channels), v);
    return img;
}
}  // namespace

TEST_CASE("metrics: RMSE, PSNR and the non-finite pixels left out") {
    Image a = flat(4, 2, 4, 0.5f), b = flat(4, 2, 4, 0.5f);
    CHECK(metrics::rmse_rgb(a, b).rmse == 0.0);
    CHECK(std::isinf(metrics::psnr_display(a, b)));
    // One pixel off by 0.3 in R only: mean square = 0.09 / (8 pixels × 3 channels).
    b.f32[0] = 0.8f;
    const auto r = metrics::rmse_rgb(a, b);
    // The metrics run in double on float pixels: 0.8f − 0.5f is 0.3 to 4e-8, so 1e-6 relative
    // (was epsilon(1e-5), ~1e-5 absolute on 0.06: 1.6e-4 relative). Pure double math: 1e-12.
    CHECK_REL(r.rmse, std::sqrt(0.09 / 24.0), 1e-6);
    CHECK_REL(r.max_abs, 0.3, 1e-6);
    CHECK_REL(metrics::psnr_db(0.1), 20.0, 1e-12);
    CHECK_REL(metrics::psnr_db(0.01, 10.0), 60.0, 1e-12);
    // Alpha is not compared; a NaN pixel is counted and left out.
    b.f32[3] = 123.0f;
    b.f32[4] = std::nanf("");
    const auto r2 = metrics::rmse_rgb(a, b);
    CHECK(r2.nonfinite == 1);
    CHECK(r2.pixels == 7);
    CHECK_REL(r2.rmse, std::sqrt(0.09 / 21.0), 1e-6);
    CHECK_THROWS_AS(metrics::rmse_rgb(a, flat(2, 2, 4, 0.0f)), std::invalid_argument);
    // Clamping: a highlight of 200 against 20 counts as 16 against 16 (max_abs stays raw).
    Image hi = flat(1, 1, 4, 20.0f), lo = flat(1, 1, 4, 200.0f);
    const auto c = metrics::rmse_rgb(hi, lo, 16.0f);
    CHECK(c.rmse == 0.0);
    CHECK_REL(c.max_abs, 180.0, 1e-12);
    CHECK_REL(metrics::rmse_rgb(hi, lo).rmse, 180.0, 1e-12);
    // Clamped to [0, 1] (the bench's main RMSE): both saturate, a 0.5 against 0.2 counts fully.
    CHECK(metrics::rmse_rgb(hi, lo, 1.0f).rmse == 0.0);
    CHECK_REL(metrics::rmse_rgb(flat(1, 1, 3, 0.5f), flat(1, 1, 3, 0.2f), 1.0f).rmse, 0.3, 1e-6);
}

TEST_CASE("metrics: relative RMSE weighs an error by the reference's radiance") {
    // (a - b)² / (b² + 0.01): 10 % off a bright pixel and 10 % off a dark one weigh nearly alike,
    // where the plain RMSE sees only the bright one.
    const Image ref_bright = flat(1, 1, 3, 10.0f), ref_dark = flat(1, 1, 3, 0.1f);
    const double bright = metrics::rel_rmse_rgb(flat(1, 1, 3, 11.0f), ref_bright);
    const double dark = metrics::rel_rmse_rgb(flat(1, 1, 3, 0.11f), ref_dark);
    // 11, 10 are exact floats: double rounding only. 0.11f − 0.1f is 0.01 to 2e-7 relative.
    // (Both were epsilon(1e-5): ~1e-5 absolute on values of 0.1, i.e. 1e-4 relative.)
    CHECK_REL(bright, 1.0 / std::sqrt(100.01), 1e-12);
    CHECK_REL(dark, 0.01 / std::sqrt(0.02), 1e-6);
    CHECK(metrics::rel_rmse_rgb(ref_dark, ref_dark) == 0.0);
    // A non-finite pixel is left out, not propagated.
    Image a = flat(2, 1, 3, 1.0f), b = flat(2, 1, 3, 1.0f);
    a.f32[0] = std::nanf("");
    CHECK(metrics::rel_rmse_rgb(a, b) == 0.0);
    CHECK_THROWS_AS(metrics::rel_rmse_rgb(a, flat(1, 1, 3, 0.0f)), std::invalid_argument);
}

TEST_CASE("metrics: shadow-mask mismatch counts pixels whose class differs for any light") {
    std::vector<Image> a = {flat(10, 10, 1, 1.0f), flat(10, 10, 1, 0.0f)};
    std::vector<Image> b = a;
    CHECK(metrics::shadow_mismatch(a, b).differing == 0);
    b[0].f32[3] = 0.49f;  // lit → shadowed for light 0
    b[1].f32[3] = 0.51f;  // and for light 1 at the same pixel: still one pixel
    b[1].f32[7] = 0.5f;   // 0.5 counts as lit
    b[0].f32[9] = 0.6f;   // still lit: no change of class
    const auto m = metrics::shadow_mismatch(a, b);
    CHECK(m.differing == 2);
    CHECK(m.pixels == 100);
    CHECK_REL(m.percent, 2.0, 1e-12);
}

TEST_CASE("bench: the Pareto front keeps exactly the non-dominated points") {
    //            0    1    2    3    4    5
    std::vector<double> t = {1.0, 2.0, 3.0, 2.5, 1.0, 4.0};
    std::vector<double> e = {5.0, 3.0, 1.0, 3.5, 6.0, 1.0};
    const auto f = app::bench::pareto_front(t, e);
    // 4 is dominated by 0 (same time, more error); 3 by 1; 5 by 2 (slower, same error).
    CHECK(f == std::vector<bool>{true, true, true, false, false, false});
    // Twins (one configuration measured twice, e.g. MSAA 2x that the driver runs as 4x): 2 and
    // 5 are the same frame, so 5 — slower only by noise — is not pushed off by its twin; 3 and 4
    // are still dominated by other configurations.
    const auto g = app::bench::pareto_front(t, e, {0, 1, 2, 3, 4, 2});
    CHECK(g == std::vector<bool>{true, true, true, false, false, true});
}

TEST_CASE("bench: the scene set's front judges one default on every scene at once") {
    using namespace app::bench;
    const SweepPoint def = default_point(), fast{1024, "hard", 1}, fine{4096, "hard", 4},
                     twin{def.shadow_res, def.filter, 2}, only_a{512, "pcf5", 1};
    // Scene A: the default is on its front. Scene B: `fine` is faster and more accurate than
    // the default. Every mismatch is equal, so on that front only the fastest point survives.
    const std::vector<ScenePoint> a = {{def, 4, 100, 1.0, 1},
                                       {fast, 1, 50, 2.0, 1},
                                       {fine, 4, 150, 0.5, 1},
                                       {twin, 4, 99, 1.0, 1},
                                       {only_a, 1, 10, 9.0, 1}};
    const std::vector<ScenePoint> b = {
        {def, 4, 10, 0.1, 1}, {fast, 1, 5, 0.2, 1}, {fine, 4, 9, 0.09, 1}, {twin, 4, 10.5, 0.1, 1}};
    const auto all = all_scenes_front({a, b});
    REQUIRE(all.size() == 4);  // only_a was not measured in B
    auto get = [&](const SweepPoint& p) {
        for (const auto& x : all)
            if (x.point == p) return x;
        FAIL("missing point " << point_label(p));
        return AllScenesPoint{};
    };
    // Geometric means of ratios of exact inputs: double rounding only.
    CHECK_REL(get(def).rel_frame_ms, 1.0, 1e-12);
    CHECK_REL(get(fine).rel_frame_ms, std::sqrt(1.5 * 0.9), 1e-12);
    CHECK_REL(get(fine).rel_rmse, std::sqrt(0.5 * 0.9), 1e-12);
    CHECK_REL(get(fast).rel_rmse, 2.0, 1e-12);
    // `fine` beats the default in B only; over both it is slower, so the default stays on.
    CHECK(get(def).front_rmse);
    CHECK(get(fine).front_rmse);
    CHECK(get(fast).front_rmse);
    CHECK(get(twin).front_rmse);  // its own twin (2x run as 4x) does not push it off
    CHECK(get(fast).front_mismatch);
    CHECK_FALSE(get(def).front_mismatch);
    // Nothing to judge with one scene, or with a scene that lacks the default.
    CHECK(all_scenes_front({a}).empty());
    CHECK(all_scenes_front({a, {{fast, 1, 5, 0.2, 1}}}).empty());

    const auto dir = test::temp_dir("bench-front");
    const std::string verdict = write_all_scenes(dir, {"a", "b"}, all);
    CHECK(verdict.find("all 2 scenes (a, b, ") == 0);
    CHECK(
        verdict.find(
            "is on the Pareto front (frame time vs RMSE [0,1]); not on the front of frame time vs "
            "shadow mismatch") != std::string::npos);
    const std::string csv = test::read_text(dir / "front_all_scenes.csv");
    CHECK(csv.find("4096,hard,4,4,0,1.1619,0.6708,1.0000,1,0,2\n") != std::string::npos);
    CHECK(test::read_text(dir / "summary_all_scenes.md")
              .find("| 2048 pcf3 4x **(default)** | 1.000× | 1.0000× |") != std::string::npos);
}

TEST_CASE("bench: sweep points and their edits") {
    using namespace app::bench;
    CHECK(full_sweep().size() == 48);
    CHECK(quick_sweep().size() == 4);
    CHECK(quick_sweep()[0] == default_point());
    CHECK(point_sets({1024, "pcf5", 2}) == std::vector<std::string>{"shadow.resolution=1024",
                                                                    "forward.shadow_filter=pcf",
                                                                    "forward.pcf_radius=2"});
    CHECK(point_sets({512, "poisson16", 1}).back() == "forward.poisson_samples=16");
    // The triangle series hits its targets within 10%.
    for (std::size_t target : {10000u, 100000u, 2000000u}) {
        const auto tris = double(triangles_scene(target).triangle_count());
        CHECK_REL(tris, double(target), 0.1);  // as the claim: 10 % relative (unchanged)
    }
    CHECK(lights_scene(8).shadow_light_count() == 8);
    CHECK(lights_scene(0).lights.empty());
}

TEST_CASE("facet bench --help describes every option; --frames below 20 is refused") {
    std::ostringstream out, err;
    CHECK(app::cmd_bench({"--help"}, out, err) == 0);
    const std::string help = out.str();
    CHECK(help.find("usage: facet bench") == 0);
    for (const char* o :
         {"--quick", "--out DIR", "--size WxH", "--frames N", "--warmup N", "--scaling-frames N",
          "--scene NAME", "--asset-quick", "--no-sweep", "--no-scaling", "--no-graph-cost",
          "--no-stability", "--no-assets", "--no-plot", "FACET_BENCH_DUMP"})
        CHECK_MESSAGE(help.find(o) != std::string::npos, o);
    CHECK_THROWS(app::cmd_bench({"--frames", "5"}, out, err));
}
