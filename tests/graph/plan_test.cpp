// Plan exports (text, dot, plan.json): deterministic and complete; the generated reference docs.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "graph/registry_docs.h"
#include "tests/graph/test_util.h"

using namespace facet::graph;
using namespace facet::graph::test;

TEST_CASE("plan: the same input gives byte-identical text, dot and json") {
    const CompiledGraph a = compile_ok(kExamplePipeline);
    const CompiledGraph b = compile_ok(kExamplePipeline);
    CHECK(plan_to_text(a) == plan_to_text(b));
    CHECK(plan_to_dot(a) == plan_to_dot(b));
    CHECK(plan_to_json(a) == plan_to_json(b));
    // ... and a different scene gives a different plan.
    CHECK(plan_to_text(compile_ok(kExamplePipeline, options_with(3))) != plan_to_text(a));
}

TEST_CASE("plan_to_text: order, culled passes, lifetimes, physical slots, bytes") {
    const std::string t = plan_to_text(compile_ok(kExamplePipeline));
    CHECK(t.find("pipeline 'forward' (test.json)\n") == 0);
    CHECK(t.find("screen 1280x720, sets shadow_lights 2; cull on, alias on, poison off\n") !=
          std::string::npos);
    CHECK(t.find("order (5 passes):\n  0   shadow[0]  ShadowDepth  shadow_lights #0\n") !=
          std::string::npos);
    CHECK(t.find("        out depth: shadow_map[0]  load=clear(1) store=store\n") !=
          std::string::npos);
    CHECK(t.find("        in  environment: (fallback: black)\n") != std::string::npos);
    CHECK(t.find("        out color: hdr_ms  load=clear(0.25,0.5,0.75,1) store=store\n") !=
          std::string::npos);
    CHECK(t.find("        out depth: depth_ms  load=clear(1) store=dont_care\n") !=
          std::string::npos);
    CHECK(t.find("culled (1):\n  debug  disabled\n") != std::string::npos);
    CHECK(t.find("  hdr_ms         [2, 3]    #0          1280x720 rgba16f x4   29491200\n") !=
          std::string::npos);
    CHECK(t.find(
              "  ldr            [4, 4]    #3          1280x720 rgba8        3686400  (output)\n") !=
          std::string::npos);
    // The shadow maps are the two layers of one texture.
    CHECK(t.find("  shadow_map[1]  [1, 2]    #4 layer 1  2048x2048 depth32f    16777216\n") !=
          std::string::npos);
    CHECK(t.find("memory: 88850432 bytes (84.7 MiB) with aliasing, 88850432 bytes (84.7 MiB) "
                 "without; 5 textures "
                 "for 6 transient resources; persistent 0 bytes (0.0 MiB)\n") != std::string::npos);
}

TEST_CASE("plan_to_dot: passes and resources as nodes, culled grey, labelled edges") {
    const std::string d = plan_to_dot(compile_ok(kExamplePipeline));
    CHECK(d.find("digraph \"forward\" {") == 0);
    CHECK(d.find("\"p:forward\" [shape=box") != std::string::npos);
    CHECK(
        d.find(
            "\"r:hdr_ms\" [shape=ellipse, label=\"hdr_ms\\n1280x720 rgba16f x4\\n[2, 3] #0\"];") !=
        std::string::npos);
    CHECK(d.find("\"r:ldr\" [shape=ellipse, peripheries=2") != std::string::npos);
    CHECK(d.find("\"r:hdr_ms\" -> \"p:resolve\" [label=\"read src\"];") != std::string::npos);
    CHECK(d.find("\"p:resolve\" -> \"r:hdr\" [label=\"write dst\"];") != std::string::npos);
    // The disabled debug view: grey, with its would-be edges, and the array it reads.
    CHECK(
        d.find("\"p:debug\" [shape=box, style=\"rounded,filled,dashed\", fillcolor=\"#e0e0e0\"") !=
        std::string::npos);
    CHECK(d.find("label=\"debug\\nDebugView\\n(disabled)\"") != std::string::npos);
    CHECK(d.find("\"r:shadow_map[]\" [shape=ellipse, style=dashed") != std::string::npos);
    CHECK(d.find("\"r:hdr\" -> \"p:debug\" [label=\"read\", color=\"#a0a0a0\"") !=
          std::string::npos);
    CHECK(d.find("\"p:debug\" -> \"r:ldr\" [label=\"write\"") != std::string::npos);
    CHECK(d.back() == '\n');
}

