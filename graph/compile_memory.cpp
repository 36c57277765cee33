// Compiler phase 5: the CompiledGraph. Bindings in execution order, lifetimes [first, last],
// load/store actions, and the memory plan: greedy interval allocation per description (sorted
// by first use, each resource takes the texture that became free earliest), which needs as
// many textures per description as resources of it are ever alive at once.
#include <algorithm>
#include <map>
#include <queue>
#include <tuple>

#include "graph/compile_state.h"

namespace facet::graph::detail {
namespace {

glm::vec4 clear_color_of(const CompiledPass& p) {
    if (!p.type) return glm::vec4(0.0f);
    const ParamDecl* d = p.type->find_param("clear_color");
    if (!d || (d->type != ParamType::Vec3 && d->type != ParamType::Color) ||
        !p.params.has("clear_color"))
        return glm::vec4(0.0f);
    const auto* c = std::get_if<glm::vec3>(&p.params.get("clear_color"));
    return c ? glm::vec4(*c, 1.0f) : glm::vec4(0.0f);
}

OutputInit init_of(const CompiledPass& p, int resource) {
    for (const auto& b : p.outputs)
        for (const int r : b.resources)
            if (r == resource) return p.type->find_slot(b.slot, SlotDir::Output)->init;
    return OutputInit::Clear;
}

void assign_load_store(CompiledGraph& g) {
    for (int k = 0; k < int(g.passes.size()); ++k) {
        CompiledPass& p = g.passes[std::size_t(k)];
        // Outputs are bound in the type's declaration order.
        auto slot_it = p.type->slots.begin();
        for (auto& b : p.outputs) {
            while (slot_it->dir != SlotDir::Output || slot_it->name != b.slot)
                ++slot_it;
            const SlotDecl* slot = &*slot_it;
            if (b.resources.empty()) continue;
            if (slot->kind == SlotKind::Buffer) {
                // Filled by the pass and kept: no attachment, nothing to load, clear or drop.
                b.load = LoadOp::DontCare;
                b.store = StoreOp::Store;
                continue;
            }
            const int r = b.resources.front();
            const CompiledResource& res = g.resources[std::size_t(r)];
            const bool earlier_writer = !res.writers.empty() && res.writers.front() < k;
            const bool kept_contents = res.persistent || res.imported;
            switch (slot->init) {
            case OutputInit::Clear:
                b.load = LoadOp::Clear;
                break;
            case OutputInit::Preserve:
                b.load = (earlier_writer || kept_contents) ? LoadOp::Load : LoadOp::Clear;
                break;
            case OutputInit::Overwrite:
                b.load = LoadOp::DontCare;
                break;
            }
            if (b.load == LoadOp::Clear) {
                b.clear_color = clear_color_of(p);
                b.clear_depth = 1.0f;
            }
            // Store unless the next access overwrites without loading, or nothing follows.
            const auto next_reader = std::upper_bound(res.readers.begin(), res.readers.end(), k);
            const auto next_writer = std::upper_bound(res.writers.begin(), res.writers.end(), k);
            bool store;
            if (next_reader != res.readers.end() &&
                (next_writer == res.writers.end() || *next_reader < *next_writer))
                store = true;
            else if (next_writer != res.writers.end())
                store = init_of(g.passes[std::size_t(*next_writer)], r) == OutputInit::Preserve;
            else
                store = r == g.output || kept_contents;
            b.store = store ? StoreOp::Store : StoreOp::DontCare;
        }
    }
}

// The transient elements of each array that a repeated pass writes (`x[]` → x[0], x[1], ...),
// in instance order. They share one layered texture (element k = layer k, or layers 6k..6k+5 of
// a cube array), so a pass reading the array samples every element through one sampler and the
// number of samplers does not grow with the set.
std::vector<std::vector<int>> array_groups(const CompiledGraph& g) {
    std::map<std::string, std::vector<std::pair<int, int>>, std::less<>> by_array;
    for (const auto& p : g.passes) {
        if (p.repeat.empty() || !p.type) continue;
        for (const auto& b : p.outputs)
            for (const int r : b.resources) {
                // A repeated pass's `x[]` output: its element is named "x[k]".
                const CompiledResource& res = g.resources[std::size_t(r)];
                const std::size_t bracket = res.name.find('[');
                if (res.persistent || res.imported || res.first < 0 || res.level >= 0 ||
                    res.desc.buffer || bracket == std::string::npos)
                    continue;
                by_array[res.name.substr(0, bracket)].push_back({p.instance, r});
            }
    }
    std::vector<std::vector<int>> groups;
    for (auto& [name, elems] : by_array) {
        std::sort(elems.begin(), elems.end());
        elems.erase(std::unique(elems.begin(), elems.end()), elems.end());
        std::vector<int> group;
        bool same = true;
        for (const auto& [instance, r] : elems) {
            if (!group.empty() &&
                !(g.resources[std::size_t(r)].desc == g.resources[std::size_t(group.front())].desc))
                same = false;
            if (std::find(group.begin(), group.end(), r) == group.end()) group.push_back(r);
        }
        if (same && !group.empty()) groups.push_back(std::move(group));
    }
    return groups;
}

// The levels of each resource with mip levels ("x.mip[k]" → x), which share one texture that
// holds the whole chain: `whole` is that texture's description (by resource index).
struct MipGroup {
    std::vector<int> levels;
    ResolvedDesc whole;
};
std::vector<MipGroup> mip_groups(const CompiledGraph& g, const std::vector<ResolvedDesc>& whole) {
    std::vector<MipGroup> groups;
    std::map<std::string_view, std::size_t, std::less<>> by_base;
    for (int r = 0; r < int(g.resources.size()); ++r) {
        const CompiledResource& res = g.resources[std::size_t(r)];
        if (res.level < 0 || res.imported) continue;
        const std::string_view base = std::string_view(res.name).substr(0, res.name.rfind(".mip["));
        const auto [it, inserted] = by_base.try_emplace(base, groups.size());
        if (inserted) groups.push_back({{}, whole[std::size_t(r)]});
        groups[it->second].levels.push_back(r);
    }
    return groups;
}

void allocate(CompiledGraph& g, bool alias, const std::vector<ResolvedDesc>& whole) {
    const std::vector<std::vector<int>> groups = array_groups(g);
    const std::vector<MipGroup> mips = mip_groups(g, whole);
    std::vector<char> grouped(g.resources.size(), 0);
    for (const auto& group : groups)
        for (const int r : group)
            grouped[std::size_t(r)] = 1;
    // What is allocated: one transient resource, or the levels of one (a negative id: -1 - the
    // index into `mips`), alive from the first use of any of its levels to the last.
    struct Unit {
        int id, first, last;
    };
    std::vector<Unit> transient;
    for (int r = 0; r < int(g.resources.size()); ++r) {
        auto& res = g.resources[std::size_t(r)];
        if (res.desc.buffer) {
            // A GL buffer of its own, persistent or not: buffers are a few hundred bytes, not
            // worth aliasing, and a texture never shares their memory.
            if (res.imported || (res.first < 0 && !res.persistent)) continue;
            PhysicalTexture t;
            t.desc = res.desc;
            t.persistent = res.persistent;
            t.history = res.history >= 0;  // a history buffer or its previous frame: both here
            t.resources.push_back(r);
            res.physical = int(g.physical.size());
            g.physical.push_back(std::move(t));
            g.bytes_buffers += res.desc.bytes();
            continue;
        }
        if (!res.persistent && !res.imported && res.first >= 0 && !grouped[std::size_t(r)] &&
            res.level < 0)
            transient.push_back({r, res.first, res.last});
    }
    for (int m = 0; m < int(mips.size()); ++m) {
        Unit u{-1 - m, -1, -1};
        bool persistent = false;
        for (const int r : mips[std::size_t(m)].levels) {
            const auto& res = g.resources[std::size_t(r)];
            persistent = persistent || res.persistent;
            if (res.first < 0) continue;
            u.first = u.first < 0 ? res.first : std::min(u.first, res.first);
            u.last = std::max(u.last, res.last);
        }
        if (persistent) {
            PhysicalTexture t;
            t.desc = mips[std::size_t(m)].whole;
            t.persistent = true;
            t.resources = mips[std::size_t(m)].levels;
            for (const int r : t.resources)
                g.resources[std::size_t(r)].physical = int(g.physical.size());
            g.bytes_persistent += t.desc.bytes();
            g.physical.push_back(std::move(t));
        } else if (u.first >= 0) {
            transient.push_back(u);
        }
    }
    std::stable_sort(transient.begin(), transient.end(),
                     [&](const Unit& a, const Unit& b) { return a.first < b.first; });
    using Key = std::tuple<int, int, int, int, int, bool, int>;
    using Free = std::pair<int, int>;  // (last use of its current occupant, physical index)
    std::map<Key, std::priority_queue<Free, std::vector<Free>, std::greater<Free>>> pools;
    for (const Unit& u : transient) {
        const ResolvedDesc& desc =
            u.id >= 0 ? g.resources[std::size_t(u.id)].desc : mips[std::size_t(-1 - u.id)].whole;
        g.bytes_unaliased += desc.bytes();
        const Key key{int(desc.format), desc.width, desc.height, desc.samples,
                      desc.layers,      desc.cube,  desc.mips};
        auto& pool = pools[key];
        int phys = -1;
        if (alias && !pool.empty() && pool.top().first < u.first) {
            phys = pool.top().second;
            pool.pop();
        } else {
            phys = int(g.physical.size());
            PhysicalTexture t;
            t.desc = desc;
            g.physical.push_back(std::move(t));
            g.bytes_aliased += desc.bytes();
        }
        auto& members = g.physical[std::size_t(phys)].resources;
        if (u.id >= 0) {
            members.push_back(u.id);
            g.resources[std::size_t(u.id)].physical = phys;
        } else {
            for (const int r : mips[std::size_t(-1 - u.id)].levels) {
                members.push_back(r);
                g.resources[std::size_t(r)].physical = phys;
            }
        }
        pool.push({u.last, phys});
    }
    // One layered texture per array (never aliased: its elements live as long as the array).
    for (const auto& group : groups) {
        PhysicalTexture t;
        t.desc = g.resources[std::size_t(group.front())].desc;
        const int per_element = t.desc.layers;
        t.desc.layers = per_element * int(group.size());
        t.desc.array = true;
        t.resources = group;
        const int phys = int(g.physical.size());
        for (std::size_t k = 0; k < group.size(); ++k) {
            CompiledResource& res = g.resources[std::size_t(group[k])];
            res.physical = phys;
            res.layer = int(k) * per_element;
        }
        g.bytes_unaliased += t.desc.bytes();
        g.bytes_aliased += t.desc.bytes();
        g.physical.push_back(std::move(t));
    }
    for (int r = 0; r < int(g.resources.size()); ++r) {
        CompiledResource& res = g.resources[std::size_t(r)];
        if (!res.persistent || res.imported || res.level >= 0 || res.desc.buffer) continue;
        PhysicalTexture t;
        t.desc = res.desc;
        t.persistent = true;
        t.history = res.history >= 0;
        t.resources.push_back(r);
        res.physical = int(g.physical.size());
        g.physical.push_back(std::move(t));
        g.bytes_persistent += res.desc.bytes();
        if (res.history >= 0) g.bytes_history += res.desc.bytes();
    }
}

// Scratch resource "pass/name" of pass k, written (and read) only by it.
void add_scratch_resource(CompiledGraph& g, int k, const ScratchDecl& d, const ResolvedDesc& desc) {
    CompiledPass& p = g.passes[std::size_t(k)];
    CompiledResource r;
    r.name = cat(p.name, "/", d.name);
    r.desc = desc;
    r.scratch = true;
    r.persistent = d.persistent;
    r.writers.push_back(k);
    SlotBinding b;
    b.slot = d.name;
    b.resources.push_back(int(g.resources.size()));
    b.load = d.attach && !d.buffer ? LoadOp::Clear : LoadOp::DontCare;
    b.store = StoreOp::DontCare;
    p.scratch.push_back(std::move(b));
    g.resources.push_back(std::move(r));
}

// A scratch buffer's size: fixed bytes + bytes per element × the plan's count of its set (the
// host's CompileOptions::repeat_sets; a set it does not give has none), at least min_elements.
// Clamped to kMaxBufferBytes (what a GL buffer of the plan may be; a larger set is the host's
// to refuse before).
// The plan's element count of repeat set `name` (0 for "" or a set the host does not give).
int set_count(const CompiledGraph& g, const std::string& name) {
    const auto it = g.options.repeat_sets.find(name);
    return it == g.options.repeat_sets.end() ? 0 : std::max(0, it->second);
}

ResolvedDesc scratch_buffer_desc(const CompiledGraph& g, const ScratchDecl& d) {
    const int elements = std::max(set_count(g, d.per_element_of), d.min_elements);
    const std::uint64_t bytes = d.bytes + d.bytes_per_element * std::uint64_t(elements);
    return resolve(buffer_desc(std::min(bytes, kMaxBufferBytes)), g.options.screen);
}

// Each pass's scratch textures: a transient resource "pass/name" written (and read) only by it,
// sized after the slot it names; allocate() aliases them like any transient. Scratch buffers
// are sized by a repeat set's count and get a buffer each (allocate()).
void add_scratch(CompiledGraph& g) {
    for (int k = 0; k < int(g.passes.size()); ++k) {
        CompiledPass& p = g.passes[std::size_t(k)];
        if (!p.type) continue;
        for (const ScratchDecl& d : p.type->scratch) {
            if (!d.unless_bound.empty()) {
                const SlotBinding* b = p.output(d.unless_bound);
                if (b && !b->resources.empty()) continue;
            }
            if (!d.only_with_set.empty() && set_count(g, d.only_with_set) == 0) continue;
            if (d.buffer) {
                add_scratch_resource(g, k, d, scratch_buffer_desc(g, d));
                continue;
            }
            ResolvedDesc desc;
            desc.format = d.format;
            desc.width = g.options.screen.width;
            desc.height = g.options.screen.height;
            const SlotBinding* rel = d.relative_to.empty() ? nullptr : p.input(d.relative_to);
            if (!rel && !d.relative_to.empty()) rel = p.output(d.relative_to);
            if (rel && !rel->resources.empty()) {
                const ResolvedDesc& r = g.resources[std::size_t(rel->resources.front())].desc;
                desc.width = r.width;
                desc.height = r.height;
            }
            auto scaled = [&](int v) { return std::max(1, int(double(v) * d.scale + 0.5)); };
            desc.width = d.width > 0 ? d.width : scaled(desc.width);
            desc.height = d.height > 0 ? d.height : scaled(desc.height);
            if (!d.size_param.empty())
                desc.width = desc.height = std::max(1, p.params.get_int(d.size_param));
            desc.mips = std::clamp(d.mips, 1, full_mip_count(desc.width, desc.height));
            desc.cube = d.cube;
            desc.layers = d.cube ? 6 : std::max(1, d.layers);
            add_scratch_resource(g, k, d, desc);
        }
    }
}

}  // namespace

CompiledGraph build_graph(CompileState& s, const Vec<int>& order) {
    CompiledGraph g;
    g.pipeline_name = s.desc.name;
    g.file = s.desc.file;
    g.options = s.options;
    g.culled = std::move(s.culled);
    Vec<int> res_of(s.versions.size(), -1, s.arena);
    // The whole texture's description of each level resource (by resource index; filled only
    // up to the last one).
    std::vector<ResolvedDesc> whole;
    // Exact reader/writer counts per version, so those vectors allocate once.
    Vec<int> readers_of(s.versions.size(), 0, s.arena), writers_of(s.versions.size(), 0, s.arena);
    for (const int u : order) {
        const Instance& inst = s.instances[std::size_t(u)];
        for (const Bind& b : inst.inputs)
            for (const int v : s.versions_of(b))
                if (v >= 0) ++readers_of[std::size_t(v)];
        for (const Bind& b : inst.outputs)
            for (const int v : s.versions_of(b))
                if (v >= 0) ++writers_of[std::size_t(v)];
    }
    auto resource = [&](int v) {
        int& id = res_of[std::size_t(v)];
        if (id < 0) {
            id = int(g.resources.size());
            const Version& ver = s.versions[std::size_t(v)];
            const Logical& l = s.logicals[std::size_t(ver.logical)];
            CompiledResource r;
            r.name = ver.name;
            r.readers.reserve(std::size_t(readers_of[std::size_t(v)]));
            r.writers.reserve(std::size_t(writers_of[std::size_t(v)]));
            r.desc = resolve(l.desc, s.options.screen);
            if (l.level >= 0) {
                whole.resize(g.resources.size() + 1);
                whole.back() = r.desc;
                r.desc = level_desc(r.desc, l.level);
                r.level = l.level;
            }
            r.persistent = l.persistent;
            r.imported = l.imported;
            g.resources.push_back(std::move(r));
        }
        return id;
    };
    g.passes.reserve(order.size());
    g.resources.reserve(s.versions.size());
    // How many kept instances share each pass's params: the last one takes them by move.
    Vec<int> params_users(s.passes.size(), 0, s.arena);
    for (const int u : order)
        ++params_users[std::size_t(s.instances[std::size_t(u)].desc)];
    for (int k = 0; k < int(order.size()); ++k) {
        Instance& inst = s.instances[std::size_t(order[std::size_t(k)])];
        const PassDesc& pd = s.desc.passes[std::size_t(inst.desc)];
        CompiledPass p;
        p.name = std::move(inst.name);
        p.base_name = pd.name;
        p.type_name = inst.type->name;
        p.type = inst.type;
        p.instance = inst.instance;
        p.repeat = s.desc.passes[std::size_t(inst.desc)].repeat;
        if (!p.repeat.empty()) p.repeat_set = s.registry.find_set(p.repeat);
        p.file_index = inst.desc;
        if (--params_users[std::size_t(inst.desc)] == 0)
            p.params = std::move(s.passes[std::size_t(inst.desc)].params);
        else
            p.params = s.passes[std::size_t(inst.desc)].params;
        p.side_effect = inst.side_effect;
        p.pointer = pd.loc.pointer;
        // A slot's resources, and this pass recorded once among their readers or writers.
        auto bind_slot = [&](const Bind& b, auto users) {
            SlotBinding sb;
            sb.slot = b.slot->name;
            sb.resources.reserve(std::size_t(b.count));
            for (const int v : s.versions_of(b)) {
                if (v < 0) continue;
                const int r = resource(v);
                sb.resources.push_back(r);
                auto& list = g.resources[std::size_t(r)].*users;
                if (list.empty() || list.back() != k) list.push_back(k);
            }
            return sb;
        };
        p.inputs.reserve(inst.inputs.size());
        for (const Bind& b : inst.inputs) {
            SlotBinding sb = bind_slot(b, &decltype(g.resources)::value_type::readers);
            sb.fallback = sb.resources.empty();
            p.inputs.push_back(std::move(sb));
        }
        p.outputs.reserve(inst.outputs.size());
        for (const Bind& b : inst.outputs)
            p.outputs.push_back(bind_slot(b, &decltype(g.resources)::value_type::writers));
        g.passes.push_back(std::move(p));
    }
    add_scratch(g);
    if (s.output_version >= 0) g.output = resource(s.output_version);
    // "x.prev" read this frame: linked to x's final version, which the executor copies into it.
    for (std::size_t v = 0; v < s.versions.size(); ++v) {
        const Logical& l = s.logicals[std::size_t(s.versions[v].logical)];
        if (l.history_of < 0 || res_of[v] < 0) continue;
        const Logical& src = s.logicals[std::size_t(l.history_of)];
        if (src.version_count == 0) continue;
        const int prev = res_of[v];
        const int cur = resource(src.first_version + src.version_count - 1);
        g.resources[std::size_t(prev)].previous = true;
        g.resources[std::size_t(prev)].history = cur;
        g.resources[std::size_t(cur)].history = prev;
    }
    const int last_pass = int(g.passes.size()) - 1;
    for (int r = 0; r < int(g.resources.size()); ++r) {
        CompiledResource& res = g.resources[std::size_t(r)];
        int first = -1, last = -1;
        if (!res.writers.empty()) {
            first = res.writers.front();
            last = res.writers.back();
        }
        if (!res.readers.empty()) {
            first = first < 0 ? res.readers.front() : std::min(first, res.readers.front());
            last = std::max(last, res.readers.back());
        }
        // The output is presented after the last pass: nothing may reuse its memory before.
        if (r == g.output && first >= 0) last = last_pass;
        res.first = first;
        res.last = last;
    }
    assign_load_store(g);
    whole.resize(g.resources.size());
    allocate(g, s.options.alias, whole);
    return g;
}

}  // namespace facet::graph::detail
