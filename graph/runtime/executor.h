#pragma once
// Realizes a CompiledGraph as GL textures and framebuffers (once; again only for what a
// resize or recompile changes) and runs it: per pass a debug group, a timer query, the
// framebuffer bound with its load actions, execute(), discards. Optional dumps and timing.
//
// What a pass's execute() can rely on (the contract for pass authors):
//  - ctx.framebuffer() is bound as GL_DRAW_FRAMEBUFFER with the viewport set to the
//    attachments' size (ctx.viewport()); Clear outputs are already cleared to clear_color /
//    clear_depth, Load outputs hold what the previous writer left. Colour outputs are
//    GL_COLOR_ATTACHMENT0.. in the order of CompiledPass::outputs, depth is the depth
//    attachment; draw buffers are set. An output on an imported resource without a host
//    texture is the default framebuffer (framebuffer() == 0).
//  - State at entry: the pass state of core/gl/pass_state.h (blend, depth test, cull, scissor,
//    stencil, polygon offset, depth clamp off; depth func LESS; depth and colour writes on),
//    program 0 and an empty VAO bound (a fullscreen triangle from gl_VertexID needs nothing
//    else). GL_FRAMEBUFFER_SRGB is on for executor-owned attachments (srgba8 targets store the
//    encoding of the linear values a shader writes) and off for the default framebuffer.
//  - State at exit: a pass may change that state while it runs and restores it before it
//    returns (gl::restore_pass_state(), passes' reset_gl_state()). The executor checks it
//    after every pass in debug builds, with FACET_CHECK_GL_STATE=1 and in every test, and
//    reports each difference as a GL error naming the pass.
//  - Slot lookups: input(), input_array(), output(), input_unit() and scratch() of a name the
//    pass type does not declare throw std::logic_error (PassType::declared_slot); a declared
//    but unbound slot is the fallback (null / empty).
//  - Inputs are bound: slot k of the pass type's declared inputs sits on ctx.input_unit(slot)
//    (from PassContext::kFirstInputUnit), sampler 0. ctx.input(slot) is null for a fallback
//    (SlotBinding::fallback, nothing bound on its unit): implement the declared fallback.
//    Textures have one level, linear filtering and clamp-to-edge; use a sampler object for
//    anything else (never change an input's texture parameters: aliasing shares them).
//  - Buffers: ctx.output_buffer(slot) / input_buffer(slot) / input_buffers(slot) are mapped
//    GL buffers (BufferView) created zero-filled with the plan (poisoned with 0xff bytes on
//    first use when poisoning is on); a writer stores its whole record every frame.
//  - Framebuffers and views are the executor's: an input declared cube_view comes with a cube
//    (array) view (TextureView::cube); ctx.read_framebuffer(input) is a blit source,
//    ctx.target_level() one level of an owned chain; an output declared layer_attachments has
//    each layer as its own colour attachment. Private textures are scratch (PassType::scratch),
//    private buffers scratch buffers (ctx.scratch_buffer(): mapped, sized by the plan).
//  - Repeated instances: ctx.element() is the instance's element of its set (the registry's
//    RepeatSet::elements for the frame's scene: what an element means is the host's);
//    CompiledPass::instance is the instance index.
//  - History: an input bound to "x.prev" holds x as the last frame left it (the executor copies
//    x into it after each frame). ctx.history_valid(slot) is false on the first frame of a plan
//    (first frame, resize, recompile), when the texture is black: implement the fallback.
//  - Do not use GL_TIME_ELAPSED queries (the executor's timer is active around execute()),
//    allocate no GL objects in execute(), and build programs in prepare() so that a failure
//    leaves the pass as it was (prepare() must not half-replace its programs).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "graph/pass.h"
#include "graph/plan.h"

