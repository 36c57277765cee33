#pragma once
// What the image-based-lighting passes share.
//
// Design: each IBL product (environment cube, irradiance cube, prefiltered cube levels, BRDF LUT)
// is a *persistent graph resource* that the executor allocates like any other (an immutable 2D
// array of 6 layers, one per cube face; the compiler never aliases it and `facet graph` lists it
// as persistent). The producers write it with compute shaders and return false from
// needs_execute() once it is current; the consumers sample it through the cube view the
// executor makes of that storage for inputs declared `cube_view` (TextureView::cube). The
// roughness levels of the prefiltered maps are the mip levels of their resource (level l at
// size >> l), written level by level with image stores; the environment has a full mip chain
// (generated after its bake) that filtered importance sampling and the irradiance read.
//
// Every product carries a *content key* (a recipe string: the HDR file's content hash or the
// procedural sky, the params, the keys of its inputs). It names the on-disk cache entry and lets
// a consumer notice that its input changed.
#include <chrono>
#include <string>
#include <vector>

#include "core/gl/objects.h"
#include "core/gl/program_uniforms.h"
#include "core/gl/shader.h"
#include "graph/pass.h"
#include "graph/pass_registry.h"

namespace facet::passes {

// Texture units the IBL consumers bind their views to: after the shadow maps (units 8..15).
inline constexpr GLuint kIblIrradianceUnit = 16;
inline constexpr GLuint kIblPrefilteredUnit = 17;
inline constexpr GLuint kIblBrdfLutUnit = 18;
inline constexpr GLuint kIblEnvironmentUnit = 19;

// 64-bit FNV-1a, as 16 hex digits.
std::string hash_hex(const void* data, std::size_t bytes);
std::string hash_hex(const std::string& s);
// FNV-1a of a file's bytes (throws std::runtime_error naming the file when unreadable).
std::string file_hash_hex(const std::filesystem::path& path);

// The cube view of an input declared with cube_view (0 when there is none).
inline GLuint cube_of(const graph::TextureView* v) {
    return v ? v->cube : 0;
}
int mip_levels(int size);

// One record per bake (or cache load) of an IBL product, for tests, `facet bench` and logs.
struct IblBakeRecord {
    std::string pass, type, key;
    bool cache_hit = false;
    double ms = 0.0;  // CPU wall time including glFinish: the one-time cost
};
std::vector<IblBakeRecord>& ibl_bake_log();

// The common skeleton of the four producers: once per plan (or when an input's content key
// changes) either load the output from the disk cache or bake it, then publish its key.
class IblBakePass : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override;
    bool needs_execute(const graph::PassContext& ctx) const override;
    void execute(graph::PassContext& ctx) override;
    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

protected:
    IblBakePass(std::string output_slot, std::vector<std::string> input_slots)
        : output_slot_(std::move(output_slot)), input_slots_(std::move(input_slots)) {}
    virtual void prepare_programs(const graph::PrepareContext& ctx) = 0;
    // Extra recipe text (e.g. the HDR file's content hash); "" for none. Called at execute.
    virtual std::string source_key(const graph::PassContext&) const { return ""; }
    virtual void bake(graph::PassContext& ctx, const graph::TextureView& out) = 0;
    std::vector<std::filesystem::path> watched_;

private:
    std::string upstream_keys(const graph::PassContext& ctx, bool* known) const;
    std::string output_slot_;
    std::vector<std::string> input_slots_;
    bool done_ = false;
    GLuint baked_texture_ = 0;
    std::string baked_upstream_;
};

// SpecularPrefilter and SheenPrefilter: bake_prefilter (passes/ibl_bake.h) of the environment
// with the program `desc()` gives (GGX or Charlie importance sampling), `samples` per texel.
class CubePrefilterPass final : public IblBakePass {
public:
    explicit CubePrefilterPass(gl::ProgramDesc (*desc)())
        : IblBakePass("prefiltered", {"environment"}), desc_(desc) {}

private:
    void prepare_programs(const graph::PrepareContext& ctx) override;
    void bake(graph::PassContext& ctx, const graph::TextureView& out) override;
    gl::ProgramDesc (*desc_)();
    gl::Program program_;
    gl::ProgramUniforms uniforms_;
};

// Declares the `no_cache` param every producer has.
graph::ParamDecl param_no_cache();

// The `environment` input every IBL product reads: the EnvironmentCubemap cube.
graph::SlotDecl environment_cube_input();
// An input of an IBL product read as a cube (cube_view): `what` the fallback and help say.
graph::SlotDecl cube_input(std::string name, std::string fallback, std::string help);
// A persistent RGBA16F cube output (6 layers) of `size` (a param), with the `levels` param as
// its mip levels when per_level: the shape of the irradiance and prefiltered products.
graph::SlotDecl persistent_cube_output(std::string name, std::string help, bool per_level);

}  // namespace facet::passes
