// The default shadow settings on a real model: DamagedHelmet's shadow mask (ShadowDepth +
// PBRForward's PCF lookup, through ShadowMask) against exact ray-traced visibility (Embree).
// Acne would mark lit curved surfaces as shadowed and peter-panning would light contact
// regions: both show as mismatched pixels far beyond the shadow edges that any map blurs.
#include <doctest/doctest.h>

#include "tests/stability/stability_util.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::app::bench;

TEST_CASE(
    "DamagedHelmet, default shadow settings: the mask matches exact visibility but for edges") {
    const auto path = test::asset_or_skip("damaged_helmet/glTF/DamagedHelmet.gltf");
    if (path.empty()) return;
    test::GlErrorGuard guard;
    std::vector<BenchScene> scenes = asset_scenes(path.parent_path().parent_path().parent_path());
    const BenchScene* helmet = nullptr;
    for (const auto& s : scenes)
        if (s.name == "damaged_helmet") helmet = &s;
    REQUIRE(helmet != nullptr);
    Renderer r(helmet->scene, helmet->camera);
    const graph::Extent size{160, 160};
    const auto ref = reference_visibility(r, size);
    REQUIRE(ref.size() == 2);
    int shadowed = 0;
    for (const auto& v : ref)
        for (std::size_t i = 0; i < v.pixel_count(); ++i)
            shadowed += metrics::lit(v, i) ? 0 : 1;
    CHECK(shadowed > 200);  // the helmet shadows itself: there is something to get right
    SweepPoint p = default_point();
    p.msaa = 1;
    const auto m = mask_mismatch(r, p, size, ref);
    const auto coarse = mask_mismatch(r, {128, "hard", 1}, size, ref);
    MESSAGE("DamagedHelmet mask mismatch at the defaults: " << m.percent << " % (128² hard: "
                                                            << coarse.percent << " %)");
    CHECK(m.percent < 2.0);
    CHECK(coarse.percent > m.percent);
}
