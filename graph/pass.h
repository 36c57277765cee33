#pragma once
// The runtime side of a pass type: an object the executor creates once per pass instance
// (via PassType::create), prepares once (shaders, static buffers) and executes every frame.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/gl/gl.h"
#include "core/scene/scene.h"
#include "graph/plan.h"

namespace facet {
class GpuScene;
}

namespace facet::graph {

// A realized resource as a pass sees it.
struct TextureView {
    GLuint texture = 0;
    GLenum target =
        0;  // GL_TEXTURE_2D, GL_TEXTURE_2D_MULTISAMPLE, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_CUBE_MAP
    ResolvedDesc desc;  // the resource's own description (one element of an array)
    int resource = -1;  // index into CompiledGraph::resources
    // An array element: its first layer in `texture` (GL_TEXTURE_2D_ARRAY or
    // GL_TEXTURE_CUBE_MAP_ARRAY holding every element; a cube takes 6). -1: the whole texture.
    int layer = -1;
    // The mip levels of `texture` this view covers: [level, level + levels). `desc` is the size
    // of `level` (desc.mips == levels). An output ("bloom.mip[2]") is the resource's texture at
    // its level (the framebuffer attaches `level`); an input naming only some levels of a chain
    // is a GL texture view of exactly those, so level 0 of `texture` is the first level read.
    int level = 0;
    int levels = 1;
    // Inputs declared `cube_view` (SlotDecl): a cube map (6 layers) or cube map array view of
    // `texture` with the same levels, made by the executor with the plan (0 otherwise).
    GLuint cube = 0;
};

// What a shadow pass leaves for the passes after it, per scene light.
struct ShadowView {
    bool valid = false;
    // World → light clip space ([-1,1]^3): orthographic (directional), perspective (spot); unused
    // for a point light's cube.
    glm::mat4 light_view_proj{1.0f};
    glm::vec3 light_dir{0, -1, 0};  // direction the light travels
    // World size of one texel; for spot and point maps (`perspective`) at unit distance from
    // the light (the receiver scales it by its distance).
    float texel_world = 0.0f;
    float depth_range = 1.0f;  // far - near of the light frustum (world units)
    // Spot and point maps store linear depth: along the axis from `near` (spot), or the
    // distance to the light (point, near 0), over depth_range.
    bool perspective = false;
    float near = 0.0f;
    float bias_constant = 0.0f, bias_slope = 0.0f, bias_normal = 0.0f;
    TextureView map;  // a layer of the 2D shadow array, or a cube of the cube array
    // Cascaded maps: the light's maps over consecutive slices of the view's depth, [0] being the
    // one above; each ends at view depth `split_far` (a receiver uses the first whose slice
    // holds it). Empty: one map. What a cascade means is the shadow pass's; the graph only
    // carries it from the pass that writes it to the passes that read it.
    struct Cascade {
        glm::mat4 light_view_proj{1.0f};
        float texel_world = 0.0f;
        float split_far = 0.0f;
        TextureView map;
    };
    std::vector<Cascade> cascades;
};

// Per-frame data every pass can read (and shadow passes write into `shadows`).
struct FrameData {
    const Scene* scene = nullptr;
    const GpuScene* gpu = nullptr;
    Camera camera;
    glm::mat4 view{1.0f}, projection{1.0f};
    Extent screen;
    std::uint64_t frame_index = 0;
    // Sub-pixel jitter (graph/runtime/jitter.h) when the plan has a pass that asks for it:
    // `projection` is jittered by `jitter` pixels; `unjittered_projection` is the camera's own
    // (what reprojection between frames uses). Without jitter both are the same.
    glm::vec2 jitter{0.0f};
    glm::mat4 unjittered_projection{1.0f};
    std::vector<ShadowView> shadows;  // indexed by scene light index (size = scene lights)
};

class PassContext {
public:
    virtual ~PassContext() = default;
    virtual const CompiledPass& pass() const = 0;
    const ParamSet& params() const { return pass().params; }
    // The single texture bound to an input slot; nullptr when the slot's fallback applies.
    virtual const TextureView* input(std::string_view slot) const = 0;
    // All textures of an array input (e.g. shadow_maps), in instance order. Empty = fallback.
    virtual std::vector<TextureView> input_array(std::string_view slot) const = 0;
    virtual const TextureView* output(std::string_view slot) const = 0;
    // The framebuffer holding this pass's attachment outputs, bound as GL_DRAW_FRAMEBUFFER with
    // load actions applied and the viewport set to the attachments' size. 0 if no attachments.
    virtual GLuint framebuffer() const = 0;
    virtual FrameData& frame() = 0;
    // A texture unit a pass may use for its inputs without clashing with material units.
    static constexpr GLuint kFirstInputUnit = 8;

