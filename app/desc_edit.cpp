#include "app/desc_edit.h"

#include "graph/param_value.h"
#include "passes/registry.h"

namespace facet::app {

graph::ParamValue param_value(const graph::PassDesc& pass, const graph::ParamDecl& decl) {
    auto it = pass.params.find(decl.name);
    if (it != pass.params.end()) {
        auto check = graph::check_param_json(decl, it->second.value);
        if (check.value) return *check.value;
    }
    return decl.default_value;
}

void set_param(graph::PipelineDesc& desc, std::size_t pass_index, const graph::ParamDecl& decl,
               const graph::ParamValue& value) {
    auto& pass = desc.passes.at(pass_index);
    auto& entry = pass.params[decl.name];
    entry.value = graph::param_to_json(value);
    entry.loc.pointer = "/passes/" + std::to_string(pass_index) + "/params/" + decl.name;
}

int find_pass(const graph::PipelineDesc& desc, std::string_view name) {
    for (std::size_t i = 0; i < desc.passes.size(); ++i)
        if (desc.passes[i].name == name) return int(i);
    return -1;
}

int find_pass_of_type(const graph::PipelineDesc& desc, std::string_view type) {
    for (std::size_t i = 0; i < desc.passes.size(); ++i)
        if (desc.passes[i].type == type) return int(i);
    return -1;
}

void append_wired_pass(graph::PipelineDesc& desc, const graph::PassType& type,
                       const std::string& name) {
    graph::PassDesc pass;
    pass.name = name;
    pass.type = type.name;
    const std::string pointer = "/passes/" + std::to_string(desc.passes.size());
    pass.loc.pointer = pointer;
    auto written = [&](const std::string& resource, bool array) {
        for (const auto& p : desc.passes)
            for (const auto& [slot, ref] : p.outputs)
                if (ref.resource == resource && ref.array == array) return true;
        return false;
    };
    bool output_taken = false;
    for (const auto& slot : type.slots) {
        graph::SlotRef ref;
        ref.loc.pointer =
            pointer + (slot.dir == graph::SlotDir::Input ? "/inputs/" : "/outputs/") + slot.name;
        if (slot.dir == graph::SlotDir::Input) {
            if (slot.array) {
                // The first array a pass writes through a slot of the same kind (a buffer
                // input takes `shadow_view[]`, not the maps next to it).
                for (const auto& p : desc.passes) {
                    const graph::PassType* t = passes::builtin_registry().find(p.type);
                    for (const auto& [s, r] : p.outputs) {
                        const graph::SlotDecl* out =
                            t ? t->find_slot(s, graph::SlotDir::Output) : nullptr;
                        if (r.array && ref.resource.empty() && (!out || out->kind == slot.kind))
                            ref = r;
                    }
                }
                ref.array = true;
            } else if (written(slot.name, false)) {
                ref.resource = slot.name;
            }
            if (ref.resource.empty()) continue;  // optional: its fallback applies
            pass.inputs[slot.name] = ref;
        } else {
            if (!output_taken && slot.kind == graph::SlotKind::Color && !slot.array) {
                ref.resource = desc.output;
                output_taken = true;
            } else {
                ref.resource = name + "_" + slot.name;
                ref.array = slot.array;
            }
            pass.outputs[slot.name] = ref;
        }
    }
    desc.passes.push_back(std::move(pass));
}

}  // namespace facet::app
