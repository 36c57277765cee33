// ShadowDepth renders the scene light its instance stands for (ctx.element()), not the light with
// the instance's number: with lights [A casting no shadow, B casting] the one instance must
// render B's map, and the receiver must find B's shadow where the box blocks B.
#include <doctest/doctest.h>

#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

TEST_CASE("shadows: the first light casts no shadow, the second does: its map is the second's") {
    test::GlErrorGuard guard;
    DirectionalLight a = light_from_angles(90.0f, 45.0f, 2.0f);  // would shadow towards -x
    a.casts_shadow = false;
    const DirectionalLight b = light_from_angles(0.0f, 45.0f, 3.0f);  // shadows towards -z
    const Camera cam =
        test::look_camera({2.0f, 9.0f, 2.5f}, {0.0f, 0.0f, -0.3f}, 1.0f, 30.0f, 50.0f);
    auto tf = test::make_frame(test::plane_and_box_scene({a, b}), cam, {96, 96});
    REQUIRE(tf->scene.shadow_light_indices() == std::vector<int>{1});

    test::ForwardRun run(*tf, {});
    REQUIRE(run.shadow_maps().size() == 1);
    // The one instance wrote into its `view` buffer the record of scene light 1, with B's
    // direction; light 0 has none.
    const auto records = run.shadow_records();
    REQUIRE(records.size() == 1);
    CHECK(records[0].valid == 1);
    CHECK(records[0].light == 1);
    CHECK(glm::dot(glm::vec3(records[0].light_dir), glm::normalize(b.direction)) > 0.9999f);

    // Ground behind the box as seen from B (towards -z) is in B's shadow: only A and the ambient
    // light it, so it is much darker than the same point with shadows off. Ground behind the
    // box as seen from A (towards -x) is lit by both (A casts nothing).
    const auto in_b_shadow = test::project(*tf, {0.0f, 0.0f, -1.0f});
    const auto behind_for_a = test::project(*tf, {-1.0f, 0.0f, 0.0f});
    REQUIRE(in_b_shadow);
    REQUIRE(behind_for_a);
    test::ForwardOptions off;
    off.shadows = false;
    test::ForwardRun unshadowed(*tf, off);
    const float shadowed_g = run.pixel(in_b_shadow->x, in_b_shadow->y).g;
    const float open_g = unshadowed.pixel(in_b_shadow->x, in_b_shadow->y).g;
    MESSAGE("B's shadow: " << shadowed_g << " with shadows, " << open_g << " without");
    CHECK(shadowed_g < 0.7f * open_g);  // B carries 3/5 of the direct light here
    const float a_side = run.pixel(behind_for_a->x, behind_for_a->y).g;
    const float a_side_open = unshadowed.pixel(behind_for_a->x, behind_for_a->y).g;
    CHECK(std::abs(a_side - a_side_open) <= 1e-4f * a_side_open);  // A casts no shadow there
}
