// Option parsing and typed values: no GL, no pipeline.
#include <functional>

#include <doctest/doctest.h>

#include "app/errors.h"
#include "app/options.h"
#include "app/setup.h"

using namespace facet;
using namespace facet::app;

namespace {

CommandSpec demo_spec() {
    CommandSpec s;
    s.name = "demo";
    s.summary = "a demo";
    s.synopsis = {"demo FILE [--size WxH]"};
    s.positionals = {"FILE"};
    s.options = {{"--size", "WxH", "size"}, {"--set", "K=V", "set", true}, {"--flip", "", "flip"}};
    return s;
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const CliError& e) {
        CHECK(e.exit_code == kExitBadInput);
        return e.what();
    }
    FAIL("expected a CliError");
    return {};
}

}  // namespace

TEST_CASE("parse_args: values, switches, repeats, = syntax and positionals") {
    const auto spec = demo_spec();
    auto a =
        parse_args(spec, {"in.json", "--size", "64x48", "--set=a.b=1", "--set", "c.d=2", "--flip"});
    CHECK(a.positionals == std::vector<std::string>{"in.json"});
    CHECK(a.get("--size") == "64x48");
    CHECK(a.all("--set") == std::vector<std::string>{"a.b=1", "c.d=2"});
    CHECK(a.has("--flip"));
    CHECK_FALSE(a.help);
    CHECK(parse_args(spec, {"--help"}).help);
    CHECK(parse_args(spec, {"-h", "--bogus-after-help-is-fine"}).help == true);
}

TEST_CASE("parse_args: every misuse is exit 2 with a message that names it") {
    const auto spec = demo_spec();
    CHECK(error_of([&] {
              parse_args(spec, {"f", "--sise", "1x1"});
          }) == "unknown option '--sise' (did you mean '--size'?); see 'facet demo --help'");
    CHECK(error_of([&] {
              parse_args(spec, {"f", "--size"});
          }) == "--size needs a value: --size WxH");
    CHECK(error_of([&] {
              parse_args(spec, {"f", "--flip=yes"});
          }) == "--flip takes no value (got 'yes')");
    CHECK(error_of([&] {
              parse_args(spec, {"f", "--size", "1x1", "--size", "2x2"});
          }) == "--size given more than once");
    CHECK(error_of([&] { parse_args(spec, {}); }) ==
          "missing FILE; usage: facet demo FILE [--size WxH]");
    CHECK(error_of([&] {
              parse_args(spec, {"a", "b"});
          }) == "unexpected argument 'b'; see 'facet demo --help'");
    CHECK(error_of([&] { parse_args(spec, {"f", "-x"}); }).find("unknown option '-x'") == 0);
}

TEST_CASE("format_help lists every declared option") {
    const auto text = format_help(demo_spec());
    CHECK(text.find("usage: facet demo FILE [--size WxH]") == 0);
    for (const char* o : {"--size WxH", "--set K=V", "--flip", "-h, --help"})
        CHECK_MESSAGE(text.find(o) != std::string::npos, o);
    CHECK(text.find("(repeatable)") != std::string::npos);
}

TEST_CASE("parse_size accepts WxH within 1..16384 and refuses the rest clearly") {
    CHECK(parse_size("64x48", "--size") == graph::Extent{64, 48});
    CHECK(parse_size("16384x1", "--size") == graph::Extent{16384, 1});
    CHECK(error_of([] { parse_size("0x720", "--size"); }) ==
          "--size 0x720: width and height must each be between 1 and 16384 pixels");
    CHECK(error_of([] { parse_size("16385x10", "--size"); }) ==
          "--size 16385x10: width and height must each be between 1 and 16384 pixels");
    for (const char* bad :
         {"0", "abc", "64x", "x48", "64x48x2", "6.5x4", "-1x4", "1e3x4", " 64x48"})
        CHECK_MESSAGE(error_of([&] { parse_size(bad, "--size"); }) ==
                          "--size: expected WIDTHxHEIGHT in pixels (e.g. 1280x720), got '" +
                              std::string(bad) + "'",
                      bad);
}

