// Every GL texture, buffer and framebuffer alive while a shipped pipeline runs is one the
// executor accounts for (Executor::gl_objects(): the plan's physical textures and buffers, the
// views it made of them, its framebuffers): no pass allocates its own (the light blocks are the
// receivers' scratch buffers). Counted by asking GL itself (glIs* over the name
// space, tests/stability/gl_census.h), so a private allocation shows up whichever way it is
// made. The scene's textures and meshes are the host's: uploaded before the first count.
#include <algorithm>
#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "passes/light_block.h"
#include "passes/registry.h"
#include "tests/passes/ibl_test_support.h"
#include "tests/passes/test_scene.h"
#include "tests/stability/gl_census.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> pipeline_files() {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(fs::path(FACET_SOURCE_ROOT) / "pipelines"))
        if (e.path().extension() == ".json") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

// Runs `g` for two frames over `scene` and checks GL's own count of live objects against the
// executor's account: equal while it runs, back to the start once it is gone.
void check_census(const graph::CompiledGraph& g, Scene scene, graph::Extent size) {
    const Camera cam = scene.cameras[0];
    auto tf = test::make_frame(std::move(scene), cam, size);  // the host's uploads
    glFinish();
    const test::GlCensus before = test::gl_census();
    {
        graph::Executor ex;
        ex.set_plan(g, &tf->scene);
        for (int frame = 0; frame < 2; ++frame)
            ex.execute(tf->frame);
        glFinish();
        const test::GlCensus during = test::gl_census();
        const graph::GlObjectAccount account = ex.gl_objects();
        INFO("before: " << before.text());
        INFO("during: " << during.text());
        INFO("executor: " << account.textures << " textures (" << g.physical.size()
                          << " physical in the plan), " << account.views << " views, "
                          << account.framebuffers << " framebuffers");
        int physical_buffers = 0;
        for (const auto& ph : g.physical)
            physical_buffers += ph.desc.buffer ? 1 : 0;
        CHECK(account.textures + account.buffers == int(g.physical.size()));
        CHECK(account.buffers == physical_buffers);
        CHECK(during.textures - before.textures == account.textures + account.views);
        CHECK(during.framebuffers - before.framebuffers == account.framebuffers);
        CHECK(during.renderbuffers == before.renderbuffers);
        CHECK(during.buffers - before.buffers == account.buffers);
    }
    const test::GlCensus after = test::gl_census();
    CHECK(after.textures == before.textures);
    CHECK(after.framebuffers == before.framebuffers);
    CHECK(after.buffers == before.buffers);
}

}  // namespace

TEST_CASE("Every shipped pipeline: the GL textures, buffers and framebuffers alive are the "
          "executor's account of its plan, and none outlive it") {
    test::GlErrorGuard guard;
    test::use_temp_cache("object-census");
    const graph::Extent size{48, 36};
    for (const fs::path& file : pipeline_files()) {
        CAPTURE(file.filename().string());
        std::vector<graph::Diagnostic> diags;
        auto desc = graph::load_pipeline(file.string(), diags);
        REQUIRE_MESSAGE(desc, graph::format_all(diags));
        // Small IBL bakes (as tests/passes/pipelines_test.cpp): the count does not depend on them.
        std::vector<std::string> prefilters;
        for (const auto& p : desc->passes)
            if (p.type == "SpecularPrefilter") prefilters.push_back(p.name);
        for (const auto& name : prefilters)
            REQUIRE(graph::apply_set(*desc, passes::builtin_registry(), name + ".size=32").empty());
        graph::CompileOptions opt;
        opt.screen = size;
        opt.with_set("shadow_lights", 2)
            .with_set("point_shadow_lights", 0)
            .with_set("transmissive_scene", 0)
            .with_set("sheen_scene", 0);
        const Scene lit = make_default_scene();
        opt.with_set(passes::kLightRecordsSet, int(passes::light_records(&lit).size()));
        auto compiled = graph::compile(*desc, passes::builtin_registry(), opt);
        REQUIRE_MESSAGE(compiled.ok(), graph::format_all(compiled.diagnostics));
        const graph::CompiledGraph& g = *compiled.graph;

        check_census(g, make_default_scene(), size);
    }
}

// PBRForward's sheen albedo table is plan memory too (a persistent scratch of the sheen_scene
// set): with a sheen material it is one more physical texture of the plan, not a private one.
TEST_CASE("A scene with a sheen material: the sheen table is a texture of the plan") {
    test::GlErrorGuard guard;
    test::use_temp_cache("object-census-sheen");
    const graph::Extent size{48, 36};
    std::vector<graph::Diagnostic> diags;
    auto desc = graph::load_pipeline(
        (fs::path(FACET_SOURCE_ROOT) / "pipelines/forward.json").string(), diags);
    REQUIRE_MESSAGE(desc, graph::format_all(diags));
    Scene scene = make_default_scene();
    REQUIRE(!scene.materials.empty());
    scene.materials[0].sheen_color = glm::vec3(0.8f, 0.2f, 0.2f);
    scene.materials[0].sheen_roughness = 0.5f;
    graph::CompileOptions opt;
    opt.screen = size;
    opt.repeat_sets = passes::builtin_registry().set_sizes(&scene);
    REQUIRE(opt.repeat_sets.at("sheen_scene") == 1);
    auto compiled = graph::compile(*desc, passes::builtin_registry(), opt);
    REQUIRE_MESSAGE(compiled.ok(), graph::format_all(compiled.diagnostics));
    const graph::CompiledGraph& g = *compiled.graph;
    const int lut = g.find_resource("forward/sheen_lut");
    REQUIRE(lut >= 0);
    CHECK(g.resources[std::size_t(lut)].persistent);

    check_census(g, std::move(scene), size);
}
