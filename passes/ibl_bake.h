#pragma once
// The GL work of DiffuseIrradiance and SpecularPrefilter as free functions, so the accuracy
// series (specular_convergence) and `facet bench` run exactly what the passes run.
#include <vector>

#include "core/gl/objects.h"
#include "core/gl/program_uniforms.h"
#include "core/gl/shader.h"
#include "graph/pass.h"

namespace facet::passes {

gl::ProgramDesc irradiance_program_desc();
gl::ProgramDesc prefilter_program_desc();
// SheenPrefilter's program: prefilter.comp with the Charlie distribution (IBL_CHARLIE); it takes
// bake_prefilter's uniforms, so bake_prefilter runs it too.
gl::ProgramDesc charlie_prefilter_program_desc();

// A bake program (irradiance or prefilter) by name, once after link: its uniforms, and its
// environment sampler (u_env) and output image (u_out) set to the units the bakes bind.
gl::ProgramUniforms bake_program_uniforms(const gl::Program& program, const gl::ProgramDesc& desc);

// Irradiance/π cube into `out` (a 6-layer rgba16f array) from the environment `env` (6 layers).
void bake_irradiance(const gl::ProgramUniforms& program, const graph::TextureView& env,
                     const graph::TextureView& out);
// Prefiltered levels into `out` (6 × levels layers, level l at roughness l / (levels − 1)).
void bake_prefilter(const gl::ProgramUniforms& program, const graph::TextureView& env,
                    const graph::TextureView& out, int samples);
// Roughness of level `level` of a `layers`-layer prefiltered resource.
float prefilter_roughness(int level, int levels);

// Error of N-sample prefiltering against a `reference`-sample one, for the speed/accuracy chart:
// relative RMS error (RMS of the difference / mean of the reference, luminance) over the
// texels of every level with roughness > 0; `max_level_error` is the worst level's.
struct ConvergencePoint {
    int samples = 0;
    double rms_relative = 0.0, max_level_error = 0.0;
    double bake_ms = 0.0;  // GPU+CPU wall time of the N-sample bake (glFinish)
};
std::vector<ConvergencePoint> specular_convergence(const graph::TextureView& env, int size,
                                                   int levels, const std::vector<int>& samples,
                                                   int reference = 4096);
// The smallest N of the series whose error is below `tolerance` (else the largest N).
int pick_samples(const std::vector<ConvergencePoint>& series, double tolerance);

}  // namespace facet::passes
