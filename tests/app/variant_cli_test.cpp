// KHR_materials_variants from the command line: `facet render --variant NAME` draws the
// variant's materials (MaterialsVariantsShoe: each variant has its own base colour image), an
// unknown name exits 2 listing the file's variants, and `facet info` lists them.
#include <doctest/doctest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "tests/app/app_test_support.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

const char* kShoe = "gltf_khronos_more/MaterialsVariantsShoe/MaterialsVariantsShoe.gltf";

// Mean absolute difference per channel (0..255) of two same-size 8-bit images.
double mean_difference(const Image& a, const Image& b) {
    REQUIRE(a.u8.size() == b.u8.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < a.u8.size(); ++i)
        sum += std::abs(int(a.u8[i]) - int(b.u8[i]));
    return sum / double(a.u8.size());
}

}  // namespace

TEST_CASE("facet render --variant: each variant draws its own materials, unknown names exit 2") {
    const auto p = test::asset_or_skip(kShoe);
    if (p.empty()) return;
    test::use_test_context();
    const fs::path dir = test::temp_dir("variant_cli");
    auto render = [&](const std::string& variant) {
        std::vector<std::string> args = {"render",
                                         "--scene",
                                         p.string(),
                                         "--size",
                                         "64x64",
                                         "--set",
                                         "forward.ambient=0.3",
                                         "--out",
                                         (dir / (variant + ".png")).string()};
        if (!variant.empty() && variant != "default")
            args.insert(args.end(), {"--variant", variant});
        const auto r = test::run_facet(args);
        INFO(r.err);
        REQUIRE(r.code == 0);
        return load_image(dir / (variant + ".png"), 3);
    };
    const Image def = render("default"), midnight = render("midnight"), beach = render("beach"),
                street = render("street");
    // midnight is the file's default mapping: the same image exactly.
    CHECK(mean_difference(def, midnight) == 0.0);
    // The others recolour the shoe (a clear change over the whole frame, shoe ~ a third of it).
    const double db = mean_difference(midnight, beach), ds = mean_difference(midnight, street),
                 dbs = mean_difference(beach, street);
    MESSAGE("mean |difference| midnight-beach " << db << ", midnight-street " << ds
                                                << ", beach-street " << dbs);
    CHECK(db > 2.0);
    CHECK(ds > 2.0);
    CHECK(dbs > 2.0);

    const auto bad = test::run_facet({"render", "--scene", p.string(), "--size", "32x32",
                                      "--variant", "night", "--out", (dir / "bad.png").string()});
    CHECK(bad.code == 2);
    CHECK(bad.err.find("--variant night: " + p.string() +
                       " has no variant 'night'; its variants: midnight, beach, street") !=
          std::string::npos);
    CHECK(!fs::exists(dir / "bad.png"));
}

TEST_CASE("facet info lists the material variants (text and JSON); a file without has none") {
    const auto p = test::asset_or_skip(kShoe);
    if (p.empty()) return;
    const auto r = test::run_facet({"info", p.string()});
    REQUIRE(r.code == 0);
    CHECK(r.out.find("  variants (--variant NAME): midnight beach street\n") != std::string::npos);
    CHECK(r.out.find("KHR_materials_variants (1 mesh): supported") != std::string::npos);
    const auto j = test::run_facet({"info", p.string(), "--json"});
    REQUIRE(j.code == 0);
    const auto doc = nlohmann::json::parse(j.out);
    CHECK(doc["variants"] == nlohmann::json::array({"midnight", "beach", "street"}));

    test::use_test_context();
    const fs::path dir = test::temp_dir("variant_cli_none");
    const auto none = test::run_facet(
        {"render", "--size", "32x32", "--variant", "beach", "--out", (dir / "none.png").string()});
    CHECK(none.code == 2);
    CHECK(none.err.find("--variant beach: the built-in scene has no material variants "
                        "(KHR_materials_variants)") != std::string::npos);
}