    // --- Added by the executor (defaults keep hand-written test contexts compiling) ---
    // A repeated instance's element of its set (RepeatSet::elements for the frame's scene, at
    // pass().instance): e.g. for "shadow_lights" the scene light it renders (an index into
    // Scene::lights and FrameData::shadows). -1 for passes that are not repeated, or when the
    // set has fewer elements than the plan has instances (a warning is logged).
    virtual int element() const { return -1; }
    // The texture unit the executor bound an input slot to before execute(): input slots take
    // units from kFirstInputUnit in the pass type's declaration order, an array slot one unit
    // per element (at least one). -1 for an unknown slot. A fallback slot keeps its unit, with
    // no texture bound to it.
    virtual int input_unit(std::string_view /*slot*/) const { return -1; }
    // Size of the attachments (the viewport the executor set); {0,0} without attachments.
    virtual Extent viewport() const { return {}; }
    // A scratch texture the type declares (PassType::scratch), allocated by the plan for this
    // pass only (contents undefined at the start unless attached, which clears it). nullptr when
    // its `unless_bound` output is bound; throws std::logic_error for a name the type does not
    // declare (a misspelling is a bug, not a fallback).
    virtual const TextureView* scratch(std::string_view /*name*/) const { return nullptr; }
    // Rendering into one mip level of a chain this pass owns (a downsample / upsample chain in
    // its scratch or outputs): binds as GL_DRAW_FRAMEBUFFER a framebuffer of the executor's
    // whose only attachment is level `level` of `target` (colour attachment 0), sets the
    // viewport to that level's size and returns the framebuffer. framebuffer() is unchanged;
    // bind it again for the pass's own attachments. Throws std::logic_error for a texture that
    // is not an output or scratch of this pass, or a level it does not have.
    virtual GLuint target_level(const TextureView& /*target*/, int /*level*/) {
        throw std::logic_error("target_level: not supported by this context");
    }
    // Reading an input as a framebuffer (the source of a blit): binds as GL_READ_FRAMEBUFFER a
    // framebuffer of the executor's whose only attachment is level 0 of `input` (colour
    // attachment 0 and read buffer, or the depth attachment for a depth format) and returns it.
    // Throws std::logic_error for a texture that is not an input of this pass.
    virtual GLuint read_framebuffer(const TextureView& /*input*/) {
        throw std::logic_error("read_framebuffer: not supported by this context");
    }
    // Whether an input bound to a history's previous frame ("x.prev") holds what x was at the
    // end of the last frame. False on the first frame after a (re)allocation — the first frame,
    // a resize, a recompile — when the texture is black: implement the slot's declared
    // fallback. False for an input that is not a previous frame; throws std::logic_error for a
    // slot the pass type does not declare.
    virtual bool history_valid(std::string_view /*slot*/) const { return false; }
};

// Compile-time context for prepare(): the pass's params and plan entry, nothing per-frame.
struct PrepareContext {
    const CompiledPass& pass;
    const CompiledGraph& graph;
    const Scene* scene = nullptr;
};

class Pass {
public:
    virtual ~Pass() = default;
    // Once after creation and again when the plan changes (recompile, resize). Loads shaders
    // and creates static GL objects; throws gl::ShaderError / std::runtime_error on failure.
    virtual void prepare(const PrepareContext&) {}
    virtual void execute(PassContext& ctx) = 0;
    // Passes that only fill persistent resources return false once their data is current.
    virtual bool needs_execute(const PassContext&) const { return true; }
    // Files whose change should trigger a reload (shaders).
    virtual std::vector<std::filesystem::path> watched_files() const { return {}; }
};

}  // namespace facet::graph
