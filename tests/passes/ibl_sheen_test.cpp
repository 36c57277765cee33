// SheenPrefilter (the Charlie-filtered environment of KHR_materials_sheen) and the sheen's
// split-sum IBL term that PBRForward reads from it: a constant environment filters to itself at
// every sheen roughness; a sheen sphere under a uniform white sky reflects exactly what the
// analytic form says, sheenColor × E(n·v, roughness) + base × (1 − E) with E the sheen's
// directional albedo (passes/sheen_lut.h, integrated on the CPU), and never above 1 + 2 %; the
// shipped IBL pipelines bake the Charlie cube only for a scene with a sheen.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "passes/registry.h"
#include "passes/sheen_lut.h"
#include "tests/passes/ibl_test_support.h"
#include "tests/passes/test_scene.h"

using namespace facet;

namespace {

constexpr int kSheenSize = 32, kSheenLevels = 6;  // 32² .. 1² (mips)

struct SheenCube {
    std::unique_ptr<test::PassHarness> pass;
    graph::TextureView view;
};

SheenCube sheen_cube(const test::IblChain& chain, int samples = 64) {
    SheenCube c;
    c.pass = std::make_unique<test::PassHarness>("SheenPrefilter");
    c.pass->set("size", kSheenSize);
    c.pass->set("levels", kSheenLevels);
    c.pass->set("samples", samples);
    c.pass->set("no_cache", true);
    c.pass->input("environment", chain.env_view);
    graph::ResolvedDesc d{graph::Format::RGBA16F, kSheenSize, kSheenSize, 1, 6};
    d.mips = kSheenLevels;  // a sheen roughness per mip level
    c.view = c.pass->output("prefiltered", d);
    graph::FrameData frame;
    c.pass->run(frame);
    return c;
}

// The sphere's radiance (r) per pixel and its n·v there (−1 off the sphere), IBL only.
struct Sphere {
    std::vector<float> r, ndotv;
    bool finite = true;
};

Sphere render(const test::IblChain& chain, const graph::TextureView* sheen, const Material& mat) {
    const Camera cam = test::look_camera({0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f, 40.0f);
    const graph::Extent size{48, 48};
    Scene scene;
    scene.source = "<sheen furnace sphere>";
    test::add_object(scene, make_uv_sphere(1.0f, 96, 48), mat, glm::mat4(1.0f));
    auto frame = test::make_frame(std::move(scene), cam, size);
    test::PassHarness forward("PBRForward");
    forward.input("irradiance", chain.irradiance_view);
    forward.input("prefiltered", chain.prefiltered_view);
    forward.input("brdf_lut", chain.lut_view);
    if (sheen) forward.input("sheen_prefiltered", *sheen);
    const auto& color =
        forward.output("color", {graph::Format::RGBA32F, size.width, size.height, 1, 1});
    forward.output("depth", {graph::Format::Depth32F, size.width, size.height, 1, 1});
    forward.run(frame->frame);
    const std::vector<float> px = test::read_rgba(color);
    Sphere s;
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const test::Ray ray = test::pixel_ray(*frame, x, y);
            const float b = glm::dot(ray.origin, ray.dir);
            const float disc = b * b - (glm::dot(ray.origin, ray.origin) - 1.0f);
            const std::size_t k = (std::size_t(y) * std::size_t(size.width) + std::size_t(x)) * 4;
            s.finite = s.finite && std::isfinite(px[k]) && std::isfinite(px[k + 1]) &&
                       std::isfinite(px[k + 2]);
            // Pixels whose centre is well inside the silhouette (edge pixels mix the background).
            if (disc <= 0.05f) {
                s.r.push_back(-1.0f);
                s.ndotv.push_back(-1.0f);
                continue;
            }
            const glm::vec3 hit = ray.origin + ray.dir * (-b - std::sqrt(disc));
            s.r.push_back(px[k]);
            s.ndotv.push_back(glm::dot(glm::normalize(hit), -ray.dir));
        }
    return s;
}

}  // namespace

