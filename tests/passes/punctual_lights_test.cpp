// Point and spot lights (KHR_lights_punctual) in PBRForward: the falloff and the cone exactly as
// the extension specifies, any number of lights, and their shadows (a spot light's perspective
// map, a point light's cube) without acne or seams.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

constexpr graph::Extent kSize{64, 64};

Light point_light(glm::vec3 position, float candela, float range = 0.0f, bool shadow = false) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.intensity = candela;
    l.range = range;
    l.casts_shadow = shadow;
    return l;
}

Light spot_light(glm::vec3 position, glm::vec3 direction, float candela, float inner_deg,
                 float outer_deg, bool shadow = false) {
    Light l = point_light(position, candela, 0.0f, shadow);
    l.type = LightType::Spot;
    l.direction = glm::normalize(direction);
    l.inner_cone_angle = glm::radians(inner_deg);
    l.outer_cone_angle = glm::radians(outer_deg);
    return l;
}

// A directional light arriving at `p` from `light_pos` with `lux`, no shadow.
Light directional_towards(glm::vec3 p, glm::vec3 light_pos, float lux) {
    Light l;
    l.direction = glm::normalize(p - light_pos);
    l.intensity = lux;
    l.casts_shadow = false;
    return l;
}

const Camera kTopCamera =
    test::look_camera({0.0f, 8.0f, 0.01f}, {0.0f, 0.0f, 0.0f}, 1.0f, 20.0f, 60.0f);

// Green of the HDR pixel where world point p lands (no ambient).
struct Shot {
    std::unique_ptr<test::TestFrame> tf;
    std::unique_ptr<test::ForwardRun> run;
    float at(glm::vec3 p) const {
        const auto px = test::project(*tf, p);
        REQUIRE(px);
        return run->pixel(px->x, px->y).g;
    }
    // The ground point (y = 0) at the centre of the pixel where p lands: what that pixel shades.
    glm::vec3 ground_at_pixel(glm::vec3 p) const {
        const auto px = test::project(*tf, p);
        REQUIRE(px);
        const test::Ray r = test::pixel_ray(*tf, px->x, px->y);
        return r.origin - r.dir * (r.origin.y / r.dir.y);
    }
};
Shot shoot(const std::vector<Light>& lights, bool box = false, bool shadows = true,
           Camera cam = kTopCamera, int map_resolution = 256) {
    Shot s;
    s.tf = test::make_frame(test::plane_and_box_scene(lights, box), cam, kSize);
    test::ForwardOptions o;
    o.shadows = shadows;
    o.forward_params = {{"ambient", 0.0f}};
    o.shadow_params = {{"resolution", map_resolution}};
    o.point_shadow_params = {{"resolution", map_resolution}};
    s.run = std::make_unique<test::ForwardRun>(*s.tf, o);
    return s;
}

}  // namespace

TEST_CASE("point light: inverse-square falloff and the range window of KHR_lights_punctual") {
    test::GlErrorGuard guard;
    const glm::vec3 light(0.0f, 2.0f, 0.0f);
    // Against a directional light with the same direction and lux = candela / d² at each point.
    const Shot point = shoot({point_light(light, 8.0f)}, false, false);
    for (const glm::vec3 target : {glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(1.5f, 0.0f, -1.0f)}) {
        const glm::vec3 p = point.ground_at_pixel(target);
        const float d2 = glm::dot(light - p, light - p);
        const Shot dir = shoot({directional_towards(p, light, 8.0f / d2)}, false, false);
        CHECK_REL(point.at(p), dir.at(p), 2e-3);
        // range 2·d: the window max(min(1 - (d/range)^4, 1), 0) = 1 - 1/16.
        const Shot ranged = shoot({point_light(light, 8.0f, 2.0f * std::sqrt(d2))}, false, false);
        CHECK_REL(ranged.at(p), point.at(p) * (1.0f - 1.0f / 16.0f), 2e-3);
    }
    // Beyond the range: no light at all; a huge range is the unlimited falloff.
    const Shot tiny = shoot({point_light(light, 8.0f, 1.0f)}, false, false);
    CHECK_ABS(tiny.at({0.0f, 0.0f, 0.0f}), 0.0f, 1e-6);
    const Shot huge = shoot({point_light(light, 8.0f, 1e6f)}, false, false);
    const Shot unlimited = shoot({point_light(light, 8.0f)}, false, false);
    CHECK_REL(huge.at({0.0f, 0.0f, 0.0f}), unlimited.at({0.0f, 0.0f, 0.0f}), 1e-3);
}

