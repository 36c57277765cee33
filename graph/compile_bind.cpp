// Compiler phase 1: limits, per-pass checks (name, type, repeat, slots, params) and expansion
// into instances (repeat, disabled passes removed) with their resource bindings.
#include <algorithm>
#include <cstdint>

#include "graph/compile_state.h"
#include "graph/param_value.h"

namespace facet::graph::detail {

int CompileState::logical(std::string_view name, std::string_view display) {
    const int id = int(logicals.size());
    const auto [it, inserted] = logical_index.try_emplace(key(name), id);  // one hash
    if (!inserted) return it->second;
    Logical l;
    l.name = name;
    l.display = display;
    const auto d = decls.find(display);
    l.decl = d == decls.end() ? nullptr : d->second;
    if (l.decl) {
        // A history resource is kept for the next frame: never aliased, like a persistent one.
        l.persistent = l.decl->persistent || l.decl->history;
        l.imported = l.decl->imported;
        l.history = l.decl->history && !l.decl->imported;
    }
    logicals.push_back(std::move(l));
    return id;
}

int CompileState::level_logical(std::string_view base, int level) {
    const std::string name = level_name(base, level);
    const int before = int(logicals.size());
    const int id = logical(name, name);
    if (id == before) {
        Logical& l = logicals[std::size_t(id)];
        l.level = level;
        const auto d = decls.find(base);
        l.decl = d == decls.end() ? nullptr : d->second;
        if (l.decl) l.persistent = l.decl->persistent;
    }
    return id;
}

int CompileState::mip_count(std::string_view name) {
    if (const auto it = mip_counts.find(name); it != mip_counts.end()) return it->second;
    const auto d = decls.find(name);
    const ResourceDecl* decl = d == decls.end() ? nullptr : d->second;
    ResourceDesc desc;
    bool described = false;
    if (const auto w = described_by.find(name); w != described_by.end()) {
        const DescPassInfo& info = passes[std::size_t(w->second.first)];
        try {
            desc = info.type->slots[std::size_t(w->second.second)].default_desc(info.params);
            described = true;
        } catch (const std::exception&) {
            // A pass type's bug: reported (as no description) when resources are described.
        }
    }
    if (decl) {
        if (decl->size) desc.size = *decl->size;
        if (decl->mips) desc.mips = *decl->mips;
    }
    int n = 1;
    if ((described || (decl && decl->mips)) && !(decl && decl->imported)) {
        const ResolvedDesc r = resolve(desc, options.screen);
        n = std::clamp(r.mips, 1, full_mip_count(r.width, r.height));
    }
    mip_counts.emplace(key(name), n);
    return n;
}

const std::vector<std::string>& CompileState::known_resource_names() {
    if (!known_names_built_) {
        for (const auto& [k, v] : enabled_writers)
            known_names_.emplace_back(k);
        for (const auto& [k, d] : decls)
            if (d->imported) known_names_.emplace_back(k);
        std::sort(known_names_.begin(), known_names_.end());
        known_names_built_ = true;
    }
    return known_names_;
}

std::string CompileState::label(int desc_index) const {
    const PassDesc& p = desc.passes[std::size_t(desc_index)];
    return cat("'", p.name, "' (", p.type, ")");
}

std::string CompileState::empty_repeat_hint(std::string_view key) const {
    const auto it = enabled_writers.find(key);
    const std::string set =
        it != enabled_writers.end() ? desc.passes[std::size_t(it->second)].repeat : std::string();
    return cat("its writers repeat over the empty set \"", set, "\"");
}

std::string slot_ref_text(const SlotRef& r) {
    return r.array ? cat(r.resource, "[]") : r.resource;
}

std::string level_name(std::string_view base, int level) {
    return cat(base, ".mip[", std::to_string(level), "]");
}

namespace {
// "0..4" or "2".
std::string levels_text(int first, int last) {
    return first == last ? std::to_string(first)
                         : cat(std::to_string(first), "..", std::to_string(last));
}
// The levels a reference names within a resource of `n` levels; false (reported) when they
// are not all there.
bool ref_levels(CompileState& s, const SlotRef& ref, int n, int& first, int& last) {
    first = ref.has_levels() ? ref.level_first : 0;
    last = ref.has_levels() ? ref.level_last : n - 1;
    if (last < n) return true;
    s.sink.add(Msg::LevelRange, ref.loc,
               {cat(ref.resource, ".mip[", levels_text(first, last), "]"), levels_text(first, last),
                ref.resource, std::to_string(n - 1)},
               n == 1 ? "describe it with \"mips\"" : "");
    return false;
}
}  // namespace

namespace {

constexpr int kMaxSetElements = 1024;

std::vector<std::string> slot_names(const PassType& t, SlotDir dir) {
    std::vector<std::string> n;
    for (const auto& s : t.slots)
        if (s.dir == dir) n.push_back(s.name);
    return n;
}

// Checks the file's bindings of one direction against the type's slots; accepted ones are
// recorded per slot in info.refs.
void check_slots(CompileState& s, int desc_index, DescPassInfo& info, SlotDir dir, bool writes) {
    const PassDesc& p = s.desc.passes[std::size_t(desc_index)];
    const PassType& t = *info.type;
    const auto& refs = dir == SlotDir::Input ? p.inputs : p.outputs;
    const char* dir_name = dir == SlotDir::Input ? "input" : "output";
    const SlotDir other = dir == SlotDir::Input ? SlotDir::Output : SlotDir::Input;
    std::uint64_t bound = 0;  // slots the file binds (valid or not), by index
    for (const auto& [slot_name, ref] : refs) {
        const SlotDecl* slot = t.find_slot(slot_name, dir);
        bool ok = slot != nullptr;
        if (!slot) {
            std::string hint;
            if (t.find_slot(slot_name, other))
                hint = cat("'", slot_name, "' is an ", dir == SlotDir::Input ? "output" : "input",
                           " slot of ", t.name, ": move it to \"",
                           dir == SlotDir::Input ? "outputs" : "inputs", "\"");
            else
                hint = did_you_mean(slot_name, slot_names(t, dir));
            s.sink.add(Msg::UnknownSlot, ref.loc,
                       {s.label(desc_index), dir_name, slot_name, join_names(slot_names(t, dir))},
                       hint);
        } else if (ref.array && ref.has_levels()) {
            s.sink.add(Msg::LevelOfArray, ref.loc, {cat(ref.resource, "[]")});
            ok = false;
        } else if (ref.previous && dir == SlotDir::Output) {
            s.sink.add(Msg::PrevWritten, ref.loc, {s.label(desc_index), ref.resource});
            ok = false;
        } else if (ref.previous && (ref.array || ref.has_levels())) {
            s.sink.add(Msg::PrevOfPart, ref.loc,
                       {cat(slot_ref_text(ref), ".prev"),
                        ref.array ? "an array" : cat("mip levels of '", ref.resource, "'")});
            ok = false;
        } else if (dir == SlotDir::Input && slot->array != ref.array) {
            s.sink.add(slot->array ? Msg::ArrayInputNeedsArray : Msg::ArrayInputNotArray, ref.loc,
                       {slot_name, s.label(desc_index), ref.resource});
            ok = false;
        } else if (dir == SlotDir::Output && ref.array && p.repeat.empty()) {
            s.sink.add(Msg::ArrayOutputNoRepeat, ref.loc, {s.label(desc_index), ref.resource},
                       "an array gets one element per instance of a repeated pass");
            ok = false;
        } else if (dir == SlotDir::Output && slot->array && !p.repeat.empty() && !ref.array) {
            s.sink.add(Msg::ArrayOutputNeedsArray, ref.loc,
                       {slot_name, s.label(desc_index), ref.resource});
            ok = false;
        }
        std::pmr::string key(ref.resource, s.arena);
        if (ref.array) key += "[]";
        if (ref.previous) key += ".prev";
        if (dir == SlotDir::Output) {
            if (!ok) {
                if (p.enabled) s.broken_keys.insert(key);
            } else if (writes) {
                (p.enabled ? s.enabled_writers : s.disabled_writers).try_emplace(key, desc_index);
            }
        }
        if (slot) {
            const std::size_t k = std::size_t(slot - t.slots.data());
            if (k < 64) bound |= 1ull << k;
            if (ok) {
                if (dir == SlotDir::Output && writes && p.enabled && slot->default_desc &&
                    !ref.array)
                    s.described_by.try_emplace(key, desc_index, int(k));
                info.refs[k] = &ref;
                info.keys[k] = std::move(key);
            }
        }
    }
    // Unbound outputs are allowed (a pass keeps its own target or skips the output), whatever
    // their `required` flag says; only inputs must be bound.
    if (dir != SlotDir::Input) return;
    for (std::size_t k = 0; k < t.slots.size(); ++k) {
        const SlotDecl& slot = t.slots[k];
        if (slot.dir != dir || !slot.required) continue;
        if (k < 64 ? (bound >> k) & 1 : refs.count(slot.name)) continue;
        s.sink.add(Msg::MissingInput, p.loc, {s.label(desc_index), slot.name});
    }
}

// A type's declared params sorted by name, once per type and compile.
const std::vector<const ParamDecl*>& sorted_params(CompileState& s, const PassType& t) {
    for (const auto& [type, decls] : s.sorted_params)
        if (type == &t) return decls;
    std::vector<const ParamDecl*> d;
    for (const auto& p : t.params)
        d.push_back(&p);
    std::stable_sort(d.begin(), d.end(),
                     [](const ParamDecl* a, const ParamDecl* b) { return a->name < b->name; });
    s.sorted_params.emplace_back(&t, std::move(d));
    return s.sorted_params.back().second;
}

// Checks the file's params and gives every declared one a value (the file's when valid, else
// the default), walking the file's params and the declarations side by side, both by name.
void check_params(CompileState& s, int desc_index, DescPassInfo& info) {
    const PassDesc& p = s.desc.passes[std::size_t(desc_index)];
    const PassType& t = *info.type;
    const auto& decls = sorted_params(s, t);
    std::vector<std::pair<std::string, ParamValue>> values;
    values.reserve(decls.size());
    auto unknown = [&](const std::string& name, const ParamEntry& entry) {
        std::vector<std::string> names;
        for (const auto& d : t.params)
            names.push_back(d.name);
        s.sink.add(Msg::UnknownParam, entry.loc, {s.label(desc_index), name, join_names(names)},
                   did_you_mean(name, names));
    };
    auto file = p.params.begin();
    for (const ParamDecl* decl : decls) {
        for (; file != p.params.end() && file->first < decl->name; ++file)
            unknown(file->first, file->second);
        if (file == p.params.end() || file->first != decl->name) {
            values.emplace_back(decl->name, decl->default_value);
            continue;
        }
        const ParamEntry& entry = file->second;
        ParamCheck c = check_param_json(*decl, entry.value);
        if (c.issue == ParamCheck::Issue::Type) {
            s.sink.add(Msg::ParamType, entry.loc,
                       {decl->name, s.label(desc_index), c.expected, c.got});
        } else if (c.issue == ParamCheck::Issue::Range) {
            std::string hint;
            if (decl->type == ParamType::Enum && entry.value.is_string())
                hint = did_you_mean(entry.value.get<std::string>(), decl->choices);
            s.sink.add(Msg::ParamRange, entry.loc,
                       {decl->name, s.label(desc_index), c.got, c.expected}, hint);
        }
        values.emplace_back(decl->name, c.value ? std::move(*c.value) : decl->default_value);
        ++file;
    }
    for (; file != p.params.end(); ++file)
        unknown(file->first, file->second);
    info.params = ParamSet::from_sorted(std::move(values));
}

}  // namespace

bool check_limits(CompileState& s) {
    const auto& o = s.options;
    if (s.desc.passes.size() > kMaxPasses) {
        s.sink.add(Msg::TooManyPasses, "/passes", 0, 0,
                   {std::to_string(s.desc.passes.size()), std::to_string(kMaxPasses)});
        return false;
    }
    if (s.desc.resources.size() > kMaxResources) {
        s.sink.add(Msg::TooManyResources, "/resources", 0, 0,
                   {std::to_string(s.desc.resources.size()), std::to_string(kMaxResources)});
        return false;
    }
    if (o.screen.width < 1 || o.screen.height < 1 || o.screen.width > 16384 ||
        o.screen.height > 16384) {
        s.sink.add(Msg::BadScreen, "", 0, 0,
                   {cat(std::to_string(o.screen.width), "x", std::to_string(o.screen.height))});
        return false;
    }
    for (const auto& [name, count] : o.repeat_sets) {
        if (count > kMaxSetElements) {
            s.sink.add(
                Msg::TooManyElements, "", 0, 0,
                {cat("\"", name, "\""), std::to_string(count), std::to_string(kMaxSetElements)});
            return false;
        }
        s.sets[name] = std::max(0, count);
    }
    return true;
}

void check_passes(CompileState& s) {
    for (const auto& r : s.desc.resources)
        if (!s.decls.count(r.name)) s.decls.emplace(s.key(r.name), &r);
    const std::size_t n = s.desc.passes.size();
    s.passes.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        s.passes.emplace_back(s.arena);
    s.enabled_writers.reserve(n);
    // Names point into the desc, which outlives the compile.
    std::pmr::unordered_map<std::string_view, int> names(s.arena);
    names.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const PassDesc& p = s.desc.passes[i];
        DescPassInfo& info = s.passes[i];
        if (const auto [it, inserted] = names.try_emplace(p.name, int(i)); !inserted)
            s.sink.add(Msg::DuplicatePassName, p.name_loc,
                       {p.name, s.desc.passes[std::size_t(it->second)].loc.pointer});
        info.type = s.registry.find(p.type);
        if (!info.type) {
            const auto known = s.registry.names();
            std::string hint = did_you_mean(p.type, known);
            if (hint.empty()) hint = cat("known types: ", join_names(known));
            s.sink.add(Msg::UnknownPassType, p.type_loc, {p.type}, hint);
            if (p.enabled)
                for (const auto& [slot, ref] : p.outputs)
                    s.broken_keys.insert(s.key(slot_ref_text(ref)));
            continue;
        }
        bool repeat_ok = true;
        if (!p.repeat.empty() && !s.sets.count(p.repeat)) {
            std::vector<std::string> names;
            for (const auto& [name, count] : s.sets)
                names.push_back(name);
            std::string known =
                names.empty() ? std::string("none") : cat("\"", names.front(), "\"");
            for (std::size_t k = 1; k < names.size(); ++k)
                known = cat(known, ", \"", names[k], "\"");
            s.sink.add(Msg::BadRepeat, p.repeat_loc, {p.repeat, known},
                       did_you_mean(p.repeat, names));
            repeat_ok = false;
        }
        info.refs.assign(info.type->slots.size(), nullptr);
        info.keys.resize(info.type->slots.size());
        check_slots(s, int(i), info, SlotDir::Input, true);
        check_slots(s, int(i), info, SlotDir::Output, repeat_ok);
        if (!repeat_ok && p.enabled)
            for (const auto& [slot, ref] : p.outputs)
                s.broken_keys.insert(s.key(slot_ref_text(ref)));
        check_params(s, int(i), info);
        info.side_effect = p.side_effect || info.type->side_effect;
        info.expand = p.enabled && repeat_ok;
    }
}

