// What a model without a camera or lights of its own looks like by default: the framing view
// refitted to the output's aspect (app/scene_loader.h), and the neutral studio environment
// with the key + fill lights (app/environment_setup.h), which --env none, --env FILE,
// --pipeline and --light each keep out.
#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>

#include "app/desc_edit.h"
#include "app/environment_setup.h"
#include "app/scene_loader.h"
#include "core/scene/framing.h"
#include "tests/app/app_test_support.h"
#include "tests/support/tolerance.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

// An OBJ box of the given size centred at the origin: no camera, no lights.
fs::path write_box(const fs::path& dir, const std::string& name, glm::vec3 size) {
    const glm::vec3 h = size * 0.5f;
    std::string obj;
    for (int i = 0; i < 8; ++i)
        obj += "v " + std::to_string((i & 1) ? h.x : -h.x) + " " +
               std::to_string((i & 2) ? h.y : -h.y) + " " + std::to_string((i & 4) ? h.z : -h.z) +
               "\n";
    // Faces wound outwards (1-based corners: bit 0 = +x, bit 1 = +y, bit 2 = +z).
    obj += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    const fs::path p = dir / (name + ".obj");
    test::write_text(p, obj);
    return p;
}

app::SceneSetup setup_for(const fs::path& model) {
    app::SceneSetup s;
    s.path = model.string();
    return s;
}

// The largest |NDC| of the scene's instance-box corners on each axis.
glm::vec2 reach(const Scene& scene, const Camera& cam, float aspect) {
    const glm::mat4 vp = cam.projection(aspect) * cam.view();
    glm::vec2 m(0.0f);
    for (const auto& p : framing_points(scene)) {
        const glm::vec4 c = vp * glm::vec4(p, 1.0f);
        m = glm::max(m, glm::abs(glm::vec2(c) / c.w));
    }
    return m;
}

app::PipelineSetup pipeline_of(const std::vector<std::string>& args) {
    app::CommandSpec spec;
    spec.name = "t";
    spec.synopsis = {"t"};
    app::add_scene_options(spec.options);
    app::add_pipeline_options(spec.options);
    return app::pipeline_setup_from(app::parse_args(spec, args));
}

// Columns and rows whose pixels differ from the top-left corner's (the background) by more
// than 24/255 in some channel: the model's extent in the image, [first, last] each.
struct PixelBox {
    int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
};
PixelBox model_pixels(const Image& img) {
    PixelBox b;
    const std::uint8_t* bg = &img.u8[0];
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p =
                &img.u8[(std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * 3];
            bool differs = false;
            for (int c = 0; c < 3; ++c)
                differs = differs || std::abs(int(p[c]) - int(bg[c])) > 24;
            if (!differs) continue;
            b.x0 = std::min(b.x0, x);
            b.x1 = std::max(b.x1, x);
            b.y0 = std::min(b.y0, y);
            b.y1 = std::max(b.y1, y);
        }
    return b;
}

}  // namespace