TEST_CASE(
    "spot light: full inside the inner cone, saturate(cos·scale + offset)² between, 0 outside") {
    test::GlErrorGuard guard;
    const glm::vec3 light(0.0f, 2.0f, 0.0f);
    const float inner = 20.0f, outer = 40.0f;
    const Shot spot = shoot({spot_light(light, {0, -1, 0}, 8.0f, inner, outer)}, false, false);
    const Shot point = shoot({point_light(light, 8.0f)}, false, false);
    for (const float deg : {5.0f, 30.0f, 35.0f, 50.0f}) {
        // The ground point at the centre of the pixel that shows the point `deg` off the axis.
        const auto px = test::project(*spot.tf, {2.0f * std::tan(glm::radians(deg)), 0.0f, 0.0f});
        REQUIRE(px);
        const test::Ray r = test::pixel_ray(*spot.tf, px->x, px->y);
        const glm::vec3 p = r.origin - r.dir * (r.origin.y / r.dir.y);
        const float cos_inner = std::cos(glm::radians(inner)),
                    cos_outer = std::cos(glm::radians(outer));
        const float scale = 1.0f / (cos_inner - cos_outer);
        const float cos_p = glm::dot(glm::normalize(p - light), glm::vec3(0, -1, 0));
        const float a = std::clamp(cos_p * scale - cos_outer * scale, 0.0f, 1.0f);
        MESSAGE(deg << "°: spot " << spot.at(p) << ", point " << point.at(p) << ", expected factor "
                    << a * a);
        CHECK_ABS(spot.at(p), point.at(p) * a * a, 2e-3 * point.at(p) + 1e-6);
    }
}

TEST_CASE("32 lights: every one is shaded (32 × 1/32 of the light gives the image of one)") {
    test::GlErrorGuard guard;
    const glm::vec3 light(0.5f, 3.0f, 0.5f);
    std::vector<Light> many(32, point_light(light, 9.0f / 32.0f));
    const Shot all = shoot(many, true, false);
    const Shot one = shoot({point_light(light, 9.0f)}, true, false);
    for (const glm::vec3 p :
         {glm::vec3(0.0f, 0.0f, 2.0f), glm::vec3(-2.0f, 0.0f, -2.0f), glm::vec3(0.0f, 1.0f, 0.0f)})
        CHECK_REL(all.at(p), one.at(p), 1e-3);
    // And 32 shadow-casting spot lights: 32 layers of one map array, each shadowing.
    std::vector<Light> casters(
        32, spot_light({2.0f, 3.0f, 0.0f}, {-2.0f, -3.0f, 0.0f}, 9.0f / 32.0f, 30.0f, 60.0f, true));
    const Shot shadowed = shoot(casters, true, true, kTopCamera, 64);
    REQUIRE(shadowed.run->shadow_maps().size() == 32);
    const Shot single =
        shoot({spot_light({2.0f, 3.0f, 0.0f}, {-2.0f, -3.0f, 0.0f}, 9.0f, 30.0f, 60.0f, true)},
              true, true, kTopCamera, 64);
    const Shot open = shoot(casters, true, false, kTopCamera, 64);
    const glm::vec3 behind(-0.8f, 0.0f, 0.0f);  // on the ground in the box's shadow
    MESSAGE("behind the box: " << shadowed.at(behind) << " shadowed, " << open.at(behind)
                               << " open");
    CHECK(open.at(behind) > 0.02f);
    CHECK(shadowed.at(behind) < 0.05f * open.at(behind));
    CHECK_REL(shadowed.at(behind), single.at(behind), 1e-3);
    CHECK_REL(shadowed.at({0.0f, 0.0f, 2.0f}), single.at({0.0f, 0.0f, 2.0f}), 1e-3);
    CHECK_REL(shadowed.at({0.0f, 0.0f, 2.0f}), open.at({0.0f, 0.0f, 2.0f}), 1e-2);
}

// Ground pixels of a shot, with the world point each shows (the plane y = 0 within ±4).
template <typename F> void for_ground_pixels(const Shot& s, F f) {
    for (int y = 0; y < kSize.height; ++y)
        for (int x = 0; x < kSize.width; ++x) {
            const test::Ray r = test::pixel_ray(*s.tf, x, y);
            if (std::abs(r.dir.y) < 1e-4f) continue;
            const float t = -r.origin.y / r.dir.y;
            const glm::vec3 p = r.origin + r.dir * t;
            if (t > 0.0f && std::abs(p.x) < 4.0f && std::abs(p.z) < 4.0f) f(x, y, p);
        }
}

