// SpecularPrefilter convergence: N-sample prefiltering against a 4096-sample reference on the
// procedural sky (its sun is the hard case) for N = 16 … 1024. Prints the series (also what
// `facet bench` can chart through passes::specular_convergence) and checks that the declared
// default N is what passes::pick_samples takes from it at 1 % tolerance — or better.
#include <cstdio>

#include <doctest/doctest.h>

#include "passes/ibl_bake.h"
#include "passes/registry.h"
#include "tests/passes/ibl_test_support.h"

using namespace facet;

TEST_CASE("IBL prefilter: the error falls with N and the default N is within 1 %") {
    test::GlErrorGuard guard;
    test::use_temp_cache("ibl-prefilter");
    test::IblSizes sizes;
    sizes.env = 64;
    test::IblChain chain("", "sky", sizes);
    chain.env->run(chain.frame);

    const std::vector<int> ns = {16, 32, 64, 128, 256, 512, 1024};
    // 32² .. 4²: the levels of a chain (a 1² level's six texels would measure noise, not N).
    const auto series = passes::specular_convergence(chain.env_view, 32, 4, ns, 4096);
    REQUIRE(series.size() == ns.size());
    std::printf("prefilter convergence (env 64, target 32, 4 levels; vs 4096 samples)\n");
    std::printf("  %6s %12s %14s %10s\n", "N", "rms rel %", "worst level %", "bake ms");
    for (const auto& p : series)
        std::printf("  %6d %12.4f %14.4f %10.1f\n", p.samples, p.rms_relative * 100.0,
                    p.max_level_error * 100.0, p.bake_ms);
    CHECK(series.back().max_level_error < series.front().max_level_error);
    CHECK(series.back().max_level_error < 0.01);
    for (std::size_t i = 1; i < series.size(); ++i)
        CHECK(series[i].rms_relative < series[i - 1].rms_relative * 1.1);

    const int picked = passes::pick_samples(series, 0.01);
    const auto* type = passes::builtin_registry().find("SpecularPrefilter");
    REQUIRE(type);
    const int declared = std::get<int>(type->find_param("samples")->default_value);
    std::printf("  smallest N within 1 %%: %d; declared default: %d\n", picked, declared);
    CHECK(declared >= picked);
}
