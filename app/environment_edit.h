#pragma once
// The viewer panel's Environment section as plain edits of a PipelineDesc (no ImGui here, so the
// rules are testable): the environment file (or the procedural sky) of every EnvironmentCubemap
// pass, and one intensity and one rotation applied to both the lighting (PBRForward's
// ibl_intensity / ibl_rotation) and the background (Skybox's intensity / rotation), which must
// agree or the reflections no longer match the sky.
#include <string>

#include "graph/pipeline_desc.h"

namespace facet::app {

struct EnvironmentSettings {
    bool available = false;  // the pipeline has an EnvironmentCubemap pass
    std::string env;         // the file, or the procedural name ("sky", "uniform") without one
    float intensity = 1.0f;  // PBRForward's ibl_intensity (Skybox's when there is no PBRForward)
    float rotation = 0.0f;   // degrees about +Y
};
EnvironmentSettings environment_settings(const graph::PipelineDesc& desc);

// `env` as for --env (FILE.hdr, "sky", "uniform"): false and `message` when it is not usable
// (the pipeline is then unchanged).
bool set_environment(graph::PipelineDesc& desc, const std::string& env, std::string& message);
void set_environment_intensity(graph::PipelineDesc& desc, float intensity);
void set_environment_rotation(graph::PipelineDesc& desc, float degrees);

// Whether a dropped file is an environment (a Radiance .hdr) for a pipeline that takes one.
bool is_environment_path(const std::string& path);

}  // namespace facet::app