TEST_CASE("default view: a file without a camera is framed for the output's aspect") {
    const fs::path dir = test::temp_dir("default-view");
    const fs::path rod = write_box(dir, "rod", {10.0f, 0.2f, 0.2f});
    const fs::path tower = write_box(dir, "tower", {0.3f, 6.0f, 0.3f});
    for (const fs::path& model : {rod, tower}) {
        const Scene scene = app::load_scene(setup_for(model));
        REQUIRE(scene.uses_default_camera);
        for (float aspect : {16.0f / 9.0f, 1.0f, 9.0f / 16.0f}) {
            CAPTURE(model.string());
            CAPTURE(aspect);
            const glm::vec2 m =
                reach(scene, app::choose_camera(scene, setup_for(model), aspect), aspect);
            CHECK(m.x <= 0.85f + 1e-5f);
            CHECK(m.y <= 0.85f + 1e-5f);
            CHECK_ABS(std::max(m.x, m.y), 0.85, 1e-5);
        }
    }
    // --orbit YAW,PITCH: the same fit from that direction; with DIST: bounding-sphere radii.
    const Scene scene = app::load_scene(setup_for(rod));
    app::SceneSetup orbit = setup_for(rod);
    orbit.orbit = app::OrbitArg{90.0f, 10.0f, std::nullopt};
    const Camera side = app::choose_camera(scene, orbit, 1.0f);
    CHECK_ABS(glm::degrees(std::atan2(-side.forward().x, -side.forward().z)), 90.0, 1e-3);
    CHECK_ABS(std::max(reach(scene, side, 1.0f).x, reach(scene, side, 1.0f).y), 0.85, 1e-5);
    orbit.orbit->distance_radii = 3.0f;
    const Camera far = app::choose_camera(scene, orbit, 1.0f);
    CHECK_REL(glm::length(far.position - scene.bounds.center()), 3.0 * scene.bounds.radius(), 1e-5);
    // --camera 0 on a file without cameras is the framing view too, not an error.
    app::SceneSetup first = setup_for(rod);
    first.camera = 0;
    CHECK_ABS(std::max(reach(scene, app::choose_camera(scene, first, 2.0f), 2.0f).x,
                       reach(scene, app::choose_camera(scene, first, 2.0f), 2.0f).y),
              0.85, 1e-5);
    // The built-in scene keeps its own camera (the pipeline reference images depend on it).
    const Scene builtin = app::load_scene(app::SceneSetup{});
    CHECK_FALSE(builtin.uses_default_camera);
    CHECK(app::choose_camera(builtin, app::SceneSetup{}, 1.0f).name == "default");
}

TEST_CASE("default view: the rod fills the rendered width to the margin at 16:9 and 1:1") {
    test::use_test_context();
    test::GlErrorGuard guard;
    const fs::path dir = test::temp_dir("default-view-render");
    const fs::path rod = write_box(dir, "rod", {10.0f, 0.2f, 0.2f});
    for (const auto& [w, h] : {std::pair{160, 90}, std::pair{96, 96}}) {
        CAPTURE(w);
        const fs::path out = dir / ("rod" + std::to_string(w) + ".png");
        const auto r =
            test::run_facet({"render", "--scene", rod.string(), "--env", "none", "--size",
                             std::to_string(w) + "x" + std::to_string(h), "--out", out.string()});
        REQUIRE_MESSAGE(r.code == 0, r.err);
        const PixelBox b = model_pixels(load_image(out, 3));
        // The corners reach 0.85 of the half-width: pixels 0.075 w .. 0.925 w, within a pixel
        // or two (edge pixels the key light leaves dark may not pass the threshold).
        CHECK(b.x0 >= int(0.075 * w) - 1);
        CHECK(b.x0 <= int(0.075 * w) + 2);
        CHECK(b.x1 <= int(std::ceil(0.925 * w)) + 1);
        CHECK(b.x1 >= int(0.925 * w) - 2);
        CHECK(b.y0 > 0);
        CHECK(b.y1 < h - 1);
    }
}

TEST_CASE("default lighting: the neutral environment unless --env, --pipeline or --light says "
          "otherwise") {
    const fs::path dir = test::temp_dir("default-light");
    const fs::path box = write_box(dir, "box", {1.0f, 1.0f, 1.0f});
    const Scene scene = app::load_scene(setup_for(box));
    REQUIRE(scene.uses_default_lights);
    REQUIRE(scene.lights.size() == 2);  // key + fill, kept with the environment

    app::PipelineSetup p = pipeline_of({"--scene", box.string()});
    CHECK(app::choose_default_environment(p, setup_for(box), scene));
    CHECK(p.env == std::optional<std::string>("neutral"));
    CHECK(fs::path(p.path).filename() == "forward_ibl.json");

    app::PipelineSetup off = pipeline_of({"--scene", box.string(), "--env", "none"});
    CHECK(off.env_off);
    CHECK_FALSE(off.env);
    CHECK(fs::path(off.path).filename() == "forward.json");
    CHECK_FALSE(app::choose_default_environment(off, setup_for(box), scene));
    CHECK(fs::path(off.path).filename() == "forward.json");

    app::PipelineSetup sky = pipeline_of({"--env", "sky"});
    CHECK_FALSE(app::choose_default_environment(sky, setup_for(box), scene));
    CHECK(sky.env == std::optional<std::string>("sky"));

    const std::string forward = (test::source_root() / "pipelines/forward.json").string();
    app::PipelineSetup given = pipeline_of({"--pipeline", forward});
    CHECK_FALSE(app::choose_default_environment(given, setup_for(box), scene));
    CHECK(given.path == forward);

    app::SceneSetup lit = setup_for(box);
    lit.lights.push_back({0.0f, 45.0f, 3.0f, glm::vec3(1.0f)});
    const Scene lit_scene = app::load_scene(lit);
    CHECK_FALSE(lit_scene.uses_default_lights);
    app::PipelineSetup with_light = pipeline_of({});
    CHECK_FALSE(app::choose_default_environment(with_light, lit, lit_scene));

    // The built-in scene's lights are its own design: no environment.
    app::PipelineSetup builtin = pipeline_of({});
    CHECK_FALSE(app::choose_default_environment(builtin, app::SceneSetup{}, app::load_scene({})));
}

