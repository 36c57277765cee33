#pragma once
// `--env` and `--no-cache`: what they mean for the pipeline. The environment is a param of every
// EnvironmentCubemap pass (`file`, or `procedural` for the built-in spellings), applied to the
// loaded pipeline before the command line's --set edits (so an explicit --set still wins).
#include <filesystem>
#include <optional>
#include <string>

#include "app/setup.h"
#include "core/scene/scene.h"
#include "graph/pipeline_desc.h"

namespace facet::app {

// `--env sky` / `--env uniform` / `--env neutral`: a procedural environment, no file needed (a
// file literally named so is reached as ./sky).
bool is_procedural_env(const std::string& env);

// The environment of a model with no lights of its own: a grey studio with two soft boxes
// (shaders/ibl/environment.comp), lit together with the key + fill lights.
inline constexpr const char* kNeutralEnv = "neutral";
// `--env none`: no environment, not even the neutral default (the lights and a constant ambient).
inline constexpr const char* kNoEnv = "none";

// Model-viewer lighting for a file with no lights of its own: when neither --env nor --pipeline
// nor --light was given and the import fell back to default_lights(), the pipeline becomes
// pipelines/forward_ibl.json with the neutral environment. Returns whether it did (the Host logs
// it). The built-in scene keeps its designed lights (uses_default_lights is false there).
bool choose_default_environment(PipelineSetup& pipeline, const SceneSetup& setup,
                                const Scene& scene);

// The pipeline used when --env is given without --pipeline: pipelines/forward_ibl.json.
std::filesystem::path default_ibl_pipeline_path();

// Throws CliError(2) when `env` is neither a procedural spelling nor a readable Radiance .hdr
// ("#?RADIANCE" / "#?RGBE" header), naming the flag and what is wrong.
void check_env(const std::string& env);

// Sets the environment on every EnvironmentCubemap pass and (no_cache) `no_cache` on every pass
// that declares it. The neutral environment also gets its small bake sizes (environment cube
// 64², irradiance 16², prefiltered 32² at 64 samples: it is a gradient and soft-edged boxes, so
// they resolve it, and its first-run precompute stays small); switching from it to another
// environment drops them again. Returns false when an environment is given but the pipeline has no
// EnvironmentCubemap pass (then `message` says so).
bool apply_environment(graph::PipelineDesc& desc, const std::optional<std::string>& env,
                       bool no_cache, std::string& message);

// One line about the IBL precompute of the records passes::ibl_bake_log() gained since index
// `first` ("" when none): how many products were baked or loaded from the disk cache, in how
// many ms. `facet render` logs it, so a second render shows the cache hit.
std::string ibl_summary(std::size_t first);

}  // namespace facet::app