TEST_CASE("SheenPrefilter: a constant environment gives that constant at every sheen roughness") {
    test::GlErrorGuard guard;
    test::use_temp_cache("ibl-sheen-constant");
    test::IblChain chain("", "uniform", {});
    chain.run();
    const std::vector<float> env = test::read_layers(chain.env_view);
    const float value = env[0];
    REQUIRE(value > 0.0f);
    const SheenCube cube = sheen_cube(chain);
    for (int level = 0; level < kSheenLevels; ++level) {
        const std::vector<float> px = test::read_level(cube.view, level);
        float lo = 1e30f, hi = -1e30f;
        for (std::size_t i = 0; i < px.size() / 4; ++i)
            for (int c = 0; c < 3; ++c) {
                const float v = px[i * 4 + std::size_t(c)];
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        std::printf("SheenPrefilter of a constant %.4f, level %d: [%.4f, %.4f]\n", value, level, lo,
                    hi);
        CAPTURE(level);
        // Half floats: 1 part in 1024.
        CHECK(lo >= value * (1.0f - 2e-3f));
        CHECK(hi <= value * (1.0f + 2e-3f));
    }
}

TEST_CASE("Sheen IBL with the Charlie cube: a uniform sky gives sheenColor x E + base x (1 - E), "
          "never above 1 + 2 %") {
    test::GlErrorGuard guard;
    test::use_temp_cache("ibl-sheen-furnace");
    test::IblChain chain("", "uniform", {});
    chain.run();
    const float sky = test::read_layers(chain.env_view)[0];
    const SheenCube cube = sheen_cube(chain);

    for (const float r : {0.0f, 0.3f, 0.6f, 1.0f}) {
        CAPTURE(r);
        // A grey rough dielectric, alone and with a white sheen.
        Material base = test::flat_material(glm::vec3(0.5f), 0.0f, 0.8f);
        Material velvet = base;
        velvet.sheen_color = glm::vec3(1.0f);
        velvet.sheen_roughness = r;
        const Sphere without = render(chain, &cube.view, base);
        const Sphere with = render(chain, &cube.view, velvet);
        CHECK(without.finite);
        CHECK(with.finite);
        float worst = 0.0f, max_px = 0.0f, max_e = 0.0f;
        int pixels = 0;
        for (std::size_t i = 0; i < with.r.size(); ++i) {
            if (with.r[i] < 0.0f) continue;
            // The sphere's normals are interpolated over 96 × 48 facets: n·v is exact to ~1e-3.
            const float e = passes::sheen::albedo(with.ndotv[i], r);
            const float expected = sky * e + without.r[i] * (1.0f - e);
            worst = std::max(worst, std::abs(with.r[i] - expected) / sky);
            max_px = std::max(max_px, with.r[i] / sky);
            max_e = std::max(max_e, e);
            ++pixels;
        }
        std::printf("sheen IBL furnace r %.1f: %d px, worst |got - analytic| %.4f of the sky, max "
                    "%.4f, max E %.4f\n",
                    r, pixels, worst, max_px, max_e);
        CHECK(pixels > 500);
        // The 32 × 32 table is bilinear in (n·v, roughness): 1 % of the sky at the grazing rim.
        CHECK(worst <= 0.01f);
        CHECK(max_px <= 1.02f);
    }
}

TEST_CASE("Sheen IBL: the draw reads the Charlie cube (a sky differs from the GGX stand-in; a "
          "uniform sky does not)") {
    test::GlErrorGuard guard;
    test::use_temp_cache("ibl-sheen-fallback");
    Material velvet = test::flat_material(glm::vec3(0.5f), 0.0f, 0.8f);
    velvet.sheen_color = glm::vec3(0.9f, 0.6f, 0.3f);
    velvet.sheen_roughness = 0.5f;
    for (const char* env : {"uniform", "sky"}) {
        CAPTURE(env);
        test::IblChain chain("", env, {});
        chain.run();
        const SheenCube cube = sheen_cube(chain);
        const Sphere a = render(chain, &cube.view, velvet);
        const Sphere b = render(chain, nullptr, velvet);
        float worst = 0.0f;
        for (std::size_t i = 0; i < a.r.size(); ++i)
            if (a.r[i] >= 0.0f) worst = std::max(worst, std::abs(a.r[i] - b.r[i]));
        std::printf("sheen IBL, %s sky: Charlie cube vs GGX stand-in, max |diff| %.4f\n", env,
                    worst);
        if (std::string(env) == "uniform")
            CHECK(worst <= 2e-3f);
        else
            CHECK(worst > 0.01f);
    }
}

TEST_CASE("The shipped IBL pipelines bake the Charlie cube only for a scene with a sheen") {
    for (const char* file : {"forward_ibl.json", "viewer.json"}) {
        CAPTURE(file);
        std::vector<graph::Diagnostic> diags;
        auto desc =
            graph::load_pipeline(std::string(FACET_SOURCE_ROOT) + "/pipelines/" + file, diags);
        REQUIRE(desc);
        for (int sheen : {0, 1}) {
            CAPTURE(sheen);
            graph::CompileOptions opt;
            opt.screen = {320, 240};
            opt.with_set("shadow_lights", 1)
                .with_set("point_shadow_lights", 0)
                .with_set("transmissive_scene", 0)
                .with_set("sheen_scene", sheen);
            auto result = graph::compile(*desc, passes::builtin_registry(), opt);
            REQUIRE_MESSAGE(result.ok(), graph::format_all(result.diagnostics));
            bool bakes = false, cube = false, read = false;
            for (const auto& p : result.graph->passes) {
                bakes = bakes || p.type->name == "SheenPrefilter";
                if (p.type->name == "PBRForward")
                    for (const auto& in : p.inputs)
                        read = read || (in.slot == "sheen_prefiltered" && !in.resources.empty());
            }
            for (const auto& r : result.graph->resources)
                cube = cube || r.name == "sheen_cube" || r.name.rfind("sheen_cube.mip[", 0) == 0;
            CHECK(bakes == (sheen == 1));
            CHECK(cube == (sheen == 1));
            CHECK(read == (sheen == 1));
        }
    }
    // The set follows the scene's materials.
    Scene plain;
    plain.materials.push_back(test::flat_material(glm::vec3(0.5f), 0.0f, 0.5f));
    CHECK(passes::builtin_registry().set_sizes(&plain).at("sheen_scene") == 0);
    plain.materials.back().sheen_color = glm::vec3(0.2f);
    CHECK(passes::builtin_registry().set_sizes(&plain).at("sheen_scene") == 1);
}