TEST_CASE("default lighting: rendered, the studio shows behind the model and lights it") {
    test::use_test_context();
    test::GlErrorGuard guard;
    const fs::path dir = test::temp_dir("default-light-render");
    const fs::path box = write_box(dir, "box", {1.0f, 1.0f, 1.0f});
    const auto render = [&](const std::string& name, std::vector<std::string> extra) {
        std::vector<std::string> args = {"render", "--scene", box.string(),         "--size",
                                         "64x36",  "--out",   (dir / name).string()};
        args.insert(args.end(), extra.begin(), extra.end());
        const auto r = test::run_facet(args);
        REQUIRE_MESSAGE(r.code == 0, r.err);
        return load_image(dir / name, 3);
    };
    const Image studio = render("studio.png", {});
    const Image none = render("none.png", {"--env", "none"});
    // Top-left: background. The studio's grey (0.45..0.70 linear above the horizon) against the
    // constant clear colour of pipelines/forward.json.
    const auto grey = [](const Image& img, std::size_t i) {
        return (int(img.u8[i * 3]) + img.u8[i * 3 + 1] + img.u8[i * 3 + 2]) / 3;
    };
    CHECK(grey(studio, 0) > 150);
    CHECK(grey(none, 0) < 80);
    // Neutral: no hue in the background.
    CHECK(std::abs(int(studio.u8[0]) - int(studio.u8[1])) <= 1);
    CHECK(std::abs(int(studio.u8[0]) - int(studio.u8[2])) <= 1);
    // The model itself (the centre pixel) gets more light with the environment than without.
    const std::size_t centre = std::size_t(18 * 64 + 32);
    CHECK(grey(studio, centre) > grey(none, centre) + 10);
}

TEST_CASE("default lighting: the neutral environment's small bake sizes come and go with it") {
    std::vector<graph::Diagnostic> diags;
    auto desc =
        graph::load_pipeline((test::source_root() / "pipelines/forward_ibl.json").string(), diags);
    REQUIRE(desc);
    const auto param = [&](const char* type, const char* name) -> nlohmann::json {
        const int i = app::find_pass_of_type(*desc, type);
        REQUIRE(i >= 0);
        const auto& params = desc->passes[std::size_t(i)].params;
        const auto it = params.find(name);
        return it == params.end() ? nlohmann::json() : it->second.value;
    };
    std::string message;
    REQUIRE(app::apply_environment(*desc, std::string("neutral"), false, message));
    CHECK(param("EnvironmentCubemap", "procedural") == "neutral");
    CHECK(param("EnvironmentCubemap", "size") == 64);
    CHECK(param("DiffuseIrradiance", "size") == 16);
    CHECK(param("SpecularPrefilter", "size") == 32);
    CHECK(param("SpecularPrefilter", "samples") == 64);
    // Another environment (the viewer's panel) gets the type defaults back, not the small sizes.
    REQUIRE(app::apply_environment(*desc, std::string("sky"), false, message));
    CHECK(param("EnvironmentCubemap", "procedural") == "sky");
    CHECK(param("EnvironmentCubemap", "size").is_null());
    CHECK(param("DiffuseIrradiance", "size").is_null());
    CHECK(param("SpecularPrefilter", "size").is_null());
    CHECK(param("SpecularPrefilter", "samples").is_null());
}
