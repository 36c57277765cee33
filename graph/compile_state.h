#pragma once
// The compiler's working state, shared by its phases (one file each):
//   compile_bind.cpp      check passes (names, types, repeat, slots, params) and expand them
//   compile_versions.cpp  resource versions (who reads which write) and dependency edges
//   compile_describe.cpp  resource descriptions, kind/sample checks, the output, unused ones
//   compile_order.cpp     topological order, cycles, culling
//   compile_memory.cpp    the CompiledGraph: bindings, lifetimes, load/store, aliasing, bytes
// Indices: desc pass = position in the file; instance = expanded pass in file order (a repeated
// pass contributes its instances at its own position); logical = a named resource ("hdr",
// "probe_map[1]"); version = a logical split where a pass reads and writes it ("ldr", "ldr@2").
// Compile runs on every edit, so the state is kept in a few flat arrays (elements, accesses,
// edges) rather than many small vectors, all allocated from one arena (compiler.cpp) that is
// dropped as a whole: allocation dominated the first version's time.
#include <memory_resource>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "graph/compiler.h"
#include "graph/errors.h"

namespace facet::graph::detail {

using Arena = std::pmr::memory_resource;
template <typename T> using Vec = std::pmr::vector<T>;
struct StrHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};
struct StrEq {
    using is_transparent = void;
    bool operator()(std::string_view a, std::string_view b) const { return a == b; }
};
// Keyed by name; find() takes any string type (no temporary strings).
template <typename V> using StrMap = std::pmr::unordered_map<std::pmr::string, V, StrHash, StrEq>;
using StrSet = std::pmr::unordered_set<std::pmr::string, StrHash, StrEq>;

struct Bind {
    const SlotDecl* slot = nullptr;
    const SlotRef* ref = nullptr;  // null: not bound in the file (or rejected)
    int first = 0, count = 0;      // its elements in CompileState::elem_logical / elem_version
    bool fallback = false;         // optional input with nothing producing it
};

struct Instance {
    explicit Instance(Arena* a) : inputs(a), outputs(a) {}
    int desc = 0;
    int instance = -1;  // index within a repeat
    std::string name;   // "probe[1]"
    const PassType* type = nullptr;
    bool side_effect = false;
    Vec<Bind> inputs, outputs;  // one per declared slot, in declaration order
};

struct DescPassInfo {
    explicit DescPassInfo(Arena* a) : refs(a), keys(a) {}
    const PassType* type = nullptr;  // null: unknown type (reported)
    ParamSet params;                 // checked, defaults filled in
    bool side_effect = false;
    bool expand = false;  // enabled, known type, valid repeat
    // Per slot of the type: the file's binding (null when unbound or rejected) and its key
    // ("x" or "x[]").
    Vec<const SlotRef*> refs;
    Vec<std::pmr::string> keys;
};

struct Access {
    int inst;
    int bind;  // index into the instance's inputs or outputs
    int elem;  // index into CompileState::elem_logical / elem_version
    bool write;
};

struct Logical {
    std::string name;     // "hdr", "probe_map[1]"
    std::string display;  // for messages: "hdr", "probe_map[]"
    const ResourceDecl* decl = nullptr;
    // A mip level of a resource with several ("bloom.mip[2]": level 2 of "bloom"); -1 otherwise.
    // Each level is versioned and ordered on its own; they share one texture.
    int level = -1;
    int access_first = 0, access_count = 0;  // in CompileState::accesses
    ResourceDesc desc;
    bool described = false;
    bool persistent = false, imported = false;
    bool history = false;  // declared "history": its final value is kept for the next frame
    // "x.prev" (the previous frame of history resource x): the logical of x. It has contents at
    // the start of the frame (like an imported resource) and x's description.
    int history_of = -1;
    int first_version = -1, version_count = 0;  // versions of one logical are contiguous
};

struct Version {
    int logical = -1;
    int segment = 0;
    std::string name;      // "ldr", "ldr@2"
    int last_writer = -1;  // instance
};

struct Edge {
    int to;
    bool data;  // `to` needs the result of the source (culling follows these)
};

struct CompileState {
    CompileState(const PipelineDesc& d, const PassRegistry& r, const CompileOptions& o,
                 DiagnosticSink& s, Arena* a)
        : desc(d), registry(r), options(o), sink(s), arena(a), passes(a), instances(a),
          elem_logical(a), elem_version(a), logicals(a), logical_index(a), accesses(a), versions(a),
          edge_list(a), succ_begin(a), succ(a), decls(a), enabled_writers(a), disabled_writers(a),
          broken_keys(a), mip_counts(a), described_by(a) {}

    const PipelineDesc& desc;
    const PassRegistry& registry;
    const CompileOptions& options;
    DiagnosticSink& sink;
    Arena* arena;
    // Element count of each repeat set (CompileOptions::repeat_sets, checked).
    std::map<std::string, int, std::less<>> sets;
    int set_size(std::string_view name) const {
        const auto it = sets.find(name);
        return it == sets.end() ? 0 : it->second;
    }
    // Why `key` has no writer although an enabled pass writes it: that pass repeats over an
    // empty set ("its writers repeat over the empty set \"x\"").
    std::string empty_repeat_hint(std::string_view key) const;

