// facet bench's IBL part (quick): one HDR's precompute, cold then from the disk cache, and the
// prefilter convergence series on it and on the sky, as CSV files.
#include <sstream>

#include <doctest/doctest.h>

#include "bench/lib/bench.h"
#include "tests/app/app_test_support.h"

using namespace facet;

namespace {
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& p) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(test::read_text(p));
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream ls(line);
        while (std::getline(ls, cell, ','))
            cells.push_back(cell);
        rows.push_back(cells);
    }
    return rows;
}
}  // namespace

TEST_CASE("bench IBL (quick): cold precompute, a much cheaper cache hit, a converging prefilter") {
    test::GlErrorGuard guard;
    if (test::asset_or_skip("hdri/venice_sunset_1k.hdr").empty()) return;
    app::bench::BenchOptions o;
    o.quick = true;
    o.plot = false;
    o.out_dir = test::temp_dir("bench-ibl");
    std::ostringstream out;
    app::bench::run_ibl(o, out);
    INFO(out.str());

    const auto pre = read_csv(o.out_dir / "ibl_precompute.csv");
    REQUIRE(pre.size() == 3);  // header, one cold and one cached run of the first HDR
    CHECK(pre[0] == std::vector<std::string>{"hdr", "mode", "repeat", "environment_ms",
                                             "irradiance_ms", "prefilter_ms", "brdf_lut_ms",
                                             "total_ms"});
    CHECK(pre[1][1] == "cold");
    CHECK(pre[2][1] == "cache");
    const double cold = std::stod(pre[1][7]), cached = std::stod(pre[2][7]);
    CHECK(cold > 0.0);
    CHECK(cached * 5.0 < cold);
    CHECK(out.str().find("ms from the disk cache") != std::string::npos);

    const auto conv = read_csv(o.out_dir / "ibl_prefilter.csv");
    REQUIRE(conv.size() == 1 + 2 * 7);  // N = 16 … 1024 on the HDR and on the sky
    for (int series = 0; series < 2; ++series) {
        const auto& first = conv[std::size_t(1 + series * 7)];
        const auto& last = conv[std::size_t(7 + series * 7)];
        CHECK(first[0] == "16");
        CHECK(last[0] == "1024");
        CHECK(std::stod(last[1]) < std::stod(first[1]) / 4.0);  // RMS error falls with N
    }
    CHECK(conv[8][4] == "sky");
}
