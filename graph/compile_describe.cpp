// Compiler phase 3: what each resource is. An explicit description from "resources" merged with
// what the producing slots declare (which may follow params); contradictions are errors, not
// silent picks. Then every binding is checked against its slot (depth vs colour, samples), the
// attachments of a pass against each other, the output, and described-but-unused resources.
#include <algorithm>
#include <optional>
#include <set>

#include "graph/compile_state.h"

namespace facet::graph::detail {
namespace {

constexpr int kMaxExtent = 16384;

std::string size_text(const ResourceDesc& d, Extent screen) {
    const ResolvedDesc r = resolve(d, screen);
    return cat(std::to_string(r.width), "x", std::to_string(r.height));
}

std::string kind_text(Format f) {
    return cat(format_name(f), is_depth(f) ? " (depth)" : " (colour)");
}

struct Field {
    const char* name;
    std::string a, b;
};

struct Fields {
    bool format = true, size = true, samples = true, layers = true, mips = true;
};

std::string mips_text(int mips) {
    return mips == kFullMipChain ? std::string("full") : std::to_string(mips);
}

// The fields (of those in `which`) in which two descriptions differ.
std::vector<Field> differences(const ResourceDesc& a, const ResourceDesc& b, Extent screen,
                               Fields which) {
    std::vector<Field> out;
    auto add = [&](bool check, const char* name, std::string x, std::string y) {
        if (check && x != y) out.push_back({name, std::move(x), std::move(y)});
    };
    // A depth slot given a colour format (or the reverse) is reported as a kind error (E019).
    add(which.format && is_depth(a.format) == is_depth(b.format), "format",
        std::string(format_name(a.format)), std::string(format_name(b.format)));
    add(which.size, "size", size_text(a, screen), size_text(b, screen));
    add(which.samples, "samples", std::to_string(a.samples), std::to_string(b.samples));
    add(which.layers, "layers", std::to_string(a.layers), std::to_string(b.layers));
    add(which.mips, "mips", mips_text(a.mips), mips_text(b.mips));
    return out;
}

struct Produced {
    ResourceDesc desc;
    int inst;
    const SlotDecl* slot;
    bool strict;  // format, size and layers are requirements
};

// A buffer: its bytes from the file's "bytes" or the writing slots, which must agree. A texture
// slot writing it is reported by check_binding (E034).
void describe_buffer(CompileState& s, Logical& l, const Vec<Produced>& produced,
                     const Access* first_write) {
    const ResourceDecl* decl = l.decl;
    const SourceLoc loc = decl          ? decl->loc
                          : first_write ? s.instances[std::size_t(first_write->inst)]
                                              .outputs[std::size_t(first_write->bind)]
                                              .ref->loc
                                        : SourceLoc{};
    const Produced* base = nullptr;
    for (const auto& p : produced)
        if (p.desc.buffer) {
            if (!base) base = &p;
            const std::uint64_t want = decl && decl->bytes ? *decl->bytes : base->desc.buffer_bytes;
            if (p.desc.buffer_bytes == want) continue;
            if (decl && decl->bytes)
                s.sink.add(Msg::DescConflict, decl->loc,
                           {l.display, "bytes", std::to_string(want), p.slot->name,
                            s.label_of(p.inst), std::to_string(p.desc.buffer_bytes)});
            else
                s.sink.add(Msg::WriterConflict, loc,
                           {l.display, "bytes", std::to_string(p.desc.buffer_bytes), p.slot->name,
                            s.label_of(p.inst), std::to_string(want), base->slot->name,
                            s.label_of(base->inst)});
        }
    const std::uint64_t bytes =
        decl && decl->bytes ? *decl->bytes : (base ? base->desc.buffer_bytes : 0);
    if (bytes < 1 || bytes > kMaxBufferBytes) {
        // Only a pass type's default_desc gets here (the parser checks the file's "bytes").
        s.sink.add(Msg::BadBufferBytes, loc,
                   {l.display, std::to_string(bytes), std::to_string(kMaxBufferBytes)});
        return;
    }
    l.desc = buffer_desc(bytes);
    l.described = true;
}

// `produced` is scratch space, reused across resources.
void describe(CompileState& s, Logical& l, Vec<Produced>& produced) {
    const Extent screen = s.options.screen;
    const ResourceDecl* decl = l.decl;
    produced.clear();  // one per writing pass
    int last_desc_pass = -1;
    const auto accesses = s.accesses_of(l);
    const Access* first_access = accesses.empty() ? nullptr : &accesses.front();
    const Access* first_write = nullptr;
    for (const Access& a : accesses) {
        if (!a.write) continue;
        if (!first_write) first_write = &a;
        const Instance& inst = s.instances[std::size_t(a.inst)];
        const Bind& b = inst.outputs[std::size_t(a.bind)];
        if (b.slot->persistent) l.persistent = true;
        if (!b.slot->default_desc || inst.desc == last_desc_pass) continue;
        last_desc_pass = inst.desc;
        try {
            produced.push_back({b.slot->default_desc(s.params_of(a.inst)), a.inst, b.slot,
                                !b.slot->desc_overridable});
        } catch (const std::exception&) {
            // A pass type's bug (its params were checked): treat the slot as describing nothing.
        }
    }
    if ((decl && decl->bytes) || std::any_of(produced.begin(), produced.end(),
                                             [](const Produced& p) { return p.desc.buffer; })) {
        describe_buffer(s, l, produced, first_write);
        return;
    }
    // Samples are never compared here: SampleReq governs them (E020).
    Fields explicit_fields{decl && decl->format, decl && decl->size, false, decl && decl->layers,
                           decl && decl->mips};
    const Produced* base = nullptr;
    for (const auto& p : produced)
        if (p.strict) {
            base = &p;
            break;
        }
    if (!base && !produced.empty()) base = &produced.front();
    for (const auto& p : produced) {
        if (!p.strict) continue;
        if (decl) {
            ResourceDesc explicit_desc = p.desc;
            if (decl->format) explicit_desc.format = *decl->format;
            if (decl->size) explicit_desc.size = *decl->size;
            if (decl->layers) explicit_desc.layers = *decl->layers;
            if (decl->mips) explicit_desc.mips = *decl->mips;
            for (const auto& f : differences(explicit_desc, p.desc, screen, explicit_fields))
                s.sink.add(Msg::DescConflict, decl->loc,
                           {l.display, f.name, f.a, p.slot->name, s.label_of(p.inst), f.b});
        }
        if (&p == base || !base->strict) continue;
        const Fields rest{!explicit_fields.format, !explicit_fields.size, false,
                          !explicit_fields.layers, !explicit_fields.mips};
        const SlotRef* ref = nullptr;
        for (const auto& o : s.instances[std::size_t(p.inst)].outputs)
            if (o.slot == p.slot) ref = o.ref;
        for (const auto& f : differences(base->desc, p.desc, screen, rest))
            s.sink.add(Msg::WriterConflict, ref ? ref->loc : s.pass_loc(p.inst),
                       {l.display, f.name, f.b, p.slot->name, s.label_of(p.inst), f.a,
                        base->slot->name, s.label_of(base->inst)});
    }
    std::optional<Produced> first;
    if (base) first = *base;
    ResourceDesc d;
    if (first) d = first->desc;
    // A level nobody describes takes its chain's description (the pass that declares the chain
    // usually writes level 0 only).
    bool inherited = false;
    if (!first && l.level >= 0) {
        const std::string_view chain = std::string_view(l.name).substr(0, l.name.rfind(".mip["));
        if (const auto w = s.described_by.find(chain); w != s.described_by.end()) {
            const DescPassInfo& info = s.passes[std::size_t(w->second.first)];
            try {
                d = info.type->slots[std::size_t(w->second.second)].default_desc(info.params);
                inherited = true;
            } catch (const std::exception&) {
                // A pass type's bug: no description (reported below).
            }
        }
    }
    const bool has_format = (decl && decl->format) || first || inherited;
    if (!has_format) {
        const Access* a = first_write ? first_write : first_access;
        if (a) {
            const Instance& inst = s.instances[std::size_t(a->inst)];
            const Bind& b =
                a->write ? inst.outputs[std::size_t(a->bind)] : inst.inputs[std::size_t(a->bind)];
            s.sink.add(Msg::NoDescription, decl ? decl->loc : b.ref->loc,
                       {l.display, b.slot->name, s.label_of(a->inst)});
        } else if (decl) {
            s.sink.add(Msg::NoDescription, decl->loc, {l.display, "-", "-"});
        }
        return;
    }
    if (decl) {
        if (decl->format) d.format = *decl->format;
        if (decl->size) d.size = *decl->size;
        if (decl->samples) d.samples = *decl->samples;
        if (decl->layers) d.layers = *decl->layers;
        if (decl->mips) d.mips = *decl->mips;
    }
    // Descriptions from a pass's code are checked like the file's.
    const SourceLoc loc = decl          ? decl->loc
                          : first_write ? s.instances[std::size_t(first_write->inst)]
                                              .outputs[std::size_t(first_write->bind)]
                                              .ref->loc
                                        : SourceLoc{};
    bool ok = true;
    if (d.samples != 1 && d.samples != 2 && d.samples != 4 && d.samples != 8) {
        s.sink.add(Msg::BadSamples, loc, {std::to_string(d.samples)});
        ok = false;
    }
    if (d.layers < 1 || d.layers > 2048) {
        s.sink.add(Msg::BadLayers, loc, {std::to_string(d.layers)});
        ok = false;
    }
    const bool fixed_ok =
        d.size.kind != SizeSpec::Kind::Fixed || (d.size.width >= 1 && d.size.width <= kMaxExtent &&
                                                 d.size.height >= 1 && d.size.height <= kMaxExtent);
    const bool scale_ok =
        d.size.kind != SizeSpec::Kind::Scale || (d.size.scale > 0 && d.size.scale <= 16);
    const ResolvedDesc r = resolve(d, screen);
    if (!fixed_ok || !scale_ok || r.width < 1 || r.height < 1 || r.width > kMaxExtent ||
        r.height > kMaxExtent) {
        const std::string shown =
            d.size.kind == SizeSpec::Kind::Fixed
                ? cat(std::to_string(d.size.width), "x", std::to_string(d.size.height))
                : cat(std::to_string(r.width), "x", std::to_string(r.height));
        s.sink.add(Msg::ResolvedSizeRange, loc, {l.display, shown});
        ok = false;
    }
    if (ok && d.mips != 1) {
        const int full = full_mip_count(r.width, r.height);
        const std::string base =
            l.level >= 0 ? l.name.substr(0, l.name.rfind(".mip[")) : std::string(l.display);
        if (d.mips != kFullMipChain && d.mips > full) {
            s.sink.add(Msg::MipsOverChain, loc,
                       {base, std::to_string(d.mips),
                        cat(std::to_string(r.width), "x", std::to_string(r.height)),
                        std::to_string(full)},
                       cat("use \"mips\": \"full\" or at most ", std::to_string(full)));
            ok = false;
        } else if (d.samples > 1 && r.mips > 1) {
            s.sink.add(Msg::MipsMultisample, loc,
                       {base, std::to_string(d.samples), std::to_string(r.mips)});
            ok = false;
        } else if (l.display.size() > 2 && l.display.compare(l.display.size() - 2, 2, "[]") == 0 &&
                   r.mips > 1) {
            s.sink.add(Msg::MipsOnArray, loc, {l.display, cat(std::to_string(r.mips), " mips")});
            ok = false;
        }
    }
    if (!ok) return;
    l.desc = d;
    l.described = true;
}

void check_binding(CompileState& s, int inst_index, const Bind& b) {
    for (const int li : s.logicals_of(b)) {
        const Logical& l = s.logicals[std::size_t(li)];
        if (!l.described || !b.ref) continue;
        const bool want_buffer = b.slot->kind == SlotKind::Buffer;
        if (l.desc.buffer != want_buffer) {
            s.sink.add(Msg::BufferMismatch, b.ref->loc,
                       {b.slot->name, s.label_of(inst_index), want_buffer ? "buffer" : "texture",
                        l.display,
                        l.desc.buffer
                            ? cat("a buffer (", std::to_string(l.desc.buffer_bytes), " bytes)")
                            : cat("a texture (", kind_text(l.desc.format), ")")},
                       want_buffer ? "" : "a buffer is read with PassContext::input_buffer");
            continue;
        }
        if (want_buffer) continue;
        const bool want_depth = b.slot->kind == SlotKind::Depth;
        if (is_depth(l.desc.format) != want_depth) {
            s.sink.add(Msg::WrongKind, b.ref->loc,
                       {b.slot->name, s.label_of(inst_index), want_depth ? "depth" : "colour",
                        l.display, kind_text(l.desc.format)});
            continue;
        }
        if (b.slot->samples == SampleReq::Single && l.desc.samples > 1)
            s.sink.add(
                Msg::NeedsSingleSample, b.ref->loc,
                {b.slot->name, s.label_of(inst_index), l.display, std::to_string(l.desc.samples)},
                "insert an MSAAResolve pass");
        else if (b.slot->samples == SampleReq::Multi && l.desc.samples == 1)
            s.sink.add(Msg::NeedsMultiSample, b.ref->loc,
                       {b.slot->name, s.label_of(inst_index), l.display});
    }
}

void check_attachments(CompileState& s, int inst_index) {
    const Instance& inst = s.instances[std::size_t(inst_index)];
    auto attachments = [&](auto&& visit) {
        for (const Bind& b : inst.outputs) {
            if (b.slot->access != SlotAccess::Attachment || b.slot->kind == SlotKind::Buffer ||
                b.count < 1)
                continue;
            const Logical& l = s.logicals[std::size_t(s.elem_logical[std::size_t(b.first)])];
            if (!l.described) continue;
            const ResolvedDesc r = resolve(l.desc, s.options.screen);
            visit(b, l.level >= 0 ? level_desc(r, l.level) : r);
        }
    };
    int samples = -1, width = -1, height = -1;
    bool samples_differ = false, size_differs = false;
    attachments([&](const Bind&, const ResolvedDesc& r) {
        if (samples >= 0 && samples != r.samples) samples_differ = true;
        if (width >= 0 && (width != r.width || height != r.height)) size_differs = true;
        samples = r.samples;
        width = r.width;
        height = r.height;
    });
    if (!samples_differ && !size_differs) return;
    std::string samples_list, size_list;
    attachments([&](const Bind& b, const ResolvedDesc& r) {
        if (!samples_list.empty()) {
            samples_list += ", ";
            size_list += ", ";
        }
        samples_list += cat(b.slot->name, " x", std::to_string(r.samples));
        size_list += cat(b.slot->name, " ", std::to_string(r.width), "x", std::to_string(r.height));
    });
    if (samples_differ)
        s.sink.add(Msg::AttachmentSamples, s.pass_loc(inst_index),
                   {s.label_of(inst_index), samples_list});
    if (size_differs)
        s.sink.add(Msg::AttachmentSize, s.pass_loc(inst_index),
                   {s.label_of(inst_index), size_list});
}

}  // namespace

void describe_resources(CompileState& s) {
    Vec<Produced> produced(s.arena);
    for (int li = 0; li < int(s.logicals.size()); ++li) {
        Logical& l = s.logicals[std::size_t(li)];
        const bool is_output =
            s.output_version >= 0 && s.versions[std::size_t(s.output_version)].logical == li;
        if (l.access_count == 0 && !is_output) continue;
        if (l.history_of >= 0) continue;  // "x.prev" is described as x (describe_history)
        describe(s, l, produced);
    }
    describe_history(s);
    for (int i = 0; i < int(s.instances.size()); ++i) {
        for (const Bind& b : s.instances[std::size_t(i)].inputs)
            check_binding(s, i, b);
        for (const Bind& b : s.instances[std::size_t(i)].outputs)
            check_binding(s, i, b);
        check_attachments(s, i);
    }
}

void check_output(CompileState& s) {
    const std::string& out = s.desc.output;
    if (out.empty()) {
        s.sink.add(Msg::MissingOutput, s.desc.output_loc, {},
                   "add \"output\": \"<resource>\" naming the resource to present");
        return;
    }
    if (out.size() > 2 && out.compare(out.size() - 2, 2, "[]") == 0) {
        s.sink.add(Msg::OutputArray, s.desc.output_loc, {out});
        return;
    }
    auto last_version = [&](int li) {
        const Logical& l = s.logicals[std::size_t(li)];
        return l.first_version + l.version_count - 1;
    };
    if (const auto it = s.logical_index.find(out); it != s.logical_index.end()) {
        if (s.logicals[std::size_t(it->second)].version_count == 0)
            new_version_for_output(s, it->second);
        s.output_version = last_version(it->second);
        return;
    }
    // A chain of mip levels presents its level 0.
    if (const auto it = s.logical_index.find(level_name(out, 0)); it != s.logical_index.end()) {
        s.output_version = last_version(it->second);
        return;
    }
    if (const auto d = s.decls.find(out); d != s.decls.end() && d->second->imported) {
        const int li = s.logical(out, out);
        new_version_for_output(s, li);
        s.output_version = last_version(li);
        return;
    }
    if (s.enabled_writers.count(out)) {
        s.sink.add(Msg::UnknownOutput, s.desc.output_loc, {out}, s.empty_repeat_hint(out));
    } else if (const auto d = s.disabled_writers.find(out); d != s.disabled_writers.end()) {
        s.sink.add(Msg::DisabledOutput, s.desc.output_loc,
                   {out, s.desc.passes[std::size_t(d->second)].name});
    } else if (!s.broken_keys.count(out)) {
        s.sink.add(Msg::UnknownOutput, s.desc.output_loc, {out},
                   did_you_mean(out, s.known_resource_names()));
    }
}

void check_unused(CompileState& s) {
    if (s.desc.resources.empty()) return;
    // Mark the described names that a pass or the output names (no strings built).
    StrMap<char> used(s.arena);
    for (const auto& r : s.desc.resources)
        used.emplace(s.key(r.name), 0);
    auto mark = [&](const SlotRef& ref) {
        if (!ref.array) {
            if (const auto it = used.find(std::string_view(ref.resource)); it != used.end())
                it->second = 1;
            return;
        }
        std::string key = slot_ref_text(ref);
        if (const auto it = used.find(std::string_view(key)); it != used.end()) it->second = 1;
    };
    if (const auto it = used.find(std::string_view(s.desc.output)); it != used.end())
        it->second = 1;
    for (const auto& p : s.desc.passes)
        for (const auto* refs : {&p.inputs, &p.outputs})
            for (const auto& [slot, ref] : *refs)
                mark(ref);
    std::vector<std::string> names;  // for "did you mean", only when needed
    for (const auto& r : s.desc.resources) {
        if (r.imported || used.find(std::string_view(r.name))->second) continue;
        if (names.empty()) {
            std::set<std::string> all;
            for (const auto& p : s.desc.passes)
                for (const auto* refs : {&p.inputs, &p.outputs})
                    for (const auto& [slot, ref] : *refs)
                        all.insert(slot_ref_text(ref));
            names.assign(all.begin(), all.end());
        }
        s.sink.add(Msg::UnusedResource, r.loc, {r.name}, did_you_mean(r.name, names));
    }
}

}  // namespace facet::graph::detail