    Vec<DescPassInfo> passes;
    Vec<Instance> instances;
    Vec<int> elem_logical, elem_version;  // by Bind::first .. first + count
    Vec<Logical> logicals;
    StrMap<int> logical_index;
    Vec<Access> accesses;  // grouped by logical, each group in instance order
    Vec<Version> versions;
    // Dependency edges: appended while versioning, then indexed by source (succ_begin).
    struct EdgeRec {
        int from, to;
        bool data;
    };
    Vec<EdgeRec> edge_list;
    Vec<int> succ_begin;  // size instances + 1
    Vec<Edge> succ;

    StrMap<const ResourceDecl*> decls;  // by name ("x", "x[]")
    // Resource keys ("x" or "x[]") written by enabled passes of a known type and by disabled
    // passes (the first such pass), and by passes whose binding was rejected (reads of these
    // are not reported again).
    StrMap<int> enabled_writers, disabled_writers;
    StrSet broken_keys;
    StrMap<int> mip_counts;  // mip_count() cache
    // Per resource key: the first enabled pass (desc index) whose output slot (index) describes
    // it, for mip_count().
    StrMap<std::pair<int, int>> described_by;
    int output_version = -1;
    std::vector<CulledPass> culled;
    std::vector<std::pair<const PassType*, std::vector<const ParamDecl*>>>
        sorted_params;  // per type

    int logical(std::string_view name, std::string_view display);  // get or create
    // Level k of resource `base` ("base.mip[k]"), get or create.
    int level_logical(std::string_view base, int level);
    // How many mip levels resource `name` (not an array) will have: from its "resources" entry
    // and the description of the slot of the first enabled pass writing it, clamped to the full
    // chain (the excess is reported when the resource is described). 1 for imported ones.
    int mip_count(std::string_view name);
    std::pmr::string key(std::string_view k) const { return std::pmr::string(k, arena); }
    // Keys written by enabled passes and imported names, sorted (for "did you mean").
    const std::vector<std::string>& known_resource_names();
    // "'forward' (PBRForward)", for messages.
    std::string label(int desc_index) const;
    std::string label_of(int inst) const { return label(instances[std::size_t(inst)].desc); }
    const SourceLoc& pass_loc(int inst) const {
        return desc.passes[std::size_t(instances[std::size_t(inst)].desc)].loc;
    }
    const ParamSet& params_of(int inst) const {
        return passes[std::size_t(instances[std::size_t(inst)].desc)].params;
    }
    std::span<const int> logicals_of(const Bind& b) const {
        return {elem_logical.data() + b.first, std::size_t(b.count)};
    }
    std::span<const int> versions_of(const Bind& b) const {
        return {elem_version.data() + b.first, std::size_t(b.count)};
    }
    std::span<const Access> accesses_of(const Logical& l) const {
        return {accesses.data() + l.access_first, std::size_t(l.access_count)};
    }
    std::span<const Edge> succ_of(int inst) const {
        return {succ.data() + succ_begin[std::size_t(inst)],
                std::size_t(succ_begin[std::size_t(inst) + 1] - succ_begin[std::size_t(inst)])};
    }
    Bind& bind_of(const Access& a) {
        auto& inst = instances[std::size_t(a.inst)];
        return a.write ? inst.outputs[std::size_t(a.bind)] : inst.inputs[std::size_t(a.bind)];
    }

private:
    std::vector<std::string> known_names_;
    bool known_names_built_ = false;
};

// Phases, in order. Each reports into state.sink; a phase that returns false leaves the state
// unfit for the next ones.
bool check_limits(CompileState& s);
void check_passes(CompileState& s);
bool expand(CompileState& s);
void build_versions(CompileState& s);
void check_output(CompileState& s);
void new_version_for_output(CompileState& s, int logical);  // an output no pass touches
void describe_resources(CompileState& s);
void check_unused(CompileState& s);
// History resources (compile_history.cpp): nobody writes one, or one of a kind history does
// not support; the description of "x.prev" from x's (called by describe_resources).
void check_history(CompileState& s);
void describe_history(CompileState& s);
// Kahn's algorithm with file-order tie-break over the instances in `keep` (all when null);
// reports cycles when `report` and returns the order (partial when there is a cycle).
Vec<int> order_instances(CompileState& s, const Vec<char>* keep, bool report);
Vec<char> cull(CompileState& s);
CompiledGraph build_graph(CompileState& s, const Vec<int>& order);

std::string slot_ref_text(const SlotRef& r);               // "hdr", "probe_map[]"
std::string level_name(std::string_view base, int level);  // "bloom.mip[2]"

}  // namespace facet::graph::detail
