#pragma once
// The compiled graph: ordered pass instances, resources with lifetimes, the memory plan, and
// exports (text, Graphviz dot, plan.json). Deterministic: the same input gives the same bytes.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "graph/params.h"
#include "graph/pass_registry.h"
#include "graph/resource.h"

namespace facet::graph {

enum class LoadOp { DontCare, Clear, Load };
enum class StoreOp { Store, DontCare };

struct SlotBinding {
    std::string slot;
    // Indices into CompiledGraph::resources. Arrays may hold 0..N; a single slot holds 1, or 0
    // when the input is missing and the slot's fallback applies.
    std::vector<int> resources;
    bool fallback = false;  // optional input with nothing producing it
    // Outputs only: attachment actions (one per resource).
    LoadOp load = LoadOp::DontCare;
    StoreOp store = StoreOp::Store;
    glm::vec4 clear_color{0.0f};
    float clear_depth = 1.0f;
};

struct CompiledPass {
    std::string name;       // instance name: "probe[1]" or "forward"
    std::string base_name;  // "probe"
    std::string type_name;  // "ProbeDepth"
    const PassType* type = nullptr;
    int instance = -1;   // index within a repeat, -1 if not repeated
    std::string repeat;  // the set a repeated pass runs over ("" if not repeated); the host's
                         // element for this instance is PassContext::element()
    const RepeatSet* repeat_set = nullptr;  // its registration, when the registry has one
    int file_index = 0;                     // position of its pass in the file
    ParamSet params;
    bool side_effect = false;
    std::vector<SlotBinding> inputs, outputs;
    // Scratch textures of the type (PassType::scratch) the plan allocated, by name: one
    // resource each, alive during this pass only. Attached ones carry their clear.
    std::vector<SlotBinding> scratch;
    std::string pointer;  // "/passes/3"

    const SlotBinding* input(std::string_view slot) const;
    const SlotBinding* output(std::string_view slot) const;
};

struct CompiledResource {
    std::string name;  // "hdr", "probe_map[0]"
    ResolvedDesc desc;
    bool persistent = false;
    bool imported = false;
    int first = -1, last = -1;  // first and last use (index into CompiledGraph::passes)
    int physical = -1;          // index into CompiledGraph::physical; -1 for imported
    // An element of an array written by a repeated pass (`x[]`): its first layer in the
    // physical texture that holds every element (k × its own layers); -1 otherwise.
    int layer = -1;
    // A mip level of a resource with several ("bloom.mip[2]"): its level in the physical
    // texture, which holds the whole chain; `desc` is this level's own size, one level. -1
    // otherwise.
    int level = -1;
    bool scratch = false;  // a pass's scratch texture ("pass/name"): lives during that pass only
    // History: on "x.prev" (previous = true) the resource whose end-of-frame value the executor
    // copies into it for the next frame (x's final version); on that resource, "x.prev". -1
    // otherwise. Both are persistent (own textures, never aliased).
    int history = -1;
    bool previous = false;
    std::vector<int> writers, readers;  // pass indices, in order
};

// A GL texture, or a GL buffer when desc.buffer (one per buffer resource: buffers are small and
// never aliased, with textures or with each other).
struct PhysicalTexture {
    ResolvedDesc desc;  // with every mip level
    // Resources sharing it: disjoint lifetimes, or the levels of one resource (at once).
    std::vector<int> resources;
    bool persistent = false;
    bool history = false;  // holds a history resource or its previous frame
};

struct CulledPass {
    std::string name;
    std::string reason;  // "disabled", "nothing it writes (x) reaches the output 'ldr'", ...
    std::string type_name;
    int file_index = -1;  // position of its pass in the file
    // What it would have read and written (resource names as bound: "hdr", "probe_map[]",
    // "probe_map[1]"), for the exports. Culled resources appear only here.
    std::vector<std::string> reads, writes;
};

struct CompileOptions {
    Extent screen{1280, 720};
    // The sets a pass may `"repeat"` over, by name, with their element counts: the host
    // registers them (e.g. the scene objects of some kind); the graph knows only
    // names and counts.
    std::map<std::string, int, std::less<>> repeat_sets;
    CompileOptions& with_set(std::string name, int count) {
        repeat_sets[std::move(name)] = count;
        return *this;
    }
    bool cull = true;                // debug switch: false keeps every enabled pass
    bool alias = true;               // debug switch: false gives every transient its own texture
    bool poison_transients = false;  // executor fills transients with NaN/magenta on acquire
};

struct CompiledGraph {
    std::string pipeline_name, file;
    CompileOptions options;
    std::vector<CompiledPass> passes;  // execution order
    std::vector<CulledPass> culled;
    std::vector<CompiledResource> resources;
    std::vector<PhysicalTexture> physical;
    int output = -1;                    // resource index of the pipeline's output
    std::uint64_t bytes_aliased = 0;    // transient bytes with the memory plan
    std::uint64_t bytes_unaliased = 0;  // transient bytes if each resource had its own texture
    std::uint64_t bytes_persistent = 0;
    std::uint64_t bytes_history = 0;  // of bytes_persistent: history textures (two per history)
    std::uint64_t bytes_buffers = 0;  // every buffer resource's GL buffer (in none of the above)

    // -1 if none; a resource with mip levels ("bloom") gives its level 0 ("bloom.mip[0]").
    int find_resource(std::string_view name) const;
    int find_pass(std::string_view name) const;
};

std::string plan_to_text(const CompiledGraph& g);
std::string plan_to_dot(const CompiledGraph& g);
std::string plan_to_json(const CompiledGraph& g);  // pretty, stable key order

}  // namespace facet::graph
