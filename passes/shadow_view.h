#pragma once
// What a shadow pass leaves for the passes that read its map, as graph data: each ShadowDepth /
// PointShadowDepth instance writes one ShadowViewRecord into its buffer output `view` (the file
// binds `shadow_view[]` / `shadow_cube_view[]`, one element per instance next to `shadow_map[]`
// / `shadow_cube[]`), and a receiver (PBRForward, ShadowMask, DebugView) reads the records of
// its `shadow_views` / `shadow_cube_views` inputs back on the CPU (BufferView: a persistent
// mapping) and pairs element k with element k of its map array. ShadowView is the per-light
// picture a receiver rebuilds from them (what LightBlock turns into shader records).
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>

#include "graph/pass.h"
#include "graph/pass_registry.h"

namespace facet::passes {

// One instance's record (std430-compatible layout, so a shader could read it as well).
struct ShadowViewRecord {
    std::int32_t valid = 0;     // 1: this frame's instance rendered its map (0: nothing to render)
    std::int32_t light = -1;    // the scene light (Scene::lights index)
    std::int32_t cascade = 0;   // which cascade of the light this map is (0: the first / only)
    std::int32_t cascades = 1;  // the light's cascade count (1: one map)
    std::int32_t perspective = 0;  // linear depth (spot: along the axis from `near`; point)
    std::int32_t pad0 = 0;
    std::uint64_t frame = 0;  // FrameData::frame_index it was written in (older: stale)
    // World → light clip space ([-1,1]^3): orthographic (directional), perspective (spot); unused
    // for a point light's cube.
    glm::mat4 light_view_proj{1.0f};
    glm::vec4 light_dir{0, -1, 0, 0};  // xyz: direction the light travels
    // World size of one texel; for spot and point maps at unit distance from the light.
    float texel_world = 0.0f;
    float depth_range = 1.0f;  // far - near of the light frustum (world units)
    float near = 0.0f;
    float split_far = 0.0f;  // cascades: the view depth where this cascade's slice ends
    float bias_constant = 0.0f, bias_slope = 0.0f, bias_normal = 0.0f, pad1 = 0.0f;
};
static_assert(std::is_trivially_copyable_v<ShadowViewRecord>);
static_assert(sizeof(ShadowViewRecord) == 144);

// What a receiver knows of one scene light's shadow, rebuilt from the records each frame.
struct ShadowView {
    bool valid = false;
    glm::mat4 light_view_proj{1.0f};
    glm::vec3 light_dir{0, -1, 0};
    float texel_world = 0.0f;
    float depth_range = 1.0f;
    bool perspective = false;
    float near = 0.0f;
    float bias_constant = 0.0f, bias_slope = 0.0f, bias_normal = 0.0f;
    graph::TextureView map;  // a layer of the 2D shadow array, or a cube of the cube array
    // Cascaded maps over consecutive slices of the view's depth, [0] being the one above; each
    // ends at view depth `split_far`. Empty: one map.
    struct Cascade {
        glm::mat4 light_view_proj{1.0f};
        float texel_world = 0.0f;
        float split_far = 0.0f;
        graph::TextureView map;
    };
    std::vector<Cascade> cascades;
};

// The shadow inputs of a receiver: its map arrays and their view buffers, in instance order.
struct ShadowInputs {
    std::vector<graph::TextureView> maps, cubes;
    std::vector<graph::BufferView> map_views, cube_views;
    // From the slots "shadow_maps", "shadow_cubes", "shadow_views", "shadow_cube_views".
    static ShadowInputs of(const graph::PassContext& ctx);
};

// Per scene light (`lights` entries), the views of this frame's records: element k of `views`
// describes the map element k of `maps`. Records that are invalid, from another frame, or
// without their map are left out (their light has no shadow).
void gather_shadow_views(const ShadowInputs& in, std::size_t lights, std::uint64_t frame,
                         std::vector<ShadowView>& out);

// Slot declarations: the shadow passes' `view` output, the receivers' two buffer inputs.
graph::SlotDecl shadow_view_output();
std::vector<graph::SlotDecl> shadow_view_inputs();
// The shadow filter params a receiver other than PBRForward repeats (ShadowMask, GroundShadow):
// shadow_filter, pcf_radius, poisson_samples with PBRForward's defaults, and the settings they
// describe.
std::vector<graph::ParamDecl> shadow_filter_params();
struct ShadowSettings filtered_shadow_settings(const graph::PassType& type,
                                               const graph::ParamSet& params);
// What every shadow receiver declares: `shadow_maps` and `shadow_cubes` (optional arrays, "no
// shadow" without them) and the two view inputs that go with them. The help texts default to a
// receiver that shades with them.
std::vector<graph::SlotDecl> shadow_receiver_inputs(
    std::string maps_help =
        "the ShadowDepth maps (a layer per shadow-casting directional or spot light)",
    std::string cubes_help =
        "the PointShadowDepth cube maps (a cube per shadow-casting point light)");
// A receiver that binds shadow maps without their views (or the reverse) gets no shadows: a
// warning naming the pass, at prepare.
void warn_unpaired_shadow_inputs(const graph::CompiledPass& pass);

}  // namespace facet::passes
