#pragma once
// The runtime side of a pass type: an object the executor creates once per pass instance
// (via PassType::create), prepares once (shaders, static buffers) and executes every frame.
#include <cstddef>
#include <cstdint>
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

// A realized buffer resource as a pass sees it: a GL buffer mapped for the CPU persistently and
// coherently (read and write), so a writer stores its record with plain memory writes and a
// reader reads it back without a copy or a wait; `buffer` binds it as a UBO/SSBO as well.
// Created zero-filled with the plan; it keeps what its last writer stored.
struct BufferView {
    GLuint buffer = 0;
    std::byte* data = nullptr;
    std::uint64_t bytes = 0;
    int resource = -1;  // index into CompiledGraph::resources
    // The buffer's contents as a T (a trivially copyable record); nullptr when it is smaller.
    template <typename T> T* as() const {
        return data && bytes >= sizeof(T) ? reinterpret_cast<T*>(data) : nullptr;
    }
};

// Per-frame data every pass can read: what the host owns (scene, camera, time). What passes
// give each other goes through the graph (textures, buffers).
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
};

class PassContext {
public:
    virtual ~PassContext() = default;
    virtual const CompiledPass& pass() const = 0;
    const ParamSet& params() const { return pass().params; }
    // The single texture bound to an input slot; nullptr when the slot's fallback applies.
    virtual const TextureView* input(std::string_view slot) const = 0;
    // All textures of an array input (`x[]`), in instance order. Empty = fallback.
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
    // pass().instance): what it means is the host's (the set's registration). -1 for passes
    // that are not repeated, or when the
    // set has fewer elements than the plan has instances (a warning is logged).
    virtual int element() const { return -1; }
    // The texture unit the executor bound an input slot to before execute(): input slots take
    // units from kFirstInputUnit in the pass type's declaration order, an array slot one unit
    // per element (at least one). -1 for an unknown slot. A fallback slot keeps its unit, with
    // no texture bound to it.
    virtual int input_unit(std::string_view /*slot*/) const { return -1; }
    // Buffer slots (SlotKind::Buffer): the buffer bound to an input (nullptr: fallback), all
    // buffers of an array input in instance order (empty: fallback), and an output's buffer.
    // Buffer inputs take no texture unit.
    virtual const BufferView* input_buffer(std::string_view /*slot*/) const { return nullptr; }
    virtual std::vector<BufferView> input_buffers(std::string_view /*slot*/) const { return {}; }
    virtual const BufferView* output_buffer(std::string_view /*slot*/) const { return nullptr; }
    // A content tag per resource, kept by the executor for the plan: a writer says what it
    // stored in an output slot's resources (a precompute's recipe key), a reader asks for the
    // tag of an input slot's (first) resource, so a pass can tell whether what it derived from
    // its inputs is current. "" until a writer sets one; a new plan starts with none.
    virtual void set_content_tag(std::string_view /*output_slot*/, std::string /*tag*/) {}
    virtual std::string content_tag(std::string_view /*slot*/) const { return {}; }
    // Size of the attachments (the viewport the executor set); {0,0} without attachments.
    virtual Extent viewport() const { return {}; }
    // A scratch texture the type declares (PassType::scratch), allocated by the plan for this
    // pass only (contents undefined at the start unless attached, which clears it). nullptr when
    // its `unless_bound` output is bound; throws std::logic_error for a name the type does not
    // declare (a misspelling is a bug, not a fallback).
    virtual const TextureView* scratch(std::string_view /*name*/) const { return nullptr; }
    // A scratch buffer the type declares (ScratchDecl::buffer), mapped like a buffer output, of
    // the size the plan gave it (BufferView::bytes: its set's count in the plan, which may be
    // fewer elements than this frame's scene has: write no more than `bytes`). Contents are
    // undefined at the start (zeros when created, 0xff bytes when poisoning is on): write before
    // reading. Throws std::logic_error for a name the type does not declare as a scratch buffer
    // (and scratch() for a scratch buffer's name).
    virtual const BufferView* scratch_buffer(std::string_view /*name*/) const { return nullptr; }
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
