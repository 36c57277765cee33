// `facet render --ignore-extension NAME`: SheenChair with KHR_materials_sheen turned off draws
// the fabric without its sheen (a clear change, and exactly the image of a copy of the file
// without the extension), and a name Facet cannot turn off exits 2 with the list and the closest
// name. The warning's text (logged, not on the command's streams) is tested with
// turn_off_extension (tests/core/scene_extension_off_test.cpp).
#include <doctest/doctest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "tests/app/app_test_support.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

const char* kChair = "gltf_khronos_more/SheenChair/SheenChair.gltf";

double mean_difference(const Image& a, const Image& b) {
    REQUIRE(a.u8.size() == b.u8.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < a.u8.size(); ++i)
        sum += std::abs(int(a.u8[i]) - int(b.u8[i]));
    return sum / double(a.u8.size());
}

}  // namespace

TEST_CASE("facet render --ignore-extension: the file drawn without the extension, named in a "
          "warning; a bad name exits 2") {
    const auto p = test::asset_or_skip(kChair);
    if (p.empty()) return;
    test::use_test_context();
    const fs::path dir = test::temp_dir("ignore_extension_cli");
    // A copy of the file without KHR_materials_sheen (beside the original's buffers and images).
    nlohmann::json doc = nlohmann::json::parse(test::read_text(p));
    for (auto& m : doc["materials"])
        if (m.contains("extensions")) m["extensions"].erase("KHR_materials_sheen");
    const fs::path copy = dir / "SheenChair_nosheen.gltf";
    for (auto& b : doc["buffers"])
        b["uri"] = (p.parent_path() / b["uri"].get<std::string>()).string();
    for (auto& i : doc["images"])
        i["uri"] = (p.parent_path() / i["uri"].get<std::string>()).string();
    test::write_text(copy, doc.dump());

    auto render = [&](const fs::path& scene, const std::string& name,
                      const std::vector<std::string>& extra) {
        std::vector<std::string> args = {"render",
                                         "--scene",
                                         scene.string(),
                                         "--size",
                                         "64x64",
                                         "--env",
                                         "none",
                                         "--set",
                                         "forward.ambient=0.3",
                                         "--out",
                                         (dir / (name + ".png")).string()};
        args.insert(args.end(), extra.begin(), extra.end());
        const auto r = test::run_facet(args);
        INFO(r.err);
        REQUIRE(r.code == 0);
        return load_image(dir / (name + ".png"), 3);
    };
    const Image with = render(p, "with", {});
    const Image without = render(p, "without", {"--ignore-extension", "KHR_materials_sheen"});
    const Image copy_img = render(copy, "copy", {});
    const double d = mean_difference(with, without);
    MESSAGE("SheenChair with / without sheen: mean |difference| " << d);
    CHECK(d > 1.0);
    CHECK(mean_difference(without, copy_img) == 0.0);

    const auto bad =
        test::run_facet({"render", "--scene", p.string(), "--size", "32x32", "--ignore-extension",
                         "KHR_materials_shen", "--out", (dir / "bad.png").string()});
    CHECK(bad.code == 2);
    CHECK(
        bad.err.find("--ignore-extension KHR_materials_shen: not a material extension Facet can "
                     "turn off (did you mean 'KHR_materials_sheen'?); names: KHR_materials_ior") !=
        std::string::npos);
}
