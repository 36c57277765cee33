// Command-line edits of a pipeline before it compiles: `--set PASS.PARAM=VALUE` and
// `--disable PASS`. PASS is a pass name of the file (a repeated pass's instances share it).
#include <algorithm>

#include "graph/compiler.h"
#include "graph/errors.h"
#include "graph/param_value.h"

namespace facet::graph {
namespace {

std::vector<std::string> pass_names(const PipelineDesc& desc) {
    std::vector<std::string> n;
    for (const auto& p : desc.passes)
        n.push_back(p.name);
    return n;
}

PassDesc* find_pass(PipelineDesc& desc, const std::string& name) {
    for (auto& p : desc.passes)
        if (p.name == name) return &p;
    return nullptr;
}

}  // namespace

std::vector<Diagnostic> apply_set(PipelineDesc& desc, const PassRegistry& registry,
                                  const std::string& assignment) {
    std::vector<Diagnostic> out;
    DiagnosticSink sink(out, desc.file);
    const auto eq = assignment.find('=');
    const auto dot = assignment.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 ||
        dot + 1 == eq) {
        sink.add(Msg::BadOverrideSyntax, "", 0, 0, {assignment});
        return out;
    }
    const std::string pass_name = assignment.substr(0, dot);
    const std::string param = assignment.substr(dot + 1, eq - dot - 1);
    const std::string value = assignment.substr(eq + 1);
    PassDesc* pass = find_pass(desc, pass_name);
    if (!pass) {
        sink.add(Msg::UnknownPass, "", 0, 0, {pass_name},
                 did_you_mean(pass_name, pass_names(desc)));
        return out;
    }
    const PassType* type = registry.find(pass->type);
    if (!type) {
        sink.add(Msg::BadOverride, pass->type_loc,
                 {assignment, cat("unknown pass type '", pass->type, "'")});
        return out;
    }
    const ParamDecl* decl = type->find_param(param);
    if (!decl) {
        std::vector<std::string> names;
        for (const auto& d : type->params)
            names.push_back(d.name);
        sink.add(Msg::BadOverride, "", 0, 0,
                 {assignment, cat("pass '", pass_name, "' (", type->name, ") has no param '", param,
                                  "'; its params: ", join_names(names))},
                 did_you_mean(param, names));
        return out;
    }
    std::string error;
    const auto v = parse_param_value(*decl, value, error);
    if (!v) {
        sink.add(Msg::BadOverride, "", 0, 0, {assignment, cat("param '", param, "': ", error)});
        return out;
    }
    const std::size_t index = std::size_t(pass - desc.passes.data());
    ParamEntry entry;
    entry.value = param_to_json(*v);
    entry.loc.pointer = cat("/passes/", std::to_string(index), "/params/", param);
    pass->params[param] = std::move(entry);
    return out;
}

std::vector<Diagnostic> apply_disable(PipelineDesc& desc, const std::string& pass_name) {
    std::vector<Diagnostic> out;
    DiagnosticSink sink(out, desc.file);
    if (PassDesc* pass = find_pass(desc, pass_name)) {
        pass->enabled = false;
        return out;
    }
    sink.add(Msg::UnknownPass, "", 0, 0, {pass_name}, did_you_mean(pass_name, pass_names(desc)));
    return out;
}

}  // namespace facet::graph