namespace facet::graph {

struct PassTiming {
    std::string pass;
    double gpu_ms = 0.0;  // median over the window
    double cpu_ms = 0.0;
    std::string type;                      // pass type name
    int gpu_samples = 0, cpu_samples = 0;  // samples behind the medians
};

struct FrameReport {
    int frames = 0;  // frames in the median window
    double frame_cpu_ms = 0.0, frame_gpu_ms = 0.0;
    double executor_overhead_ms = 0.0;  // CPU time of execute() beyond the passes' own
    // One per pass of the current plan that executed in the window, in plan order. GPU
    // results arrive a few frames late (never waited for); flush_timings() collects them all.
    // frame_gpu_ms is the sum of the passes' GPU medians.
    std::vector<PassTiming> passes;
    std::string to_json() const;
};

struct DumpOptions {
    std::filesystem::path dir;
    std::string only_pass;  // "" = every pass; else a base or instance name
};

// What the last set_plan() created and what it kept (tests: "rebuild only what changed").
struct RealizeStats {
    int textures_created = 0, textures_reused = 0;
    int framebuffers_created = 0, framebuffers_reused = 0;
    int passes_created = 0, passes_kept = 0;
};

// The GL objects the executor holds for its current plan: one texture per physical texture of
// the plan (its memory report), the views it made of them (levels of a chain, cube views) and
// its framebuffers (one per pass with attachments, plus those target_level() and
// read_framebuffer() made). A pass allocates none (tests/runtime/object_census_test.cpp counts
// live GL objects against this).
struct GlObjectAccount {
    int textures = 0, views = 0, framebuffers = 0;
    int buffers = 0;  // buffer resources (ResourceDesc::buffer), one GL buffer each
};

class Executor {
public:
    Executor();
    ~Executor();
    // Takes a new plan. Keeps pass objects whose (name, type) survive, re-prepares them, and
    // reallocates only textures whose physical description changed. Throws on a pass's
    // prepare() failure, leaving the previous plan in place (last good pipeline).
    void set_plan(const CompiledGraph& graph, const Scene* scene);
    const CompiledGraph& plan() const;  // throws std::logic_error before the first set_plan
    bool has_plan() const;
    RealizeStats realize_stats() const;
    GlObjectAccount gl_objects() const;

    // A host texture for an imported resource (e.g. a persistent history texture the host
    // owns). An imported resource without one is the default framebuffer: texture 0, FBO 0.
    // texture 0 removes the import. view() reflects it at once, passes from the next execute().
    void import_texture(const std::string& resource, GLuint texture, GLenum target = GL_TEXTURE_2D);

    // Runs one frame.
    void execute(FrameData& frame);
    // Executes one frame with dumps after each pass (or the one named). Returns files written.
    std::vector<std::filesystem::path> execute_with_dump(FrameData& frame, const DumpOptions& dump);

    // The texture of a resource (after realize); the output is find_resource(plan().output).
    TextureView view(int resource) const;
    // The mapped buffer of a buffer resource; throws std::out_of_range for any other index.
    BufferView buffer(int resource) const;
    // Reads a resource back as float RGBA (rows top to bottom): colour values as stored
    // (8-bit formats exactly k/255, sRGB ones still encoded), depth as (d, d, d, 1).
    // Multisampled resources are resolved into a temporary texture first; `layer` picks one
    // layer of an array. Throws std::out_of_range for a bad index.
    Image read_back(int resource, int layer = 0) const;

    FrameReport report() const;          // medians over the last `timing_window` frames
    void set_timing_window(int frames);  // default 60
    void set_timing_enabled(bool on);    // default on
    // Waits for the GPU (glFinish) and collects every outstanding timer query: call before a
    // final report() (`facet render --stats`), never in a frame loop.
    void flush_timings();
    // Debug fill of every transient when first acquired in a frame (NaN for float formats,
    // magenta for 8-bit, depth 0). Defaults to the plan's options.poison_transients.
    void set_poison_transients(bool on);
    // Files the passes depend on (shaders), for hot reload.
    std::vector<std::filesystem::path> watched_files() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace facet::graph