TEST_CASE("spot light shadow: the box shadows the ground behind it, the open ground has no acne") {
    test::GlErrorGuard guard;
    const Light spot =
        spot_light({2.0f, 3.0f, 0.0f}, {-2.0f, -3.0f, 0.0f}, 9.0f, 40.0f, 70.0f, true);
    const Shot lit = shoot({spot}, true, true);
    const Shot open = shoot({spot}, true, false);
    const glm::vec3 behind(-0.8f, 0.0f, 0.0f);
    CHECK(lit.at(behind) < 0.05f * open.at(behind));
    // Open ground in front of and beside the box: as without shadows (no acne, no light leaks).
    for (const glm::vec3 p :
         {glm::vec3(1.5f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.5f), glm::vec3(-1.0f, 0.0f, -2.0f)})
        CHECK_REL(lit.at(p), open.at(p), 0.02);
    // A grazing spot (5° above the ground): still no acne on the open ground.
    const Light grazing =
        spot_light({3.5f, 0.35f, 0.0f}, {-1.0f, -0.0875f, 0.0f}, 20.0f, 20.0f, 30.0f, true);
    const Shot g_lit = shoot({grazing}, false, true);
    const Shot g_open = shoot({grazing}, false, false);
    int checked = 0, acne = 0;
    for_ground_pixels(g_lit, [&](int x, int y, glm::vec3) {
        const float o = g_open.run->pixel(x, y).g;
        if (o < 1e-3f) return;
        ++checked;
        if (std::abs(g_lit.run->pixel(x, y).g - o) > 0.02f * o) ++acne;
    });
    MESSAGE("grazing spot: " << acne << " of " << checked << " lit ground pixels differ by > 2 %");
    CHECK(checked > 100);
    CHECK(acne == 0);
}

TEST_CASE("point light shadow: a cube map without seams, shadow behind the box") {
    test::GlErrorGuard guard;
    const Light point = point_light({2.0f, 2.0f, 0.0f}, 12.0f, 0.0f, true);
    const Shot lit = shoot({point}, true, true);
    const Shot open = shoot({point}, true, false);
    const glm::vec3 behind(-0.8f, 0.0f, 0.0f);
    MESSAGE("behind the box: " << lit.at(behind) << " shadowed, " << open.at(behind) << " open");
    CHECK(lit.at(behind) < 0.05f * open.at(behind));
    CHECK_REL(lit.at({0.0f, 0.0f, 2.0f}), open.at({0.0f, 0.0f, 2.0f}), 0.02);
    // A light 1.5 above an open plane sees it through five cube faces (the plane's far parts are
    // beyond 45° from straight down): every ground pixel as without shadows — a seam or acne at
    // the face edges would darken lines.
    const Light above = point_light({0.3f, 1.5f, -0.2f}, 12.0f, 0.0f, true);
    const Shot a_lit = shoot({above}, false, true);
    const Shot a_open = shoot({above}, false, false);
    int checked = 0, bad = 0;
    for_ground_pixels(a_lit, [&](int x, int y, glm::vec3) {
        const float o = a_open.run->pixel(x, y).g;
        if (o < 1e-4f) return;
        ++checked;
        if (std::abs(a_lit.run->pixel(x, y).g - o) > 0.02f * o) ++bad;
    });
    MESSAGE("point light over a plane: " << bad << " of " << checked
                                         << " ground pixels differ by > 2 %");
    CHECK(checked > 1000);
    CHECK(bad == 0);
}

