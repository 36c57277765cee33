// The Host's headless loop: hot reload of the pipeline file (a good edit is used by the next
// frame; a broken one keeps the last good pipeline and reports why), resize and light edits.
#include <chrono>
#include <cstdlib>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "app/errors.h"
#include "app/host.h"
#include "tests/app/app_test_support.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

// Writes the file and moves its mtime forward, so the change is seen even on file systems
// with coarse timestamps.
void rewrite(const std::filesystem::path& p, const std::string& text) {
    const auto before = std::filesystem::last_write_time(p);
    test::write_text(p, text);
    std::filesystem::last_write_time(p, before + std::chrono::seconds(2));
}

nlohmann::json forward_json() {
    return nlohmann::json::parse(
        test::read_text(test::source_root() / "pipelines" / "forward.json"));
}

void set_exposure(nlohmann::json& j, double exposure) {
    for (auto& p : j["passes"])
        if (p["type"] == "Tonemap") p["params"]["exposure"] = exposure;
}

app::HostConfig small_config(const std::filesystem::path& pipeline) {
    app::HostConfig c;
    c.pipeline.path = pipeline.string();
    c.screen = {48, 32};
    return c;
}

}  // namespace

TEST_CASE("hot reload: an edit is used by the next frame; a broken file keeps the last good plan") {
    test::GlErrorGuard guard;
    const auto dir = test::temp_dir("app-reload");
    const auto file = dir / "pipeline.json";
    auto j = forward_json();
    test::write_text(file, j.dump(2));

    app::Host host(small_config(file));
    host.start_gpu();
    CHECK_FALSE(host.reload_if_changed());  // nothing changed yet
    host.render_frame();
    const Image first = host.output_image();
    CHECK(first.width == 48);

    // 1. A good edit: brighter exposure, picked up by the poll, used by the next frame.
    set_exposure(j, 4.0);
    rewrite(file, j.dump(2));
    CHECK(host.reload_if_changed());
    CHECK(host.errors().empty());
    CHECK(host.reload_count() == 1);
    host.render_frame();
    const Image brighter = host.output_image();
    CHECK(test::mean_luminance(brighter) > test::mean_luminance(first) + 10.0);

    // 2. Malformed JSON: the error names the file and line; frames still use the last good plan.
    rewrite(file, "{\n  \"pipeline\": \"forward\",\n  \"passes\": [ oops ]\n}\n");
    CHECK(host.reload_if_changed());
    REQUIRE(host.errors().size() >= 1);
    CHECK(host.errors().front().message.find("E001") != std::string::npos);
    CHECK(host.errors().front().file == file.string());
    CHECK(host.errors().front().line == 3);
    host.render_frame();
    CHECK(host.output_image().u8 == brighter.u8);

    // 3. Valid JSON that does not compile (unknown pass type): same, with the compiler's code.
    auto broken = j;
    broken["passes"][3]["type"] = "Tonemapp";
    rewrite(file, broken.dump(2));
    CHECK(host.reload_if_changed());
    REQUIRE_FALSE(host.errors().empty());
    CHECK(host.errors().front().message.find("E010") != std::string::npos);
    CHECK(host.errors().front().message.find("Tonemap") != std::string::npos);
    host.render_frame();
    CHECK(host.output_image().u8 == brighter.u8);
    CHECK(host.reload_count() == 1);

    // 4. Fixed again: errors clear and the fix is used.
    set_exposure(j, 1.0);
    rewrite(file, j.dump(2));
    CHECK(host.reload_if_changed());
    CHECK(host.errors().empty());
    host.render_frame();
    CHECK(host.output_image().u8 == first.u8);
}

TEST_CASE("command-line edits survive a reload; panel edits recompile; resize follows the window") {
    test::GlErrorGuard guard;
    const auto dir = test::temp_dir("app-reload-set");
    const auto file = dir / "pipeline.json";
    auto j = forward_json();
    test::write_text(file, j.dump(2));
    auto config = small_config(file);
    config.pipeline.disables = {"shadow"};
    app::Host host(config);
    host.start_gpu();
    CHECK(host.plan().find_pass("shadow[0]") < 0);
    rewrite(file, j.dump(4));  // same content, new bytes
    CHECK(host.reload_if_changed());
    CHECK(host.errors().empty());
    CHECK(host.plan().find_pass("shadow[0]") < 0);  // --disable re-applied

    // The panel enables the pass again: the desc edit compiles into the plan.
    for (auto& p : host.desc().passes)
        if (p.name == "shadow") p.enabled = true;
    CHECK(host.recompile());
    CHECK(host.plan().find_pass("shadow[1]") >= 0);

    // Adding a shadow-casting light adds a ShadowDepth instance.
    host.scene().lights.push_back(light_from_angles(0.0f, 45.0f, 1.0f));
    host.lights_changed();
    CHECK(host.plan().find_pass("shadow[2]") >= 0);
    host.render_frame();

    host.resize({40, 30});
    host.render_frame();
    const Image small = host.output_image();
    CHECK(small.width == 40);
    CHECK(small.height == 30);

    // Save writes the edited pipeline; it loads back to the same plan.
    const auto saved = dir / "saved.json";
    host.save_pipeline(saved);
    auto c2 = small_config(saved);
    c2.screen = {40, 30};
    app::Host again(c2);
    CHECK(again.plan().passes.size() + 1 == host.plan().passes.size());  // 2 lights, not 3
}

