// `facet render` with several models: the --out rule, the list file, what a bad entry does, and
// that a batch writes exactly the images separate runs write.
#include <sys/wait.h>

#include <cstdio>
#include <functional>
#include <sstream>

#include <doctest/doctest.h>

#include "app/errors.h"
#include "app/render_batch.h"
#include "tests/app/app_test_support.h"

namespace fs = std::filesystem;
using namespace facet;

namespace {

// One triangle facing +Z with the given base colour, its buffer embedded (no other files).
void write_triangle(const fs::path& p, const char* rgba) {
    test::write_text(p,
                     std::string(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1},"material":0}]}],
"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[)") +
                         rgba + R"(],"metallicFactor":0}}],
"buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":36}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"}]})");
}

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const app::CliError& e) {
        CHECK(e.exit_code == 2);
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("the --out rule: one model a file, several a folder or a pattern") {
    using app::BatchEntry;
    const std::vector<BatchEntry> one = {{"a/helmet.gltf", "--scene #1"}};
    const std::vector<BatchEntry> two = {{"m/helmet.gltf", "--scene #1"},
                                         {"n/Box.glb", "list.txt:2"}};
    CHECK(app::batch_outputs(one, std::nullopt) == std::vector<fs::path>{"out/frame.png"});
    CHECK(app::batch_outputs(one, "x.png") == std::vector<fs::path>{"x.png"});
    CHECK(app::batch_outputs(two, std::nullopt) ==
          std::vector<fs::path>{"out/helmet.png", "out/Box.png"});
    CHECK(app::batch_outputs(two, "renders") ==
          std::vector<fs::path>{"renders/helmet.png", "renders/Box.png"});
    CHECK(app::batch_outputs(two, "r/{index}_{dir}_{name}.png") ==
          std::vector<fs::path>{"r/1_m_helmet.png", "r/2_n_Box.png"});
    CHECK(message_of([&] { app::batch_outputs(two, "x.png"); }) ==
          "--out x.png: 2 models would overwrite one file; give a folder or a pattern with "
          "{name}, {dir} or {index} (e.g. --out out/{name}.png)");
    const std::vector<BatchEntry> same = {{"a/scene.gltf", "--scene #1"},
                                          {"b/scene.gltf", "l.txt:7"}};
    CHECK(message_of([&] { app::batch_outputs(same, "out"); }) ==
          "--out out/{name}.png: --scene #1 and l.txt:7 would both write out/scene.png (use {dir} "
          "or {index} in the pattern)");
    CHECK(app::batch_outputs(same, "out/{dir}.png") ==
          std::vector<fs::path>{"out/a.png", "out/b.png"});
    CHECK(message_of([&] { app::batch_outputs(one, "frame.jpg"); }) ==
          "--out frame.jpg: the frame is written as PNG; name it *.png");
}

TEST_CASE("--scene-list: comments, blank lines, paths relative to the list; a missing entry names "
          "LIST:LINE") {
    const fs::path dir = test::temp_dir("batch-list");
    fs::create_directories(dir / "models");
    write_triangle(dir / "models" / "red.gltf", "1,0,0,1");
    const fs::path list = dir / "list.txt";
    test::write_text(list, "# two models\n\n  models/red.gltf  \n" +
                               (dir / "models" / "red.gltf").string() + "\n");
    const auto entries = app::collect_batch({}, list.string());
    REQUIRE(entries.size() == 2);
    CHECK(entries[0].path == (dir / "models" / "red.gltf").string());
    CHECK(entries[0].origin == list.string() + ":3");
    CHECK(entries[1].origin == list.string() + ":4");

    test::write_text(list, "models/red.gltf\nmodels/gren.gltf\n");
    CHECK(message_of([&] { app::collect_batch({}, list.string()); }) ==
          list.string() + ":2: model 'models/gren.gltf' not found (looked for " +
              (dir / "models" / "gren.gltf").string() +
              "; relative paths start at the list's folder)");
    test::write_text(list, "# nothing\n\n");
    CHECK(message_of([&] { app::collect_batch({}, list.string()); }) ==
          "--scene-list " + list.string() +
              ": no models in the file (one path per line; '#' starts a comment)");
    CHECK(message_of([&] { app::collect_batch({}, (dir / "none.txt").string()); }) ==
          "--scene-list " + (dir / "none.txt").string() + ": cannot read the file");

    // Through the CLI: exit 2 before anything renders.
    test::use_test_context();
    test::write_text(list, "models/red.gltf\nmodels/gren.gltf\n");
    const auto r = test::run_facet({"render", "--scene-list", list.string(), "--size", "32x24",
                                    "--out", (dir / "out").string()});
    CHECK(r.code == 2);
    CHECK(r.err.find(list.string() + ":2: model 'models/gren.gltf' not found") !=
          std::string::npos);
    CHECK(r.out.empty());
    CHECK(!fs::exists(dir / "out"));
}

TEST_CASE("a batch writes the same images as separate renders, one line per file") {
    test::GlErrorGuard guard;
    test::use_test_context();
    const fs::path dir = test::temp_dir("batch-same");
    write_triangle(dir / "red.gltf", "1,0,0,1");
    write_triangle(dir / "green.gltf", "0,1,0,1");
    const std::vector<std::string> size = {"--size", "48x32"};
    auto render = [&](std::vector<std::string> args) {
        args.insert(args.begin(), "render");
        args.insert(args.end(), size.begin(), size.end());
        return test::run_facet(args);
    };
    for (const char* m : {"red", "green"}) {
        const auto r = render({"--scene", (dir / (std::string(m) + ".gltf")).string(), "--out",
                               (dir / "single" / (std::string(m) + ".png")).string()});
        REQUIRE_MESSAGE(r.code == 0, r.err);
    }
    // red, green, red again: the third must not remember the second.
    const auto b = render({"--scene", (dir / "red.gltf").string(), "--scene",
                           (dir / "green.gltf").string(), "--scene", (dir / "red.gltf").string(),
                           "--out", (dir / "batch" / "{index}_{name}.png").string()});
    REQUIRE_MESSAGE(b.code == 0, b.err);
    CHECK(b.out == "wrote " + (dir / "batch" / "1_red.png").string() + "\nwrote " +
                       (dir / "batch" / "2_green.png").string() + "\nwrote " +
                       (dir / "batch" / "3_red.png").string() + "\n");
    const std::pair<const char*, const char*> same[] = {{"single/red.png", "batch/1_red.png"},
                                                        {"single/green.png", "batch/2_green.png"},
                                                        {"single/red.png", "batch/3_red.png"}};
    for (const auto& [a, c] : same) {
        INFO(a << " vs " << c);
        CHECK(test::read_text(dir / a) == test::read_text(dir / c));  // byte for byte
    }
    // The triangles really differ (the check above is not comparing two blank frames).
    const Image red = load_image(dir / "batch" / "1_red.png", 3),
                green = load_image(dir / "batch" / "2_green.png", 3);
    const std::size_t centre = (16 * 48 + 24) * 3;
    CHECK(int(red.u8[centre]) > int(red.u8[centre + 1]) + 40);
    CHECK(int(green.u8[centre + 1]) > int(green.u8[centre]) + 40);
}

TEST_CASE("a model that exists but does not load is skipped: the others are written, then exit 2 "
          "names it") {
    test::GlErrorGuard guard;
    test::use_test_context();
    const fs::path dir = test::temp_dir("batch-bad");
    write_triangle(dir / "red.gltf", "1,0,0,1");
    test::write_text(dir / "broken.gltf", "{\"asset\": ");
    write_triangle(dir / "blue.gltf", "0,0,1,1");
    const fs::path list = dir / "models.txt";
    test::write_text(list, "red.gltf\nbroken.gltf\nblue.gltf\n");
    const auto r = test::run_facet({"render", "--scene-list", list.string(), "--size", "32x24",
                                    "--out", (dir / "out").string()});
    CHECK(r.code == 2);
    CHECK(r.out == "wrote " + (dir / "out" / "red.png").string() + "\nwrote " +
                       (dir / "out" / "blue.png").string() + "\n");
    CHECK(r.err.find("1 of 3 models could not be rendered (the others were written)") !=
          std::string::npos);
    CHECK(r.err.find(list.string() + ":2: cannot load scene: ") != std::string::npos);
    CHECK(!fs::exists(dir / "out" / "broken.png"));
}

TEST_CASE("batch with a shared model: DamagedHelmet after another model renders as it does alone") {
    const auto helmet = test::asset_or_skip("damaged_helmet/glTF/DamagedHelmet.gltf");
    if (helmet.empty()) return;
    test::GlErrorGuard guard;
    test::use_test_context();
    const fs::path dir = test::temp_dir("batch-helmet");
    write_triangle(dir / "red.gltf", "1,0,0,1");
    auto alone = test::run_facet({"render", "--scene", helmet.string(), "--size", "96x72", "--out",
                                  (dir / "alone.png").string()});
    REQUIRE_MESSAGE(alone.code == 0, alone.err);
    auto batch =
        test::run_facet({"render", "--scene", (dir / "red.gltf").string(), "--scene",
                         helmet.string(), "--size", "96x72", "--out", (dir / "b").string()});
    REQUIRE_MESSAGE(batch.code == 0, batch.err);
    CHECK(test::read_text(dir / "alone.png") == test::read_text(dir / "b" / "DamagedHelmet.png"));
}

TEST_CASE(
    "the facet binary: its own context (created while the first model loads) renders a batch") {
    // In-process tests share the fixture's context; this runs the real process, whose context
    // comes from a helper thread and must be moved to the rendering thread.
    // Under ASan this process once reported two "indirect leaks" in a driver module unloaded at
    // exit: memory the driver's globals held, seen after the driver was gone. The binary now pins
    // the driver in sanitizer builds (core/gl/driver_pin.h), and the case runs there too.
    const fs::path binary = fs::path(FACET_TEST_BIN_DIR) / "facet";
    REQUIRE_MESSAGE(fs::exists(binary), binary.string() << " is not built");
    const fs::path dir = test::temp_dir("batch-process");
    write_triangle(dir / "red.gltf", "1,0,0,1");
    write_triangle(dir / "green.gltf", "0,1,0,1");
    // Built with a stream: GCC 12 flags "'" + std::string with a false -Wrestrict.
    std::ostringstream cmd_text;
    cmd_text << "'" << binary.string() << "' render --scene '" << (dir / "red.gltf").string()
             << "' --scene '" << (dir / "green.gltf").string() << "' --size 48x32 --out '"
             << (dir / "out").string() << "' 2>&1";
    const std::string cmd = cmd_text.str();
    FILE* pipe = popen(cmd.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::string text;
    char buf[4096];
    while (std::fgets(buf, sizeof(buf), pipe))
        text += buf;
    const int status = pclose(pipe);
    INFO(text);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    const Image red = load_image(dir / "out" / "red.png", 3),
                green = load_image(dir / "out" / "green.png", 3);
    const std::size_t centre = (16 * 48 + 24) * 3;
    CHECK(int(red.u8[centre]) > int(red.u8[centre + 1]) + 40);
    CHECK(int(green.u8[centre + 1]) > int(green.u8[centre]) + 40);
    // The batch reports each model's time (docs/bench/ttfi.md reads these lines).
    CHECK(text.find("render 1/2 " + (dir / "red.gltf").string() + ": ") != std::string::npos);
    CHECK(text.find("render 2/2 " + (dir / "green.gltf").string() + ": ") != std::string::npos);
}
