// The command line without rendering: help, exit codes and messages for bad input.
#include <doctest/doctest.h>

#include "tests/app/app_test_support.h"

using namespace facet;
using test::run_facet;

TEST_CASE("facet --help and every command's --help exit 0 and document their options") {
    auto top = run_facet({"--help"});
    CHECK(top.code == 0);
    CHECK(top.err.empty());
    for (const char* c : {"render", "view", "graph", "compare", "bench"})
        CHECK_MESSAGE(top.out.find(std::string("  ") + c) != std::string::npos, c);

    const std::vector<std::pair<std::string, std::vector<std::string>>> expected = {
        {"render",
         {"--scene PATH", "--pipeline PATH", "--out FILE.png", "--size WxH", "--frames N",
          "--dump DIR", "--dump-pass NAME", "--stats FILE.json", "--set PASS.PARAM=VALUE",
          "--disable PASS", "--camera N", "--orbit YAW,PITCH[,DIST]", "--light AZ,EL,LUX[,R,G,B]",
          "--map SLOT=PATH", "--flip-v", "--env FILE.hdr"}},
        {"view",
         {"--scene PATH", "--pipeline PATH", "--size WxH", "--set PASS.PARAM=VALUE",
          "--disable PASS", "--camera N", "--orbit", "--light", "--map SLOT=PATH", "--flip-v",
          "--frames N", "--screenshot FILE.png"}},
        {"graph",
         {"--scene PATH", "--lights N", "--size WxH", "--dot FILE", "--json FILE", "--params",
          "--markdown"}},
        {"compare", {"--tolerance T", "--diff FILE.png"}},
    };
    for (const auto& [command, options] : expected) {
        auto r = run_facet({command, "--help"});
        CHECK(r.code == 0);
        CHECK(r.err.empty());
        CHECK(r.out.find("usage: facet " + command) == 0);
        for (const auto& o : options)
            CHECK_MESSAGE(r.out.find(o) != std::string::npos, command << " " << o);
        CHECK(run_facet({"help", command}).out == r.out);
        // Continuation lines of the usage are indented under the first, not prefixed again.
        CHECK_MESSAGE(r.out.find("facet      ") == std::string::npos, r.out);
    }
}

TEST_CASE("no command, an unknown command or an unknown flag: exit 2, message on stderr") {
    auto none = run_facet({});
    CHECK(none.code == 2);
    CHECK(none.err.find("usage: facet COMMAND") == 0);

    auto unknown = run_facet({"rendr"});
    CHECK(unknown.code == 2);
    CHECK(unknown.out.empty());
    CHECK(unknown.err ==
          "facet: unknown command 'rendr' (did you mean 'render'?); see 'facet --help'\n");

    auto flag = run_facet({"render", "--frmes", "3"});
    CHECK(flag.code == 2);
    CHECK(flag.out.empty());
    CHECK(flag.err == "facet render: unknown option '--frmes' (did you mean '--frames'?); see "
                      "'facet render --help'\n");
}

TEST_CASE("bad values are refused before anything is loaded") {
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"render", "--size", "0x48"},
         "--size 0x48: width and height must each be between 1 and 16384 pixels"},
        {{"render", "--size", "20000x20000"},
         "--size 20000x20000: width and height must each be between 1 and 16384 pixels"},
        {{"view", "--size", "0"},
         "--size: expected WIDTHxHEIGHT in pixels (e.g. 1280x720), got '0'"},
        {{"render", "--frames", "0"}, "--frames 0: must be between 1 and 100000"},
        {{"render", "--out", "frame.jpg"},
         "--out frame.jpg: the frame is written as PNG; name it *.png"},
        {{"render", "--dump-pass", "forward"},
         "--dump-pass needs --dump DIR (where to write the attachments)"},
        {{"render", "--light", "10,20"},
         "--light: expected AZIMUTH,ELEVATION,LUX[,R,G,B] (degrees, degrees, lux, colour), got 2 "
         "numbers in '10,20'"},
        {{"render", "--orbit", "a,b"},
         "--orbit: expected YAW,PITCH[,DISTANCE] (degrees, degrees, radii), got 'a,b' ('a' is not "
         "a number)"},
        {{"render", "--camera", "0", "--orbit", "0,0"},
         "--camera and --orbit both choose the camera: give one of them"},
        {{"view", "--screenshot", "x.png"}, "--screenshot needs --frames N (which frame to save)"},
        {{"view", "--screenshot-ui", "x.png"},
         "--screenshot-ui needs --frames N (which frame to save)"},
        {{"view", "--motion-target", "-1"}, "--motion-target -1: must be between 0 and 100000"},
        {{"view", "--motion-disable", "nosuch"},
         "--motion-disable nosuch: the pipeline has no pass of that name"},
        {{"graph"},
         "missing PIPELINE; usage: facet graph PIPELINE [--scene PATH | --lights N] [--size WxH] "
         "[--dot FILE] [--json FILE]"},
        {{"graph", "p.json", "--lights", "-1"}, "--lights -1: must be between 0 and 64"},
    };
    for (const auto& c : cases) {
        auto r = run_facet(c.args);
        CHECK_MESSAGE(r.code == 2, c.args.front() << " " << c.message);
        CHECK(r.err == "facet " + c.args.front() + ": " + c.message + "\n");
    }
}

TEST_CASE("unreadable --scene or --pipeline: exit 2 naming the file") {
    const auto dir = test::temp_dir("app-unreadable");
    const std::string missing_scene = (dir / "no_such_model.glb").string();
    auto scene = run_facet({"render", "--scene", missing_scene, "--size", "8x8"});
    CHECK(scene.code == 2);
    CHECK(scene.err.find("facet render: cannot load scene: ") == 0);
    CHECK(scene.err.find(missing_scene) != std::string::npos);

    // A directory and a text file are not models either.
    test::write_text(dir / "notes.txt", "hello");
    for (const auto& bad : {dir.string(), (dir / "notes.txt").string()}) {
        auto r = run_facet({"render", "--scene", bad, "--size", "8x8"});
        CHECK_MESSAGE(r.code == 2, bad);
        CHECK(r.err.find("cannot load scene") != std::string::npos);
    }

    const std::string missing_pipeline = (dir / "nope.json").string();
    for (const char* command : {"render", "view"}) {
        auto r = run_facet({command, "--pipeline", missing_pipeline});
        CHECK(r.code == 2);
        CHECK(r.err.find(std::string("facet ") + command + ": cannot use pipeline '" +
                         missing_pipeline + "'") == 0);
        CHECK(r.err.find("E001") != std::string::npos);
    }
    auto g = run_facet({"graph", missing_pipeline});
    CHECK(g.code == 2);
    CHECK(g.err.find(missing_pipeline) != std::string::npos);
}
