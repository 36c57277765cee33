// The IBL disk cache: a second precompute with the same environment and params is a cache hit
// (no bake) and bit-identical; FACET_NO_CACHE=1 and `no_cache` force the bake; a different
// param misses; a baked pass reports needs_execute() == false.
#include <doctest/doctest.h>

#include "passes/ibl_cache.h"
#include "passes/ibl_common.h"
#include "tests/passes/ibl_test_support.h"

using namespace facet;

namespace {
test::IblSizes tiny() {
    test::IblSizes s;
    s.env = 16;
    s.irradiance = 4;
    s.prefiltered = 8;
    s.levels = 3;
    s.samples = 16;
    s.lut = 16;
    s.lut_samples = 32;
    return s;
}
// Records of the bake log since `from`: (type, cache hit).
std::vector<std::pair<std::string, bool>> since(std::size_t from) {
    std::vector<std::pair<std::string, bool>> r;
    const auto& log = passes::ibl_bake_log();
    for (std::size_t i = from; i < log.size(); ++i)
        r.emplace_back(log[i].type, log[i].cache_hit);
    return r;
}
}  // namespace

TEST_CASE("IBL cache: the second precompute is a hit and identical; no_cache forces it") {
    test::GlErrorGuard guard;
    const auto dir = test::use_temp_cache("ibl-cache");
    CHECK(passes::ibl_cache_dir() == dir / "facet" / "ibl");

    std::size_t mark = passes::ibl_bake_log().size();
    test::IblChain first("", "sky", tiny());
    first.run();
    auto records = since(mark);
    REQUIRE(records.size() == 4);
    for (const auto& [type, hit] : records) {
        INFO(type);
        CHECK_FALSE(hit);
    }
    CHECK_FALSE(first.prefilter->pass_object().needs_execute(*first.prefilter));
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir / "facet" / "ibl"))
        files += e.path().extension() == ".bin";
    CHECK(files == 4);

    mark = passes::ibl_bake_log().size();
    test::IblChain second("", "sky", tiny());
    second.run();
    records = since(mark);
    REQUIRE(records.size() == 4);
    for (const auto& [type, hit] : records) {
        INFO(type);
        CHECK(hit);
    }
    CHECK(test::read_half_bits(second.env_view) == test::read_half_bits(first.env_view));
    CHECK(test::read_half_bits(second.irradiance_view) ==
          test::read_half_bits(first.irradiance_view));
    CHECK(test::read_half_bits(second.prefiltered_view) ==
          test::read_half_bits(first.prefiltered_view));
    CHECK(test::read_half_bits(second.lut_view) == test::read_half_bits(first.lut_view));
    CHECK(test::PassHarness::tag_of(second.prefiltered_view.texture) ==
          test::PassHarness::tag_of(first.prefiltered_view.texture));
    CHECK_FALSE(test::PassHarness::tag_of(first.prefiltered_view.texture).empty());

    // A different environment param misses for the environment and everything built on it.
    mark = passes::ibl_bake_log().size();
    test::IblChain other("", "uniform", tiny());
    other.run();
    records = since(mark);
    REQUIRE(records.size() == 4);
    CHECK_FALSE(records[0].second);  // EnvironmentCubemap
    CHECK_FALSE(records[1].second);  // DiffuseIrradiance
    CHECK_FALSE(records[2].second);  // SpecularPrefilter
    CHECK(records[3].second);        // BRDFLut does not depend on the environment

    // The env switch and the param both force the bake.
    setenv("FACET_NO_CACHE", "1", 1);
    mark = passes::ibl_bake_log().size();
    test::IblChain forced_env("", "sky", tiny());
    forced_env.run();
    for (const auto& [type, hit] : since(mark)) {
        INFO(type);
        CHECK_FALSE(hit);
    }
    unsetenv("FACET_NO_CACHE");
    mark = passes::ibl_bake_log().size();
    test::IblChain forced_param("", "sky", tiny(), /*no_cache=*/true);
    forced_param.run();
    for (const auto& [type, hit] : since(mark)) {
        INFO(type);
        CHECK_FALSE(hit);
    }
    CHECK(test::read_half_bits(forced_param.prefiltered_view) ==
          test::read_half_bits(first.prefiltered_view));
}
