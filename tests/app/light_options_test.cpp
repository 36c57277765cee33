// --point-light and --spot-light: the values they give, how they replace the scene's lights
// (as --light does), and every bad input refused with exit 2 and a message naming the option
// and the bad part.
#include <doctest/doctest.h>

#include <glm/gtc/constants.hpp>

#include "app/errors.h"
#include "app/options.h"
#include "app/scene_loader.h"
#include "app/setup.h"
#include "tests/app/app_test_support.h"
#include "tests/support/tolerance.h"

using namespace facet;
using namespace facet::app;

namespace {

SceneSetup setup_of(const std::vector<std::string>& args) {
    CommandSpec s;
    s.name = "t";
    s.synopsis = {"t"};
    add_scene_options(s.options);
    return scene_setup_from(parse_args(s, args));
}

}  // namespace

TEST_CASE("--point-light: position, candela, range (inf = unlimited) and colour after ':'") {
    const Light a = parse_point_light("1,2.5,-3", "--point-light");
    CHECK(a.type == LightType::Point);
    CHECK(a.position == glm::vec3(1, 2.5f, -3));
    CHECK(a.intensity == kDefaultCandela);
    CHECK(a.range == 0.0f);
    CHECK(a.color == glm::vec3(1.0f));
    CHECK(a.casts_shadow);
    const Light b = parse_point_light("0,2,0,40,6:1,0.5,0.25", "--point-light");
    CHECK(b.intensity == 40.0f);
    CHECK(b.range == 6.0f);
    CHECK(b.color == glm::vec3(1, 0.5f, 0.25f));
    CHECK(parse_point_light("0,2,0,40,inf", "--point-light").range == 0.0f);
    CHECK(parse_point_light("0,2,0,0", "--point-light").intensity == 0.0f);  // off, but valid
}

TEST_CASE("--spot-light: position, target, candela, range, cone angles in degrees, colour") {
    const Light a = parse_spot_light("0,4,0,0,0,0", "--spot-light");
    CHECK(a.type == LightType::Spot);
    CHECK(a.position == glm::vec3(0, 4, 0));
    CHECK(a.direction == glm::vec3(0, -1, 0));
    CHECK(a.intensity == kDefaultCandela);
    CHECK(a.range == 0.0f);
    CHECK(a.inner_cone_angle == 0.0f);  // the glTF defaults
    CHECK_REL(a.outer_cone_angle, glm::pi<double>() / 4.0, 1e-7);
    const Light b = parse_spot_light("1,1,1,4,5,1,80,inf,15,25.5:0,1,0", "--spot-light");
    CHECK_ABS(b.direction.x, 0.6, 1e-7);  // (3, 4, 0) / 5
    CHECK_ABS(b.direction.y, 0.8, 1e-7);
    CHECK(b.direction.z == 0.0f);
    CHECK(b.intensity == 80.0f);
    CHECK(b.range == 0.0f);
    CHECK_REL(b.inner_cone_angle, glm::radians(15.0), 1e-7);
    CHECK_REL(b.outer_cone_angle, glm::radians(25.5), 1e-7);
    CHECK(b.color == glm::vec3(0, 1, 0));
    CHECK(parse_spot_light("0,1,0,0,0,0,5,12", "--spot-light").range == 12.0f);
    CHECK_REL(parse_spot_light("0,1,0,0,0,0,5,12,0,90", "--spot-light").outer_cone_angle,
              glm::pi<double>() / 2.0, 1e-7);
}

TEST_CASE("command-line point and spot lights replace the scene's lights, as --light does") {
    const SceneSetup setup =
        setup_of({"--spot-light", "0,3,0,0,0,0", "--point-light", "1,1,1", "--light", "0,45,2"});
    CHECK(setup.replaces_lights());
    const Scene s = load_scene(setup);  // the built-in scene: no file, no GPU
    REQUIRE(s.lights.size() == 3);
    // --light first, then --point-light, then --spot-light; named by position in the list.
    CHECK(s.lights[0].type == LightType::Directional);
    CHECK(s.lights[1].type == LightType::Point);
    CHECK(s.lights[2].type == LightType::Spot);
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(s.lights[i].name == "light " + std::to_string(i));
        CHECK(s.lights[i].casts_shadow);
    }
    CHECK(s.shadow_light_count() == 3);
    CHECK_FALSE(setup_of({}).replaces_lights());
    CHECK(load_scene(setup_of({})).lights.size() == 2);  // the built-in key + fill stay
}

