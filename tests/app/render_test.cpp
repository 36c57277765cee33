// `facet render` and `facet graph` end to end, in-process, on the tests' headless context.
#include <algorithm>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "graph/registry_docs.h"
#include "passes/registry.h"
#include "tests/app/app_test_support.h"

using namespace facet;
using test::run_facet;

namespace {

Image render_to(const std::filesystem::path& out, std::vector<std::string> extra = {}) {
    test::use_test_context();
    std::vector<std::string> args = {"render", "--size", "64x48", "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    auto r = run_facet(args);
    REQUIRE_MESSAGE(r.code == 0, r.err);
    CHECK(r.out.find("wrote " + out.string() + "\n") != std::string::npos);
    return load_image(out, 3);
}

double luminance(const Image& img, std::size_t i) {
    const auto* p = &img.u8[i * 3];
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

}  // namespace

TEST_CASE("render writes the PNG it names, at the size asked for") {
    test::GlErrorGuard guard;
    const auto dir = test::temp_dir("app-render");
    const auto out = dir / "sub" / "frame.png";  // missing folders are created
    test::use_test_context();
    auto r = run_facet({"render", "--size", "64x48", "--out", out.string()});
    REQUIRE_MESSAGE(r.code == 0, r.err);
    CHECK(r.out == "wrote " + out.string() + "\n");  // one line per file written
    const Image img = load_image(out);
    CHECK(img.width == 64);
    CHECK(img.height == 48);
    // The built-in scene is lit: not a blank image.
    const double mean = test::mean_luminance(load_image(out, 3));
    CHECK(mean > 10.0);
    CHECK(mean < 245.0);
}

TEST_CASE("--disable shadow removes the shadows: no pixel darker, the ground brighter") {
    test::GlErrorGuard guard;
    const auto dir = test::temp_dir("app-shadow");
    const Image with = render_to(dir / "with.png");
    const Image without = render_to(dir / "without.png", {"--disable", "shadow"});
    REQUIRE(with.pixel_count() == without.pixel_count());
    std::size_t brighter = 0;
    double darkest = 0.0;
    for (std::size_t i = 0; i < with.pixel_count(); ++i) {
        const double d = luminance(without, i) - luminance(with, i);
        darkest = std::min(darkest, d);
        if (d > 8.0) ++brighter;
    }
    // Shadowing only ever removes light.
    CHECK(darkest > -1.5);
    // Both default lights cast shadows on the ground: a visible share of the image lightens.
    CHECK(brighter > with.pixel_count() / 50);
    CHECK(test::mean_luminance(without) > test::mean_luminance(with) + 1.0);
}

TEST_CASE("--set changes the frame without touching the file") {
    test::GlErrorGuard guard;
    const auto dir = test::temp_dir("app-set");
    const auto pipeline = test::source_root() / "pipelines" / "forward.json";
    const std::string before = test::read_text(pipeline);
    const Image base = render_to(dir / "base.png");
    const Image bright = render_to(dir / "bright.png", {"--set", "tonemap.exposure=4"});
    CHECK(test::mean_luminance(bright) > test::mean_luminance(base) + 10.0);
    CHECK(test::read_text(pipeline) == before);
}

TEST_CASE("bad --set and --disable: exit 2 with the compiler's message") {
    test::use_test_context();
    struct Case {
        std::string set;
        std::vector<std::string> expect;  // substrings of stderr
    };
    const std::vector<Case> cases = {
        {"nosuchpass.exposure=1", {"E031", "nosuchpass"}},
        {"tonemap.exposre=1", {"exposre", "exposure"}},       // unknown param, did you mean
        {"tonemap.exposure=bright", {"exposure", "bright"}},  // wrong type
        {"tonemap.exposure=-5", {"exposure", "-5"}},          // out of range
        {"tonemap.operator=sepia", {"operator", "sepia"}},    // not an enum choice
        {"tonemap", {"E030"}},                                // no '='
    };
    for (const auto& c : cases) {
        auto r = run_facet({"render", "--size", "8x8", "--out",
                            (test::temp_dir("app-badset") / "x.png").string(), "--set", c.set});
        CHECK_MESSAGE(r.code == 2, c.set << "\n" << r.err);
        CHECK(r.out.empty());
        CHECK(r.err.find("facet render: cannot use pipeline") == 0);
        for (const auto& e : c.expect)
            CHECK_MESSAGE(r.err.find(e) != std::string::npos, c.set << ": " << r.err);
    }
    auto d = run_facet({"render", "--size", "8x8", "--disable", "shadw"});
    CHECK(d.code == 2);
    CHECK(d.err.find("E031") != std::string::npos);
    CHECK(d.err.find("shadow") != std::string::npos);  // did you mean
}

TEST_CASE("a pipeline with several errors: exit 2 and every diagnostic on stderr") {
    const auto dir = test::temp_dir("app-badpipe");
    auto j =
        nlohmann::json::parse(test::read_text(test::source_root() / "pipelines" / "forward.json"));
    j["passes"][0]["type"] = "ShadowDeph";            // unknown type
    j["passes"][1]["name"] = j["passes"][2]["name"];  // duplicate name
    const auto file = dir / "bad.json";
    test::write_text(file, j.dump(2));
    for (const char* command : {"render", "graph"}) {
        auto r = command == std::string("render")
                     ? run_facet({"render", "--pipeline", file.string()})
                     : run_facet({"graph", file.string()});
        CHECK(r.code == 2);
        CHECK(r.err.find("pipeline '" + file.string() + "' does not compile") != std::string::npos);
        CHECK(r.err.find("E010") != std::string::npos);
        CHECK(r.err.find("E011") != std::string::npos);
        CHECK(r.err.find("ShadowDepth") != std::string::npos);  // did you mean
    }
    test::write_text(file, "{\"pipeline\": \"x\",\n  \"passes\": [ }");
    auto malformed = run_facet({"render", "--pipeline", file.string()});
    CHECK(malformed.code == 2);
    CHECK(malformed.err.find("E001") != std::string::npos);
    CHECK(malformed.err.find(file.string() + ":2:") != std::string::npos);  // line:column
}

TEST_CASE("--stats writes the timing report; --dump writes the attachments and a manifest") {
    test::GlErrorGuard guard;
    const auto dir = test::temp_dir("app-stats");
    test::use_test_context();
    auto r =
        run_facet({"render", "--size", "32x24", "--frames", "3", "--out", (dir / "f.png").string(),
                   "--stats", (dir / "stats.json").string(), "--dump", (dir / "dump").string()});
    REQUIRE_MESSAGE(r.code == 0, r.err);
    CHECK(r.out.find("wrote " + (dir / "stats.json").string()) != std::string::npos);
    auto stats = nlohmann::json::parse(test::read_text(dir / "stats.json"));
    CHECK(stats.contains("passes"));
    CHECK(stats["passes"].size() >= 3);
    CHECK(std::filesystem::exists(dir / "dump" / "manifest.json"));
    // Every line of output names a file that exists.
    std::istringstream lines(r.out);
    std::string line;
    int files = 0;
    while (std::getline(lines, line)) {
        REQUIRE(line.rfind("wrote ", 0) == 0);
        CHECK_MESSAGE(std::filesystem::exists(line.substr(6)), line);
        ++files;
    }
    CHECK(files >= 4);

    auto unknown = run_facet(
        {"render", "--size", "8x8", "--dump", (dir / "d2").string(), "--dump-pass", "tonemapp"});
    CHECK(unknown.code == 2);
    CHECK(unknown.err.find("did you mean 'tonemap'") != std::string::npos);
}

TEST_CASE("--light replaces the scene's lights; --orbit moves the camera") {
    test::GlErrorGuard guard;
    const auto dir = test::temp_dir("app-light");
    const Image base = render_to(dir / "base.png");
    const Image dim = render_to(dir / "dim.png", {"--light", "0,60,0.3"});
    CHECK(test::mean_luminance(dim) < test::mean_luminance(base) - 5.0);
    const Image orbit = render_to(dir / "orbit.png", {"--orbit", "180,60,3"});
    CHECK(orbit.u8 != base.u8);
    auto bad_camera = run_facet({"render", "--size", "8x8", "--camera", "5"});
    CHECK(bad_camera.code == 2);
    CHECK(bad_camera.err.find("--camera 5: the scene has 1 camera(s): 0..0") != std::string::npos);
}

TEST_CASE("graph prints the plan and writes dot and plan.json; --params lists declared params") {
    const auto dir = test::temp_dir("app-graph");
    const auto pipeline = (test::source_root() / "pipelines" / "forward.json").string();
    auto r = run_facet({"graph", pipeline, "--lights", "3", "--size", "320x200", "--dot",
                        (dir / "p.dot").string(), "--json", (dir / "p.json").string()});
    REQUIRE_MESSAGE(r.code == 0, r.err);
    CHECK(r.out.find("shadow[2]") != std::string::npos);
    CHECK(r.out.find("wrote " + (dir / "p.dot").string()) != std::string::npos);
    CHECK(test::read_text(dir / "p.dot").find("digraph") != std::string::npos);
    CHECK(nlohmann::json::parse(test::read_text(dir / "p.json")).is_object());

    auto zero = run_facet({"graph", pipeline, "--lights", "0"});
    CHECK(zero.code == 0);
    CHECK(zero.out.find("shadow[0]") == std::string::npos);

    auto dot = run_facet({"graph", pipeline, "--dot", "-"});
    CHECK(dot.out.find("digraph") == 0);  // only the dot on stdout

    auto md = run_facet({"graph", "--params", "--markdown"});
    CHECK(md.code == 0);
    CHECK(md.out == graph::registry_to_markdown(passes::builtin_registry()));
    CHECK(run_facet({"graph", pipeline, "--markdown"}).code == 2);

    auto params = run_facet({"graph", "--params"});
    CHECK(params.code == 0);
    for (const char* s : {"ShadowDepth", "PBRForward", "Tonemap", "exposure", "resolution"})
        CHECK_MESSAGE(params.out.find(s) != std::string::npos, s);
}

TEST_CASE("a TAA pipeline renders 16 accumulated frames unless --frames says otherwise") {
    test::GlErrorGuard guard;
    const auto dir = test::temp_dir("app-taa-frames");
    const std::string taa = (test::source_root() / "pipelines" / "taa.json").string();
    const Image by_default = render_to(dir / "default.png", {"--pipeline", taa});
    const Image sixteen = render_to(dir / "16.png", {"--pipeline", taa, "--frames", "16"});
    const Image one = render_to(dir / "1.png", {"--pipeline", taa, "--frames", "1"});
    REQUIRE(by_default.u8.size() == sixteen.u8.size());
    CHECK(by_default.u8 == sixteen.u8);  // the same jitter sequence, the same accumulation
    CHECK(by_default.u8 != one.u8);      // one jittered frame is not the converged image
    // A pipeline without TAA still renders one frame: --frames 1 gives the same bytes.
    CHECK(render_to(dir / "plain.png").u8 == render_to(dir / "plain1.png", {"--frames", "1"}).u8);
}