TEST_CASE("a Host refuses bad input with exit code 2 before touching the GPU") {
    auto config = small_config(test::source_root() / "pipelines" / "forward.json");
    config.pipeline.sets = {"tonemap.exposure=-1", "nosuch.x=1"};
    try {
        app::Host host(config);
        FAIL("expected CliError");
    } catch (const app::CliError& e) {
        CHECK(e.exit_code == 2);
        CHECK(e.details.size() == 2);  // every bad --set reported, not only the first
    }
}

TEST_CASE("hot reload of shaders: a shader edit is used, a broken shader keeps the last good one") {
    test::GlErrorGuard guard;
    // A private Facet root (FACET_ROOT) with a copy of the shaders, so the test can edit them.
    const auto root = test::temp_dir("app-shader-reload");
    std::filesystem::copy(test::source_root() / "shaders", root / "shaders",
                          std::filesystem::copy_options::recursive);
    std::filesystem::create_directories(root / "pipelines");
    std::filesystem::copy_file(test::source_root() / "pipelines" / "forward.json",
                               root / "pipelines" / "forward.json");
    ::setenv("FACET_ROOT", root.string().c_str(), 1);
    struct Unset {
        ~Unset() { ::unsetenv("FACET_ROOT"); }
    } unset;

    app::Host host(small_config(root / "pipelines" / "forward.json"));
    host.start_gpu();
    const auto frag = root / "shaders" / "tonemap" / "tonemap.frag";
    bool watched = false;
    for (const auto& f : host.executor().watched_files())
        watched |= std::filesystem::equivalent(f, frag);
    REQUIRE_MESSAGE(watched, "the tonemap shader is not among the watched files");
    host.render_frame();
    const Image original = host.output_image();
    const std::string source = test::read_text(frag);

    // A working edit: invert the output. The next frame shows it.
    std::string inverted = source;
    const auto pos = inverted.find("void main()");
    REQUIRE(pos != std::string::npos);
    inverted.replace(pos, 11, "void main_original()");
    inverted += "\nvoid main() { main_original(); o_color.rgb = vec3(1.0) - o_color.rgb; }\n";
    rewrite(frag, inverted);
    CHECK(host.reload_if_changed());
    CHECK_MESSAGE(host.errors().empty(),
                  (host.errors().empty() ? "" : host.errors().front().message));
    host.render_frame();
    const Image negative = host.output_image();
    REQUIRE(negative.u8.size() == original.u8.size());
    CHECK(negative.u8[0] == 255 - original.u8[0]);
    // The inversion is the last operation before the 8-bit store, so each channel is 255 − c
    // or one code off at a rounding tie: the means differ by at most 1 code (was epsilon(0.02),
    // about ±5 codes at these values).
    CHECK_ABS(test::mean_luminance(negative), 255.0 - test::mean_luminance(original), 1.0);

    // A broken shader: the error names the file and line; the inverted pipeline keeps running.
    std::string broken = inverted;
    broken.insert(broken.find("void main_original()"), "this is not glsl;\n");
    rewrite(frag, broken);
    CHECK(host.reload_if_changed());
    REQUIRE_FALSE(host.errors().empty());
    CHECK(host.errors().front().message.find("tonemap.frag") != std::string::npos);
    CHECK_MESSAGE(host.errors().front().line > 0, host.errors().front().message);
    CHECK(host.errors().front().file.find("tonemap.frag") != std::string::npos);
    host.render_frame();
    CHECK(host.output_image().u8 == negative.u8);

    rewrite(frag, source);
    CHECK(host.reload_if_changed());
    CHECK(host.errors().empty());
    host.render_frame();
    CHECK(host.output_image().u8 == original.u8);
}
