#include "app/environment_setup.h"

#include <cmath>
#include <fstream>

#include "app/errors.h"
#include "app/paths.h"
#include "core/log.h"
#include "passes/ibl_cache.h"
#include "passes/ibl_common.h"
#include "passes/registry.h"

namespace facet::app {

bool is_procedural_env(const std::string& env) {
    return env == "sky" || env == "uniform" || env == kNeutralEnv;
}

bool choose_default_environment(PipelineSetup& pipeline, const SceneSetup& setup,
                                const Scene& scene) {
    if (pipeline.env || pipeline.env_off || pipeline.pipeline_given || !setup.lights.empty() ||
        !scene.uses_default_lights)
        return false;
    pipeline.env = kNeutralEnv;
    pipeline.path = default_ibl_pipeline_path().string();
    return true;
}

namespace {

// What apply_environment() sets for the neutral environment (see its comment).
struct BakeSize {
    const char* type;
    const char* param;
    int value;
};
constexpr BakeSize kNeutralSizes[] = {
    {"EnvironmentCubemap", "size", 64}, {"DiffuseIrradiance", "size", 16},
    {"SpecularPrefilter", "size", 32},  {"SpecularPrefilter", "samples", 64},
    {"SheenPrefilter", "size", 16},     {"SheenPrefilter", "samples", 64}};

bool is_neutral(const graph::PassDesc& env_pass) {
    const auto file = env_pass.params.find("file");
    const auto proc = env_pass.params.find("procedural");
    const auto str = [](const graph::ParamEntry& p) {
        return p.value.is_string() ? p.value.get<std::string>() : std::string();
    };
    return (file == env_pass.params.end() || str(file->second).empty()) &&
           proc != env_pass.params.end() && str(proc->second) == kNeutralEnv;
}

// Sets (neutral) or drops (leaving it) the neutral environment's bake sizes on every pass.
void neutral_sizes(graph::PipelineDesc& desc, bool set) {
    for (auto& pass : desc.passes)
        for (const auto& s : kNeutralSizes) {
            if (pass.type != s.type) continue;
            if (set) {
                pass.params[s.param] = {s.value, {}};
            } else if (auto it = pass.params.find(s.param); it != pass.params.end()) {
                const auto& v = it->second.value;
                if (v.is_number_integer() && v.get<int>() == s.value)
                    pass.params.erase(it);  // back to the type's default
            }
        }
}

}  // namespace

std::filesystem::path default_ibl_pipeline_path() {
    return facet_root() / "pipelines" / "forward_ibl.json";
}

void check_env(const std::string& env) {
    if (env.empty())
        throw input_error("--env: empty value; give FILE.hdr, or 'sky' for the procedural sky");
    if (is_procedural_env(env)) return;
    std::error_code ec;
    if (!std::filesystem::exists(env, ec))
        throw input_error("--env " + env +
                          ": no such file (give a Radiance .hdr, or 'sky' for the procedural sky)");
    if (std::filesystem::is_directory(env, ec))
        throw input_error("--env " + env + ": is a folder, not a Radiance .hdr file");
    std::ifstream in(env, std::ios::binary);
    char head[10] = {};
    if (!in || !in.read(head, sizeof head).gcount())
        throw input_error("--env " + env + ": cannot read the file");
    const std::string h(head, std::size_t(in.gcount()));
    if (h.rfind("#?RADIANCE", 0) != 0 && h.rfind("#?RGBE", 0) != 0)
        throw input_error("--env " + env +
                          ": not a Radiance .hdr file (it does not start with #?RADIANCE or "
                          "#?RGBE); convert the environment to an equirectangular .hdr");
}

bool apply_environment(graph::PipelineDesc& desc, const std::optional<std::string>& env,
                       bool no_cache, std::string& message) {
    const auto& registry = passes::builtin_registry();
    bool found = false, was_neutral = false;
    for (const auto& pass : desc.passes)
        was_neutral = was_neutral || (pass.type == "EnvironmentCubemap" && is_neutral(pass));
    for (auto& pass : desc.passes) {
        const graph::PassType* type = registry.find(pass.type);
        if (!type) continue;  // the compiler reports it
        if (no_cache)
            for (const auto& p : type->params)
                if (p.name == "no_cache") pass.params["no_cache"] = {true, {}};
        if (env && pass.type == "EnvironmentCubemap") {
            found = true;
            if (is_procedural_env(*env)) {
                pass.params["file"] = {std::string(), {}};
                pass.params["procedural"] = {*env, {}};
            } else {
                // Absolute: the pass may run (and hot-reload) from another working directory.
                std::error_code ec;
                const auto abs = std::filesystem::absolute(*env, ec);
                pass.params["file"] = {ec ? *env : abs.lexically_normal().string(), {}};
            }
        }
    }
    if (env && found && *env == kNeutralEnv)
        neutral_sizes(desc, true);
    else if (env && found && was_neutral)
        neutral_sizes(desc, false);
    if (env && !found) {
        message = "--env " + *env + ": pipeline '" + desc.file +
                  "' has no EnvironmentCubemap pass (leave out --pipeline to use "
                  "pipelines/forward_ibl.json)";
        return false;
    }
    return true;
}

std::string ibl_summary(std::size_t first) {
    const auto& records = passes::ibl_bake_log();
    if (first >= records.size()) return "";
    std::size_t hits = 0, n = 0;
    double ms = 0.0;
    for (std::size_t i = first; i < records.size(); ++i, ++n) {
        hits += records[i].cache_hit ? 1 : 0;
        ms += records[i].ms;
    }
    const double rounded = std::round(ms * 10.0) / 10.0;
    if (hits == n)
        return log::format("IBL precompute: all {} products loaded from the disk cache ({}) in {} "
                           "ms (--no-cache recomputes them)",
                           n, passes::ibl_cache_dir().string(), rounded);
    return log::format("IBL precompute: {} of {} products computed, {} loaded from the disk cache, "
                       "in {} ms",
                       n - hits, n, hits, rounded);
}

}  // namespace facet::app