TEST_CASE("bad --point-light / --spot-light values: exit 2 naming the option and the part") {
    const std::string p =
        "--point-light: expected X,Y,Z[,CANDELA[,RANGE]][:R,G,B] (metres, candela, "
        "metres or inf, colour), got ";
    const std::string s =
        "--spot-light: expected X,Y,Z,TX,TY,TZ[,CANDELA[,RANGE[,INNER,OUTER]]][:R,G,B] "
        "(position and target in metres, candela, metres or inf, cone angles in "
        "degrees, colour), got ";
    struct Case {
        const char* flag;
        const char* value;
        std::string message;
    };
    const std::vector<Case> cases = {
        // wrong counts
        {"--point-light", "1,2", p + "'1,2' (2 numbers before the colour)"},
        {"--point-light", "1,2,3,4,5,6", p + "'1,2,3,4,5,6' (6 numbers before the colour)"},
        {"--spot-light", "0,1,0,0,0", s + "'0,1,0,0,0' (5 numbers before the colour)"},
        {"--spot-light", "0,1,0,0,0,0,5,inf,10",
         s + "'0,1,0,0,0,0,5,inf,10' (INNER without OUTER: give both cone angles)"},
        {"--spot-light", "0,1,0,0,0,0,5,inf,10,20,30",
         s + "'0,1,0,0,0,0,5,inf,10,20,30' (11 numbers before the colour)"},
        {"--point-light", "0,1,0:1,1",
         p + "'0,1,0:1,1' (the colour after ':' needs 3 numbers R,G,B, got 2)"},
        {"--point-light", "0,1,0:1,1,1:2", p + "'0,1,0:1,1,1:2' (more than one ':')"},
        // not numbers
        {"--point-light", "0,up,0", p + "'0,up,0' (X,Y,Z 'up' is not a number)"},
        {"--point-light", "0,1,0,lots", p + "'0,1,0,lots' (CANDELA 'lots' is not a number)"},
        {"--point-light", "0,1,0,5,far", p + "'0,1,0,5,far' (RANGE 'far' is not a number)"},
        {"--point-light", "0,1,0,", p + "'0,1,0,' (CANDELA '' is not a number)"},
        {"--point-light", "0,1,0:1,x,1",
         p + "'0,1,0:1,x,1' (colour component 'x' is not a number)"},
        {"--spot-light", "0,1,0,0,nan,0", s + "'0,1,0,0,nan,0' (TX,TY,TZ 'nan' is not a number)"},
        {"--spot-light", "0,1,0,0,0,0,5,inf,a,20",
         s + "'0,1,0,0,0,0,5,inf,a,20' (INNER 'a' is not a number)"},
        // values out of range
        {"--point-light", "0,1,0,-5",
         "--point-light 0,1,0,-5: intensity -5 must not be negative (candela)"},
        {"--spot-light", "0,1,0,0,0,0,-1",
         "--spot-light 0,1,0,0,0,0,-1: intensity -1 must not be negative (candela)"},
        {"--point-light", "0,1,0,5,0",
         "--point-light 0,1,0,5,0: range 0 must be positive (metres), or inf for unlimited"},
        {"--point-light", "0,1,0,5,-2",
         "--point-light 0,1,0,5,-2: range -2 must be positive (metres), or inf for unlimited"},
        {"--spot-light", "0,1,0,0,0,0,5,0",
         "--spot-light 0,1,0,0,0,0,5,0: range 0 must be positive (metres), or inf for unlimited"},
        {"--point-light", "0,1,0:1,-1,1",
         "--point-light 0,1,0:1,-1,1: colour component -1 must not be negative"},
        {"--spot-light", "0,1,0,0,0,0,5,inf,30,30",
         "--spot-light 0,1,0,0,0,0,5,inf,30,30: inner cone angle 30 must be less than the outer 30 "
         "(degrees)"},
        {"--spot-light", "0,1,0,0,0,0,5,inf,40,20",
         "--spot-light 0,1,0,0,0,0,5,inf,40,20: inner cone angle 40 must be less than the outer 20 "
         "(degrees)"},
        {"--spot-light", "0,1,0,0,0,0,5,inf,10,95",
         "--spot-light 0,1,0,0,0,0,5,inf,10,95: outer cone angle 95 must be at most 90 degrees"},
        {"--spot-light", "0,1,0,0,0,0,5,inf,-5,20",
         "--spot-light 0,1,0,0,0,0,5,inf,-5,20: inner cone angle -5 must not be negative "
         "(degrees)"},
        {"--spot-light", "1,2,3,1,2,3",
         "--spot-light 1,2,3,1,2,3: the target must differ from the position (it gives the spot's "
         "direction)"},
    };
    for (const auto& c : cases) {
        for (const char* command : {"render", "view"}) {
            const auto r = test::run_facet({command, c.flag, c.value});
            CHECK_MESSAGE(r.code == 2, command << " " << c.flag << " " << c.value);
            CHECK(r.err == "facet " + std::string(command) + ": " + c.message + "\n");
            CHECK(r.out.empty());
        }
    }
}

TEST_CASE("--shadow-cascades: every directional light's cascade count, 1..4; bad values exit 2") {
    Scene s = load_scene(
        setup_of({"--shadow-cascades", "3", "--light", "30,40,3", "--spot-light", "0,3,0,0,0,0"}));
    REQUIRE(s.lights.size() == 2);
    CHECK(s.lights[0].shadow_cascades == 3);
    CHECK(load_scene(setup_of({})).lights.front().shadow_cascades == 1);  // the default: one map
    CHECK(load_scene(setup_of({"--shadow-cascades", "4"})).lights.front().shadow_cascades == 4);
    for (const char* bad : {"0", "5", "-1", "two", "2.5", ""}) {
        const auto r = test::run_facet({"render", "--shadow-cascades", bad});
        CHECK_MESSAGE(r.code == 2, bad);
        CHECK(r.err.rfind("facet render: --shadow-cascades", 0) == 0);
        CHECK(r.out.empty());
    }
    CHECK(test::run_facet({"render", "--shadow-cascades", "5"}).err ==
          "facet render: --shadow-cascades 5: must be between 1 and 4\n");
    CHECK(test::run_facet({"render", "--shadow-cascades", "two"}).err ==
          "facet render: --shadow-cascades: expected a whole number, got 'two'\n");
}
