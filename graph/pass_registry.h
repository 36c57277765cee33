#pragma once
// The pass-type registry: each pass type declares itself once — slots, parameters, how its
// outputs are described, and a factory. The compiler, `--set`, the GUI and the generated docs
// all read these declarations. Plain C++, no GL (the factory's product is opaque here).
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "graph/params.h"
#include "graph/resource.h"

namespace facet {
struct Scene;
}

namespace facet::graph {

class Pass;  // graph/pass.h (runtime)

// A set that a pass may `"repeat"` over, registered by the host (passes/registry.cpp): the graph
// knows its name and, per scene, its elements; what an element means (a scene object, a cascade, a
// mip level) is the host's. Instance k of a repeated pass reads its element with
// PassContext::element().
struct RepeatSet {
    std::string name;  // "probes"
    std::string help;  // one line for docs and `facet graph --params`
    // The elements for a scene (nullptr: no scene), in instance order.
    std::function<std::vector<int>(const Scene*)> elements;
};

enum class SlotDir { Input, Output };
// Buffer: a buffer resource (ResourceDesc::buffer), never a texture. A buffer output is filled
// by the pass (SlotAccess::Written); a buffer input takes no texture unit.
enum class SlotKind { Color, Depth, Buffer };
// Input: Sampled (read as a texture). Output: Attachment (render target), or Written: the pass
// fills it itself (a CPU upload, a compute dispatch) and the executor does not attach it, so the
// pass's framebuffer holds only its attached scratch (a G-buffer of its own).
enum class SlotAccess { Sampled, Attachment, Written };
std::string_view slot_access_name(SlotAccess a);  // "sampled", "attachment", "written"
enum class SampleReq { Any, Single, Multi };
// How an output attachment starts: Clear (clear value from the pass's `clear_color` param, or
// depth 1), Preserve (keeps what an earlier writer left — drawing onto it; cleared if none),
// Overwrite (every pixel is written: nothing to load).
enum class OutputInit { Clear, Preserve, Overwrite };

struct SlotDecl {
    std::string name;
    SlotDir dir = SlotDir::Input;
    SlotKind kind = SlotKind::Color;
    SlotAccess access = SlotAccess::Sampled;
    SampleReq samples = SampleReq::Any;
    bool required = true;
    // Takes `name[]`: all instances of a repeated producer (inputs), or writes `name[]`, one
    // element per instance (outputs of a repeated pass).
    bool array = false;
    // What an optional input gets when nothing produces it (documentation + behaviour the pass
    // implements when PassContext::input() is null): e.g. "none", "black".
    std::string fallback;
    OutputInit init = OutputInit::Clear;
    // Outputs: the description of a resource the file does not describe (may follow params:
    // a depth map's size may be its `resolution` param). Null = must be described in `resources`.
    std::function<ResourceDesc(const ParamSet&)> default_desc;
    // How the file's "resources" entry may differ from default_desc. By default its format, size
    // and layers are what the slot produces (a different explicit value is E021 desc-conflict),
    // while samples are the file's choice within `samples` (SampleReq; E020 when violated).
    // True: default_desc only fills in what the file leaves out.
    bool desc_overridable = false;
    // Outputs written to persistent resources (precomputed data): never aliased, kept across
    // frames.
    bool persistent = false;
    // Inputs: also give the pass a cube (array) view of the resource (TextureView::cube), made
    // by the executor with the plan: a square 2D array of 6·n layers (the IBL products).
    bool cube_view = false;
    // Outputs with layers: each layer its own colour attachment (GL_COLOR_ATTACHMENT0 + layer),
    // not one layered attachment, so one draw writes every layer (a mask with two layers).
    bool layer_attachments = false;
    std::string help;
};

// A texture a pass type uses only inside its own execute() (a depth buffer of its own, a
// ping-pong target): the plan allocates it as a transient that lives during that pass only,
// aliased with other transients and counted in the memory report, so a pass allocates no
// texture itself. PassContext::scratch(name) gives it to the pass.
// With `buffer`, a GL buffer instead (a uniform block, a storage array sized by the scene):
// PassContext::scratch_buffer(name) gives it mapped, like a buffer output; the plan gives it a
// buffer of its own (never aliased: buffers are small) in bytes_buffers.
struct ScratchDecl {
    std::string name;
    // A buffer of `bytes` + `bytes_per_element` × the element count of the registered repeat
    // set `per_element_of` in the plan (CompileOptions::repeat_sets), at least `min_elements`
    // of them (a plan compiled for fewer elements than the frame's scene has still holds a
    // few). The texture fields below are unused.
    bool buffer = false;
    std::uint64_t bytes = 0, bytes_per_element = 0;
    std::string per_element_of;
    int min_elements = 0;
    Format format = Format::RGBA8;
    // Size: `scale` × the resolved size of the slot `relative_to` (an input or output of the
    // pass; the screen when "" or unbound), or fixed when width and height are > 0.
    std::string relative_to;
    double scale = 1.0;
    int width = 0, height = 0;
    // A square whose side is this int param's value (a height map's `ao_resolution`); overrides
    // the sizes above.
    std::string size_param;
    int mips = 1;
    // Layers; with `cube`, a cube map (6 layers: Skybox's stand-in for a missing environment).
    int layers = 1;
    bool cube = false;
    // Allocated only when this output slot is unbound ("" = always): a private target that a
    // bound output replaces (DebugView's depth).
    std::string unless_bound;
    // Attached to the pass's framebuffer (a depth format as its depth attachment, a colour one
    // after the colour outputs) and cleared (depth 1, colour 0) before execute().
    bool attach = false;
    // Kept for the plan's life, not aliased, counted as persistent: a table the pass fills once
    // per plan (in its first execute() after prepare()) and reads every frame after.
    bool persistent = false;
    // Allocated only when this repeat set (RepeatSet, CompileOptions::repeat_sets) has elements
    // for the scene ("" = always): memory only a scene of some kind needs.
    std::string only_with_set;
    std::string help;
};

struct PassType {
    std::string name;  // "PBRForward"
    std::string help;  // one line for docs and `facet graph --params`
    std::vector<SlotDecl> slots;
    std::vector<ScratchDecl> scratch;
    std::vector<ParamDecl> params;
    // Never culled even when its outputs do not reach the pipeline's output (dumps, readbacks).
    bool side_effect = false;
    // Needs a sub-pixel jitter of the camera's projection every frame (temporal AA): a host
    // whose plan holds such a pass jitters the projection (graph/runtime/jitter.h).
    bool jitter = false;
    std::function<std::unique_ptr<Pass>()> create;  // null in GL-free tests

