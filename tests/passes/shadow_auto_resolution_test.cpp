// ShadowDepth / PointShadowDepth `resolution_mode: auto`: the maps follow the output size (the
// next power of two of its larger side, a cube face half that), so a 320×180 render does not
// allocate 2048² maps. Compiled only (no GL): the plan's resources and its memory report.
#include <doctest/doctest.h>

#include "core/build_paths.h"
#include "core/scene/default_scene.h"
#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "passes/registry.h"

using namespace facet;

namespace {

struct Compiled {
    int map = 0, cube = 0;  // shadow_map[0] and point_shadow_map[0] sides
    std::uint64_t bytes = 0;
};

Compiled compile_at(graph::Extent screen, bool automatic) {
    std::vector<graph::Diagnostic> diags;
    auto desc =
        graph::load_pipeline(std::string(FACET_SOURCE_ROOT) + "/pipelines/forward.json", diags);
    REQUIRE(desc);
    const auto& registry = passes::builtin_registry();
    if (automatic)
        for (const char* set : {"shadow.resolution_mode=auto", "point_shadow.resolution_mode=auto"})
            REQUIRE(graph::apply_set(*desc, registry, set).empty());
    Scene scene = make_default_scene();  // two shadowed directional lights
    Light point;
    point.type = LightType::Point;
    point.position = {0.0f, 2.0f, 0.0f};
    scene.lights.push_back(point);
    graph::CompileOptions options;
    options.screen = screen;
    options.repeat_sets = registry.set_sizes(&scene);
    const auto result = graph::compile(*desc, registry, options);
    for (const auto& d : result.diagnostics)
        MESSAGE(d.message);
    REQUIRE(result.ok());
    const graph::CompiledGraph& g = *result.graph;
    Compiled c;
    const int m = g.find_resource("shadow_map[0]");
    REQUIRE(m >= 0);
    c.map = g.resources[std::size_t(m)].desc.width;
    CHECK(g.resources[std::size_t(m)].desc.height == c.map);
    for (const auto& r : g.resources)
        if (r.desc.cube && r.name.find("[0]") != std::string::npos) c.cube = r.desc.width;
    c.bytes = g.bytes_aliased + g.bytes_persistent;
    return c;
}

}  // namespace

TEST_CASE("shadow resolution auto: 320x180 gets 512² maps and 256² cube faces, 1280x720 2048² and "
          "1024²") {
    const Compiled small = compile_at({320, 180}, true);
    const Compiled large = compile_at({1280, 720}, true);
    CHECK(small.map == 512);
    CHECK(small.cube == 256);
    CHECK(large.map == 2048);
    CHECK(large.cube == 1024);
    // The fixed default is what the shipped pipelines always had, at any output size.
    const Compiled fixed_small = compile_at({320, 180}, false);
    const Compiled fixed_large = compile_at({1280, 720}, false);
    CHECK(fixed_small.map == 2048);
    CHECK(fixed_large.map == 2048);
    CHECK(fixed_small.cube == 512);
    // The memory report: two 2048² depth32f maps are 32 MiB; at 320×180 auto keeps them at 2 MiB.
    const std::uint64_t maps_fixed = 2ull * 2048 * 2048 * 4 + 6ull * 512 * 512 * 4;
    const std::uint64_t maps_auto_small = 2ull * 512 * 512 * 4 + 6ull * 256 * 256 * 4;
    MESSAGE("plan bytes at 320x180: fixed " << fixed_small.bytes << ", auto " << small.bytes
                                            << "; at 1280x720: fixed " << fixed_large.bytes
                                            << ", auto " << large.bytes);
    CHECK(fixed_small.bytes - small.bytes == maps_fixed - maps_auto_small);
    CHECK(small.bytes < fixed_small.bytes / 4);
}
