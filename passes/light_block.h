#pragma once
// The lights of a frame as shaders/common/lights.glsl declares them: a small std140 block
// (LightBlock: group counts, shadow filter, ambient) and a std430 storage buffer (LightBuffer)
// with every scene light, grouped by shadow kind, plus the two shadow textures (u_shadow_maps,
// the 2D array of the directional and spot maps; u_shadow_cubes, the cube array of the point
// maps) with a comparison sampler. The shaders carry no numbers: the binding points and units
// below are given to each program by those names (passes/scene_bindings.h light_interface), and
// tests/passes/block_layout_test.cpp checks the structs against the layout GL reports. Shared by
// PBRForward, ShadowMask, DebugView and GroundShadow; built once per frame. Both buffers are the
// plan's (scratch buffers every receiver type declares: light_block_scratch()), the light buffer
// sized by the scene's "light_records" set, so the plan grows with the scene (the host
// recompiles when the light count changes). A directional light with cascaded maps has one more
// record per cascade after the `total` lights: a copy of its own with that cascade's matrix,
// texel size and layer, so a receiver reads the cascade's map exactly as it reads a single map.
#include <algorithm>
#include <vector>

#include <glm/glm.hpp>

#include "core/gl/objects.h"
#include "graph/pass.h"
#include "graph/pass_registry.h"
#include "passes/shadow_view.h"

namespace facet::passes {

inline constexpr GLuint kLightBlockBinding = 3;                                // LightBlock
inline constexpr GLuint kLightBufferBinding = 4;                               // LightBuffer
inline constexpr GLuint kShadowMapUnit = graph::PassContext::kFirstInputUnit;  // u_shadow_maps
inline constexpr GLuint kShadowCubeUnit = kShadowMapUnit + 1;                  // u_shadow_cubes

enum class ShadowFilter { Hard = 0, Pcf = 1, Poisson = 2 };

struct LightDataStd430 {
    glm::vec4 position_range;
    glm::vec4 direction_type;
    glm::vec4 radiance;
    glm::vec4 cone;
    glm::mat4 shadow_matrix;
    glm::vec4 shadow_params;
    glm::vec4 cascade;      // x: cascade count (0 or 1: one map), y: the record of cascade 1
    glm::vec4 cascade_far;  // the view depth where cascade k's slice ends
};
struct LightBlockStd140 {
    glm::ivec4 config;         // lights with a 2D map, with a cube map, without, total
    glm::ivec4 shadow_config;  // filter, radius, Poisson samples, most cascades of a light
    glm::vec4 ambient;
    glm::vec4 view_depth;  // view depth of p = dot(xyz, p) + w (picks a cascade)
};
static_assert(sizeof(LightDataStd430) == 176);
static_assert(sizeof(LightBlockStd140) == 64);

struct ShadowSettings {
    ShadowFilter filter = ShadowFilter::Pcf;
    int radius = 1;
    int poisson_samples = 16;
};

// The light record of one scene light (no shadow: shadow fields zero).
LightDataStd430 light_record(const Light& light, int scene_index);

// The repeat set "light_records": one element per record the light buffer holds for a scene
// (each light's index; a cascaded directional caster's once per cascade). Nothing repeats over
// it: it sizes the receivers' light buffers (registered in passes/registry.cpp).
inline constexpr const char* kLightRecordsSet = "light_records";
std::vector<int> light_records(const Scene* scene);
graph::RepeatSet light_records_set();
// The records a plan compiled for fewer than this still holds (a test's hand-made set sizes).
inline constexpr int kMinLightRecords = 8;
// The scratch buffers of a receiver type: "light_block" (the std140 block) and "lights" (the
// std430 records, per element of "light_records").
std::vector<graph::ScratchDecl> light_block_scratch();

class LightBlock {
public:
    // The comparison sampler (not a plan resource: a sampler). Call from prepare().
    void create(std::string_view label);
    // Fills the pass's two scratch buffers (light_block_scratch) from the scene's lights and the
    // shadow views of the pass's inputs (this frame's records of `shadow_views` /
    // `shadow_cube_views`, each with the element of `shadow_maps` / `shadow_cubes` it
    // describes). More records than the plan's buffer holds (a plan compiled for another scene)
    // are left out, cascades first, and reported once.
    void update(const graph::PassContext& ctx, const graph::FrameData& frame,
                const ShadowInputs& in, const ShadowSettings& shadows, float ambient,
                bool shadows_enabled = true);
    // Per scene light, what the last update() read (valid: the light has a map).
    const std::vector<ShadowView>& shadow_views() const { return shadows_; }
    // Binds the block, the buffer and the shadow textures (with the comparison sampler).
    void bind() const;
    void unbind() const;
    const LightBlockStd140& block() const { return block_; }
    const std::vector<LightDataStd430>& lights() const { return lights_; }
    int map_lights() const { return block_.config.x; }
    int cube_lights() const { return block_.config.y; }
    int plain_lights() const { return block_.config.z; }
    // The most cascades any light with a 2D map uses (1: none cascaded).
    int max_cascades() const { return std::max(block_.shadow_config.w, 1); }
    // The shadow textures bound (0 if none).
    GLuint map_texture() const { return map_texture_; }
    GLuint cube_texture() const { return cube_texture_; }

private:
    // Keeps the first `capacity` records: drops the cascade records (their lights fall back to
    // one map), then lights from the end of the groups.
    void fit(std::size_t capacity, int& with_map, int& with_cube, int& plain);

    std::string label_;
    GLuint block_buffer_ = 0, light_buffer_ = 0;  // the plan's scratch buffers (this frame)
    bool warned_capacity_ = false;
    gl::Sampler compare_sampler_;
    LightBlockStd140 block_{};
    std::vector<LightDataStd430> lights_;
    std::vector<LightDataStd430> cascade_records_;
    std::vector<ShadowView> shadows_;
    GLuint map_texture_ = 0, cube_texture_ = 0;
};

}  // namespace facet::passes
