#pragma once
// PBRForward's program variants. Mesa's llvmpipe runs every arm of a branch under a mask even
// when its condition is uniform, so a shader that picks the shadow filter by uniform, or a
// sampler through an 8-way switch, makes every pixel pay for all of them (measured: 315 ms vs
// 8 ms without shadows on DamagedHelmet at 720p). What the frame uses is therefore compiled in
// as #defines, and the linked programs are kept by key so each one compiles once. ShadowMask uses
// the same shadow defines (it must see exactly PBRForward's lookup).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/gl/shader.h"
#include "graph/pass.h"
#include "passes/bound_program.h"
#include "passes/light_block.h"

namespace facet::passes {

struct ForwardVariant {
    bool ibl = false;           // FACET_IBL: the environment's ambient term
    bool visibility = false;    // USE_VISIBILITY: exact visibility instead of shadow maps
    bool map_lights = false;    // FACET_MAP_LIGHTS: some lights read a 2D shadow map
    bool cube_lights = false;   // FACET_CUBE_LIGHTS: some lights read a cube shadow map
    bool plain_lights = false;  // FACET_PLAIN_LIGHTS: some lights have no shadow
    bool ao = false;            // FACET_AO: screen-space AO (the `ao` input) on the ambient term
    int cascades = 1;        // FACET_SHADOW_CASCADES (> 1 only): the most cascades of a map light
    ShadowSettings shadows;  // FACET_SHADOW_FILTER / _RADIUS / _SAMPLES
    // The layered glTF lobes (common/layers.glsl), chosen per draw from its material, so that
    // draws without them run the program they always did.
    bool specular_ext = false;  // FACET_SPECULAR_EXT: KHR_materials_ior / _specular
    bool clearcoat = false;     // FACET_CLEARCOAT
    bool sheen = false;         // FACET_SHEEN
    bool transmission = false;  // FACET_TRANSMISSION: KHR_materials_transmission / _volume
    bool iridescence = false;   // FACET_IRIDESCENCE: KHR_materials_iridescence
    bool anisotropy = false;    // FACET_ANISOTROPY: KHR_materials_anisotropy
    // FACET_SHEEN_CUBE: the sheen's environment term reads SheenPrefilter's Charlie cube (the
    // `sheen_prefiltered` input); only with sheen and ibl (else the key drops it).
    bool sheen_cube = false;

    // A key that ignores what the variant does not read (the kernel of an unused filter, the
    // filter when no light has a map), so changing those does not compile another program.
    std::string key() const;
};

// The variant of a frame whose lights are `lights` (after LightBlock::update).
ForwardVariant forward_variant(const LightBlock& lights, const ShadowSettings& shadows, bool ibl,
                               bool visibility);

// The light groups of the variant the first frame most likely needs (every caster has its map
// when the pass reads that kind of map), built at prepare() so that a shader error shows there.
ForwardVariant likely_variant(const graph::PrepareContext& ctx);

gl::ProgramDesc forward_program_desc(const ForwardVariant& v);

// PBRForward's own inputs' units: the `visibility` input (forward.frag u_visibility), free
// between the material units (0-6) and the shadow maps (8, 9); the `ao` input (u_ao), clear of
// the IBL units (16-19), the layer maps (20-31) and the sheen and transmission units (32-34).
inline constexpr GLuint kVisibilityUnit = 7;
inline constexpr GLuint kAoUnit = 35;

// Everything a forward variant may read, by its GLSL name, with the unit or binding point that
// GpuScene::bind_material, LightBlock::bind, ForwardLayers and PBRForward bind it to. A variant
// that compiles a feature out lacks its names (skipped); a sampler or block active in a variant
// and missing here is refused when that variant is linked (bind_program_interface).
const ProgramInterface& forward_interface();

// The light-group and FACET_SHADOW_* defines of `v` (normalized), for any program that loops
// over the light groups of common/lights.glsl (PBRForward, ShadowMask).
void add_shadow_defines(const ForwardVariant& v, gl::ProgramDesc& desc);

// Linked programs by their desc (label and defines), each bound by name once, after its link
// (build_bound_program: a variant compiles features out, so each one is bound on its own).
// Cleared by the pass's prepare() (a shader reload); a GL program belongs to the context, so the
// cache lives in the pass, not in a static. The references stay valid until clear().
class ProgramCache {
public:
    // `where` names the pass in a ShaderError ("pass 'forward' (PBRForward)"); `iface` is what
    // the pass binds (used at the first get of a desc only).
    const BoundProgram& get(const gl::ProgramDesc& desc, const std::string& where,
                            std::vector<std::filesystem::path>& watched,
                            const ProgramInterface& iface);
    void clear() { programs_.clear(); }
    std::size_t size() const { return programs_.size(); }

private:
    std::map<std::string, BoundProgram> programs_;
};

}  // namespace facet::passes