TEST_CASE(
    "point light inside a closed room: every wall lit as without shadows, nothing leaks out") {
    // Six single-sided walls facing inwards (a 4 m cube) and a ground outside, below the floor.
    // From inside, each of the cube map's six faces holds a wall close to the light at every
    // angle, corners included: acne or a seam would darken the walls. From outside, the walls
    // must keep all light in (the ground is lit only without shadows).
    test::GlErrorGuard guard;
    using glm::radians;
    const auto room = [](bool shadows, const Camera& cam) {
        Scene s;
        const Material wall = test::flat_material(glm::vec3(0.8f), 0.0f, 0.6f);
        const glm::mat4 I(1.0f);
        const glm::vec3 X(1, 0, 0), Y(0, 1, 0);
        for (const glm::mat4& m : {glm::translate(I, {0, 0, -2}),
                                   glm::rotate(glm::translate(I, {0, 0, 2}), radians(180.0f), Y),
                                   glm::rotate(glm::translate(I, {-2, 0, 0}), radians(90.0f), Y),
                                   glm::rotate(glm::translate(I, {2, 0, 0}), radians(-90.0f), Y),
                                   glm::rotate(glm::translate(I, {0, -2, 0}), radians(-90.0f), X),
                                   glm::rotate(glm::translate(I, {0, 2, 0}), radians(90.0f), X)})
            test::add_object(s, test::make_quad(4.0f, 4.0f), wall, m);
        test::add_object(s, test::make_quad(30.0f, 30.0f), wall,
                         glm::rotate(glm::translate(I, {0, -2.5f, 0}), radians(-90.0f), X));
        s.lights = {point_light({0.3f, 0.2f, -0.1f}, 10.0f, 0.0f, true)};
        Shot shot;
        shot.tf = test::make_frame(std::move(s), cam, kSize);
        test::ForwardOptions o;
        o.shadows = shadows;
        o.forward_params = {{"ambient", 0.0f}};
        o.point_shadow_params = {{"resolution", 256}};
        shot.run = std::make_unique<test::ForwardRun>(*shot.tf, o);
        return shot;
    };
    const Camera inside =
        test::look_camera({1.4f, 1.2f, 1.5f}, {-2.0f, -2.0f, -2.0f}, 0.05f, 20.0f, 100.0f);
    const Shot lit = room(true, inside), open = room(false, inside);
    int checked = 0, bad = 0;
    for (int y = 0; y < kSize.height; ++y)
        for (int x = 0; x < kSize.width; ++x) {
            const float o = open.run->pixel(x, y).g;
            if (o < 1e-4f) continue;
            ++checked;
            if (std::abs(lit.run->pixel(x, y).g - o) > 0.02f * o) ++bad;
        }
    MESSAGE("inside the room: " << bad << " of " << checked << " wall pixels differ by > 2 %");
    CHECK(checked == kSize.width * kSize.height);  // a closed room: walls everywhere, all lit
    CHECK(bad == 0);
    // Outside, looking down at the ground next to the room (the camera sees no wall's front).
    const Camera outside =
        test::look_camera({7.0f, 2.0f, 7.0f}, {3.0f, -2.5f, 3.0f}, 0.1f, 40.0f, 40.0f);
    const Shot out_lit = room(true, outside), out_open = room(false, outside);
    for (const glm::vec3 p : {glm::vec3(3.0f, -2.5f, 3.0f), glm::vec3(4.0f, -2.5f, 2.5f)}) {
        CAPTURE(p);
        CHECK(out_open.at(p) > 1e-3f);
        CHECK(out_lit.at(p) == 0.0f);
    }
}

TEST_CASE(
    "shadowed point and spot lights at ranges near zero and huge: finite, dark or as unlimited") {
    // The cube and the cone map take their far plane from the range: a range of 1e-4 (the light
    // reaches nothing) must give exactly black ground and no NaN from a degenerate projection; a
    // range of 1e7 must shadow as an unlimited light does (the depth precision of the far plane
    // is the risk: the box's shadow must survive and the open ground must show no acne).
    test::GlErrorGuard guard;
    const glm::vec3 pos(2.0f, 2.0f, 0.0f);
    const glm::vec3 behind(-0.8f, 0.0f, 0.0f), open_ground(0.0f, 0.0f, 2.0f);
    for (const bool spot : {false, true}) {
        CAPTURE(spot);
        auto make = [&](float range) {
            Light l = spot ? spot_light(pos, -pos, 12.0f, 30.0f, 60.0f, true)
                           : point_light(pos, 12.0f, 0.0f, true);
            l.range = range;
            return l;
        };
        const Shot tiny = shoot({make(1e-4f)}, true, true);
        int finite = 0;
        for_ground_pixels(tiny, [&](int x, int y, glm::vec3) {
            const glm::vec4 c = tiny.run->pixel(x, y);
            if (std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) ++finite;
            CHECK(c.g == 0.0f);
        });
        CHECK(finite > 1000);
        const Shot huge = shoot({make(1e7f)}, true, true);
        const Shot unlimited = shoot({make(0.0f)}, true, true);
        CHECK_REL(huge.at(open_ground), unlimited.at(open_ground), 0.02);
        CHECK(huge.at(behind) < 0.05f * huge.at(open_ground) + 1e-6f);
    }
}