    const SlotDecl* find_slot(std::string_view slot_name, SlotDir dir) const;
    const SlotDecl* find_slot(std::string_view slot_name) const;
    const ParamDecl* find_param(std::string_view param_name) const;
    const ScratchDecl* find_scratch(std::string_view scratch_name) const;
    // What a pass's lookups go through (PassContext::input, output, …): the declaration of a
    // slot, or std::logic_error naming the pass, the slot and the declared ones — a misspelt
    // slot name is a bug in the pass, never a silent fallback.
    const SlotDecl& declared_slot(std::string_view slot_name, SlotDir dir,
                                  std::string_view pass_name) const;
};

// What is wrong with a declaration, "" when nothing: names that are not lower-case identifiers,
// a slot (of one direction), scratch or param declared twice, a scratch sized relative to a slot
// that does not exist, a scratch buffer that can be empty or is larger than kMaxBufferBytes at
// its minimum, a param default of the wrong type or outside its range or choices.
std::string declaration_problem(const PassType& type);

class PassRegistry {
public:
    // Throws std::logic_error on a duplicate name or a declaration_problem() (a programming
    // error, not user input): a pass's slot and param names are checked once, at registration.
    // A scratch buffer's `per_element_of` must name a set registered before (add_set first).
    void add(PassType type);
    const PassType* find(std::string_view name) const;
    std::vector<std::string> names() const;  // sorted
    const std::vector<PassType>& types() const { return types_; }

    // Throws std::logic_error on a duplicate name.
    void add_set(RepeatSet set);
    const RepeatSet* find_set(std::string_view name) const;
    const std::vector<RepeatSet>& sets() const { return sets_; }
    // Every set's element count for a scene (CompileOptions::repeat_sets).
    std::map<std::string, int, std::less<>> set_sizes(const Scene* scene) const;

private:
    std::vector<PassType> types_;
    std::vector<RepeatSet> sets_;
};

}  // namespace facet::graph