namespace {

// Resolves one input binding of an instance to logical resources (or a fallback / an error).
void bind_input(CompileState& s, Instance& inst, Bind& b, std::string_view key_view) {
    const std::string key(key_view);
    const SlotRef& ref = *b.ref;
    b.first = int(s.elem_logical.size());
    auto never_written = [&](std::string hint, const std::string& name) {
        if (hint.empty()) hint = did_you_mean(name, s.known_resource_names());
        // The file's pass name: every instance of a repeat reports the same line once.
        s.sink.add(Msg::NeverWritten, ref.loc, {name, s.desc.passes[std::size_t(inst.desc)].name},
                   hint);
        b.fallback = true;
    };
    auto disabled = [&](int by) {
        if (b.slot->required) {
            const std::string& other = s.desc.passes[std::size_t(by)].name;
            s.sink.add(
                Msg::DisabledProducer, ref.loc, {s.label(inst.desc), key, b.slot->name, other},
                cat("enable '", other, "' or bind '", b.slot->name, "' to another resource"));
        }
        b.fallback = true;
    };
    if (ref.previous) {
        // The previous frame of a history resource: a logical of its own that holds contents
        // at the start of the frame (nobody writes it this frame; the executor copies it).
        const auto d = s.decls.find(ref.resource);
        if (d == s.decls.end() || !d->second->history || d->second->imported) {
            s.sink.add(
                Msg::PrevOfNonHistory, ref.loc, {s.label(inst.desc), ref.resource},
                cat("declare it: \"resources\": {\"", ref.resource, "\": {\"history\": true}}"));
            b.fallback = true;
            return;
        }
        if (!s.enabled_writers.count(ref.resource)) {  // reported by check_history
            b.fallback = true;
            return;
        }
        const int source = s.logical(ref.resource, ref.resource);
        const int prev = s.logical(key, key);
        s.logicals[std::size_t(prev)].history_of = source;
        s.logicals[std::size_t(prev)].persistent = true;
        s.elem_logical.push_back(prev);
        b.count = 1;
        return;
    }
    if (ref.array) {
        if (s.enabled_writers.count(key)) {
            std::string element = cat(ref.resource, "[");
            const std::size_t stem = element.size();
            const int writer = s.enabled_writers.find(key)->second;
            const int elements = s.set_size(s.desc.passes[std::size_t(writer)].repeat);
            for (int e = 0; e < elements; ++e) {
                element.resize(stem);
                element += std::to_string(e);
                element += ']';
                const auto it = s.logical_index.find(element);
                if (it != s.logical_index.end()) s.elem_logical.push_back(it->second);
            }
            b.count = int(s.elem_logical.size()) - b.first;
            b.fallback = b.count == 0;
        } else if (const auto d = s.disabled_writers.find(key); d != s.disabled_writers.end()) {
            disabled(d->second);
        } else if (s.broken_keys.count(key)) {
            b.fallback = true;
        } else {
            never_written({}, key);
        }
        return;
    }
    // A resource with mip levels: one element per level read (the whole chain by default).
    if ((ref.has_levels() || s.mip_count(key) > 1) && s.enabled_writers.count(key)) {
        // Written only by a repeated pass that has no instances (an empty set this frame): the
        // fallback, as for a resource without levels below.
        const std::string& set =
            s.desc.passes[std::size_t(s.enabled_writers.find(key)->second)].repeat;
        if (!set.empty() && s.set_size(set) == 0) {
            if (b.slot->required) never_written(s.empty_repeat_hint(key), key);
            b.fallback = true;
            return;
        }
        int first = 0, last = 0;
        if (!ref_levels(s, ref, s.mip_count(key), first, last)) {
            b.fallback = true;
            return;
        }
        if (s.mip_count(key) > 1) {
            for (int k = first; k <= last; ++k) {
                const std::string name = level_name(key, k);
                if (const auto it = s.logical_index.find(name); it != s.logical_index.end())
                    s.elem_logical.push_back(it->second);
                else
                    never_written(
                        cat("no pass writes level ", std::to_string(k), " of '", key, "'"), name);
            }
            b.count = int(s.elem_logical.size()) - b.first;
            b.fallback = b.count == 0;
            return;
        }
    }
    if (const auto it = s.logical_index.find(key); it != s.logical_index.end()) {
        s.elem_logical.push_back(it->second);
        b.count = 1;
        return;
    }
    if (const auto decl = s.decls.find(key); decl != s.decls.end() && decl->second->imported) {
        s.elem_logical.push_back(s.logical(key, key));
        b.count = 1;
    } else if (s.enabled_writers.count(key)) {
        // Written only by a repeated pass that has no instances (an empty set this frame).
        if (b.slot->required) never_written(s.empty_repeat_hint(key), key);
        b.fallback = true;
    } else if (const auto d = s.disabled_writers.find(key); d != s.disabled_writers.end()) {
        disabled(d->second);
    } else if (s.broken_keys.count(key)) {
        b.fallback = true;
    } else {
        never_written({}, key);
    }
}

}  // namespace