TEST_CASE("numbers, orbit and light values") {
    CHECK(parse_int("12", "--frames", 1, 100) == 12);
    CHECK(error_of([] { parse_int("0", "--frames", 1, 100); }) ==
          "--frames 0: must be between 1 and 100");
    CHECK(error_of([] { parse_int("2.5", "--frames", 1, 100); }) ==
          "--frames: expected a whole number, got '2.5'");
    CHECK(error_of([] { parse_float("nan", "--x"); }) == "--x: expected a number, got 'nan'");

    auto o = parse_orbit("30,-15", "--orbit");
    CHECK(o.yaw_deg == 30.0f);
    CHECK(o.pitch_deg == -15.0f);
    CHECK_FALSE(o.distance_radii.has_value());
    CHECK(parse_orbit("0,0,3", "--orbit").distance_radii == 3.0f);
    CHECK(error_of([] { parse_orbit("30", "--orbit"); }).find("got 1 number in '30'") !=
          std::string::npos);
    CHECK(error_of([] {
              parse_orbit("0,95", "--orbit");
          }).find("pitch must lie strictly between") != std::string::npos);
    CHECK(error_of([] { parse_orbit("0,0,-1", "--orbit"); }).find("distance must be positive") !=
          std::string::npos);

    auto l = parse_light("90,45,3,1,0.5,0.25", "--light");
    CHECK(l.azimuth_deg == 90.0f);
    CHECK(l.elevation_deg == 45.0f);
    CHECK(l.lux == 3.0f);
    CHECK(l.color == glm::vec3(1.0f, 0.5f, 0.25f));
    CHECK(parse_light("0,30,2", "--light").color == glm::vec3(1.0f));
    CHECK(error_of([] {
              parse_light("0,30,2,1", "--light");
          }).find("AZIMUTH,ELEVATION,LUX,R,G,B") != std::string::npos);
    CHECK(error_of([] { parse_light("0,30,-2", "--light"); }).find("must not be negative") !=
          std::string::npos);
    CHECK(error_of([] { parse_light("0,x,2", "--light"); }).find("'x' is not a number") !=
          std::string::npos);
}

TEST_CASE("scene options: --map slots, --camera with --orbit, colour spaces") {
    CommandSpec s;
    s.name = "t";
    s.synopsis = {"t"};
    add_scene_options(s.options);
    auto setup =
        scene_setup_from(parse_args(s, {"--map", "albedo=a.png", "--map", "ao=b.png", "--flip-v"}));
    REQUIRE(setup.maps.size() == 2);
    CHECK(setup.maps[1].slot == "ao");
    CHECK(setup.maps[1].path == "b.png");
    CHECK(setup.flip_v);
    CHECK(error_of([&] {
              scene_setup_from(parse_args(s, {"--map", "albdo=a.png"}));
          }).find("--map albdo=a.png: unknown map slot 'albdo' (did you mean 'albedo'?)") == 0);
    CHECK(error_of([&] {
              scene_setup_from(parse_args(s, {"--map", "albedo"}));
          }) == "--map: expected SLOT=PATH (e.g. --map albedo=wood.png), got 'albedo'");
    CHECK(error_of([&] {
              scene_setup_from(parse_args(s, {"--camera", "0", "--orbit", "0,0"}));
          }) == "--camera and --orbit both choose the camera: give one of them");
    CHECK(error_of([&] {
              scene_setup_from(parse_args(s, {"--color-space", "albedo=gamma"}));
          }) == "--color-space albedo=gamma: expected auto, linear or srgb, got 'gamma'");
    CHECK(scene_setup_from(parse_args(s, {"--color-space", "normal=srgb"})).color_spaces ==
          std::vector<std::string>{"normal=srgb"});
}
