#include "app/environment_edit.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "app/desc_edit.h"
#include "app/environment_setup.h"
#include "app/errors.h"
#include "passes/registry.h"

namespace facet::app {
namespace {

// Sets `param` of every pass of `type` that declares it.
void set_all(graph::PipelineDesc& desc, const std::string& type, const std::string& param,
             const graph::ParamValue& value) {
    const graph::PassType* t = passes::builtin_registry().find(type);
    const graph::ParamDecl* decl = t ? t->find_param(param) : nullptr;
    if (!decl) return;
    for (std::size_t i = 0; i < desc.passes.size(); ++i)
        if (desc.passes[i].type == type) set_param(desc, i, *decl, value);
}

float get_float(const graph::PipelineDesc& desc, int pass, const std::string& type,
                const std::string& param, float fallback) {
    if (pass < 0) return fallback;
    const graph::PassType* t = passes::builtin_registry().find(type);
    const graph::ParamDecl* decl = t ? t->find_param(param) : nullptr;
    if (!decl) return fallback;
    const auto v = param_value(desc.passes[std::size_t(pass)], *decl);
    return std::holds_alternative<float>(v) ? std::get<float>(v) : fallback;
}

std::string get_string(const graph::PipelineDesc& desc, int pass, const std::string& param) {
    const graph::PassType* t = passes::builtin_registry().find("EnvironmentCubemap");
    const graph::ParamDecl* decl = t ? t->find_param(param) : nullptr;
    if (!decl || pass < 0) return "";
    const auto v = param_value(desc.passes[std::size_t(pass)], *decl);
    return std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : "";
}

}  // namespace

EnvironmentSettings environment_settings(const graph::PipelineDesc& desc) {
    EnvironmentSettings s;
    const int env = find_pass_of_type(desc, "EnvironmentCubemap");
    s.available = env >= 0;
    s.env = get_string(desc, env, "file");
    if (s.env.empty() && env >= 0) s.env = get_string(desc, env, "procedural");
    const int forward = find_pass_of_type(desc, "PBRForward");
    const int sky = find_pass_of_type(desc, "Skybox");
    s.intensity = forward >= 0 ? get_float(desc, forward, "PBRForward", "ibl_intensity", 1.0f)
                               : get_float(desc, sky, "Skybox", "intensity", 1.0f);
    s.rotation = forward >= 0 ? get_float(desc, forward, "PBRForward", "ibl_rotation", 0.0f)
                              : get_float(desc, sky, "Skybox", "rotation", 0.0f);
    return s;
}

bool set_environment(graph::PipelineDesc& desc, const std::string& env, std::string& message) {
    try {
        check_env(env);
    } catch (const CliError& e) {
        message = e.what();
        return false;
    }
    graph::PipelineDesc edited = desc;
    if (!apply_environment(edited, env, false, message)) return false;
    // Keep the JSON pointers the panel's set_param() gives, for later diagnostics.
    for (std::size_t i = 0; i < edited.passes.size(); ++i)
        for (auto& [name, entry] : edited.passes[i].params)
            if (entry.loc.pointer.empty())
                entry.loc.pointer = "/passes/" + std::to_string(i) + "/params/" + name;
    desc = std::move(edited);
    return true;
}

void set_environment_intensity(graph::PipelineDesc& desc, float intensity) {
    set_all(desc, "PBRForward", "ibl_intensity", intensity);
    set_all(desc, "Skybox", "intensity", intensity);
}

void set_environment_rotation(graph::PipelineDesc& desc, float degrees) {
    set_all(desc, "PBRForward", "ibl_rotation", degrees);
    set_all(desc, "Skybox", "rotation", degrees);
}

bool is_environment_path(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".hdr";
}

}  // namespace facet::app