bool expand(CompileState& s) {
    std::size_t total = 0;
    for (std::size_t i = 0; i < s.desc.passes.size(); ++i) {
        if (!s.passes[i].expand) continue;
        const std::string& set = s.desc.passes[i].repeat;
        total += set.empty() ? 1 : std::size_t(s.set_size(set));
    }
    if (total > kMaxPasses) {
        s.sink.add(Msg::TooManyInstances, "", 0, 0,
                   {std::to_string(total), std::to_string(kMaxPasses)});
        return false;
    }
    s.instances.reserve(total);
    s.logicals.reserve(total + s.desc.resources.size());
    s.logical_index.reserve(total + s.desc.resources.size());
    s.elem_logical.reserve(total * 3);
    for (std::size_t i = 0; i < s.desc.passes.size(); ++i) {
        const PassDesc& p = s.desc.passes[i];
        DescPassInfo& info = s.passes[i];
        auto culled = [&](std::string reason) {
            CulledPass c;
            c.name = p.name;
            c.reason = std::move(reason);
            c.type_name = p.type;
            c.file_index = int(i);
            for (const auto& [slot, ref] : p.inputs)
                c.reads.push_back(slot_ref_text(ref));
            for (const auto& [slot, ref] : p.outputs)
                c.writes.push_back(slot_ref_text(ref));
            s.culled.push_back(std::move(c));
        };
        if (!p.enabled) {
            culled("disabled");
            continue;
        }
        if (!info.expand) continue;
        const bool repeated = !p.repeat.empty();
        const int n = repeated ? s.set_size(p.repeat) : 1;
        if (repeated && n == 0) culled(cat("repeat \"", p.repeat, "\": the set is empty"));
        const auto& slots = info.type->slots;
        std::size_t n_in = 0;
        for (const auto& slot : slots)
            n_in += slot.dir == SlotDir::Input;
        for (int k = 0; k < n; ++k) {
            Instance inst(s.arena);
            inst.desc = int(i);
            inst.instance = repeated ? k : -1;
            inst.name = repeated ? cat(p.name, "[", std::to_string(k), "]") : p.name;
            inst.type = info.type;
            inst.side_effect = info.side_effect;
            inst.inputs.reserve(n_in);
            inst.outputs.reserve(slots.size() - n_in);
            for (std::size_t si = 0; si < slots.size(); ++si) {
                const SlotDecl& slot = slots[si];
                Bind b;
                b.slot = &slot;
                b.ref = info.refs[si];
                if (slot.dir == SlotDir::Input) {
                    inst.inputs.push_back(b);
                    continue;
                }
                b.first = int(s.elem_logical.size());
                if (b.ref && !b.ref->array &&
                    (b.ref->has_levels() || s.mip_count(b.ref->resource) > 1)) {
                    // Mip levels: one element per level written (the whole chain by default).
                    const int levels = s.mip_count(b.ref->resource);
                    int first = 0, last = 0;
                    if (ref_levels(s, *b.ref, levels, first, last)) {
                        for (int l = first; l <= last; ++l)
                            s.elem_logical.push_back(
                                levels > 1 ? s.level_logical(b.ref->resource, l)
                                           : s.logical(b.ref->resource, b.ref->resource));
                        b.count = last - first + 1;
                    }
                } else if (b.ref) {
                    const SlotRef& ref = *b.ref;
                    const int l = ref.array
                                      ? s.logical(cat(ref.resource, "[", std::to_string(k), "]"),
                                                  info.keys[si])
                                      : s.logical(ref.resource, ref.resource);
                    for (const auto& other : inst.outputs)
                        if (other.count == 1 && s.elem_logical[std::size_t(other.first)] == l)
                            s.sink.add(Msg::WrittenTwice, p.loc,
                                       {s.label(int(i)), std::string(info.keys[si]),
                                        other.slot->name, slot.name});
                    s.elem_logical.push_back(l);
                    b.count = 1;
                }
                inst.outputs.push_back(b);
            }
            s.instances.push_back(std::move(inst));
        }
    }
    // Inputs after every output is known: a reader may precede its writer in the file.
    for (auto& inst : s.instances) {
        const DescPassInfo& info = s.passes[std::size_t(inst.desc)];
        std::size_t si = 0;
        for (auto& b : inst.inputs) {
            while (&info.type->slots[si] != b.slot)
                ++si;
            if (!b.ref) {
                b.fallback = true;
                b.first = int(s.elem_logical.size());
                continue;
            }
            bind_input(s, inst, b, info.keys[si]);
        }
    }
    s.elem_version.assign(s.elem_logical.size(), -1);
    // Accesses grouped by logical (a counting sort keeps each group in instance order, an
    // instance's reads before its writes).
    Vec<int> count(s.logicals.size() + 1, 0, s.arena);
    for (int l : s.elem_logical)
        ++count[std::size_t(l) + 1];
    for (std::size_t l = 0; l < s.logicals.size(); ++l) {
        s.logicals[l].access_first = count[l];
        s.logicals[l].access_count = count[l + 1];
        count[l + 1] += count[l];
    }
    s.accesses.resize(s.elem_logical.size());
    Vec<int> fill(s.logicals.size(), 0, s.arena);
    for (int i = 0; i < int(s.instances.size()); ++i) {
        const auto& inst = s.instances[std::size_t(i)];
        for (int pass_dir = 0; pass_dir < 2; ++pass_dir) {
            const auto& binds = pass_dir == 0 ? inst.inputs : inst.outputs;
            for (int j = 0; j < int(binds.size()); ++j)
                for (int e = binds[std::size_t(j)].first;
                     e < binds[std::size_t(j)].first + binds[std::size_t(j)].count; ++e) {
                    const int l = s.elem_logical[std::size_t(e)];
                    Logical& lg = s.logicals[std::size_t(l)];
                    s.accesses[std::size_t(lg.access_first + fill[std::size_t(l)]++)] = {
                        i, j, e, pass_dir == 1};
                }
        }
    }
    return true;
}

}  // namespace facet::graph::detail