TEST_CASE("plan_to_json: a complete, parseable plan") {
    const CompiledGraph g = compile_ok(kExamplePipeline);
    const auto j = nlohmann::json::parse(plan_to_json(g));
    CHECK(j["pipeline"] == "forward");
    CHECK(j["options"]["screen"] == nlohmann::json::array({1280, 720}));
    CHECK(j["options"]["repeat_sets"]["shadow_lights"] == 2);
    REQUIRE(j["passes"].size() == 5);
    CHECK(j["passes"][1]["name"] == "shadow[1]");
    CHECK(j["passes"][1]["repeat"] == "shadow_lights");
    CHECK(j["passes"][1]["params"]["resolution"] == 2048);
    CHECK(j["passes"][2]["inputs"][0]["resources"] ==
          nlohmann::json::array({"shadow_map[0]", "shadow_map[1]"}));
    CHECK(j["passes"][2]["inputs"][1]["fallback"] == true);
    CHECK(j["passes"][2]["outputs"][0]["load"] == "clear");
    CHECK(j["passes"][2]["outputs"][0]["clear_color"] ==
          nlohmann::json::array({0.25, 0.5, 0.75, 1.0}));
    CHECK(j["passes"][2]["outputs"][1]["store"] == "dont_care");
    CHECK(j["passes"][4]["params"]["exposure"] == 1.0);
    CHECK(j["culled"][0]["name"] == "debug");
    CHECK(j["culled"][0]["reason"] == "disabled");
    REQUIRE(j["resources"].size() == 6);
    CHECK(j["resources"][2]["name"] == "hdr_ms");
    CHECK(j["resources"][2]["samples"] == 4);
    CHECK(j["resources"][2]["first"] == 2);
    CHECK(j["resources"][2]["last"] == 3);
    CHECK(j["resources"][2]["writers"] == nlohmann::json::array({"forward"}));
    CHECK(j["physical"].size() == 5);  // the two shadow maps share one array texture
    CHECK(j["output"] == "ldr");
    CHECK(j["memory"]["bytes_aliased"] == g.bytes_aliased);
}

TEST_CASE("registry_to_markdown: a section per type with slots and params tables") {
    const std::string md = registry_to_markdown(test_registry());
    CHECK(md.find("### Blend\n\nmixes up to three inputs\n") == 0);  // sorted by name
    CHECK(md.find("### ShadowDepth\n") != std::string::npos);
    CHECK(md.find("| `depth` | output | depth | attachment | single | yes | no | clear |  |") !=
          std::string::npos);
    CHECK(md.find("| `resolution` | int | `2048` | 16..16384 | test param |") != std::string::npos);
    CHECK(md.find("| `operator` | enum | `aces` | one of aces, reinhard, khronos_neutral | test "
                  "param |") != std::string::npos);
    CHECK(md.find("| `shadow_maps` | input | depth | sampled | single | no | yes | fallback: no "
                  "shadow |  |") != std::string::npos);
    CHECK(md.find("### Readback\n\ncopies a texture to the CPU\n\nSide effect: never culled.\n") !=
          std::string::npos);
    CHECK(registry_to_markdown(test_registry()) == md);
    const std::string errors = errors_to_markdown();
    CHECK(
        errors.find("| E012 | `unknown-slot` | a pass binds a slot its type does not declare |") !=
        std::string::npos);
    CHECK(errors.find("| E029 | `array-mismatch` |") != std::string::npos);
}
