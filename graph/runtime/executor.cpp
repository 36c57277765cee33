// The executor: realizes a CompiledGraph (textures via ResourcePool, one framebuffer per pass,
// timer queries) when a plan arrives, and runs it every frame without allocating GL objects.
#include "graph/runtime/executor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>

#include "core/gl/debug.h"
#include "core/gl/objects.h"
#include "core/gl/pass_state.h"
#include "core/log.h"
#include "graph/runtime/dump.h"
#include "graph/runtime/gl_format.h"
#include "graph/runtime/gl_limits.h"
#include "graph/runtime/readback.h"
#include "graph/runtime/resource_pool.h"
#include "graph/runtime/timing.h"

namespace facet::graph {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

struct SlotViews {
    std::string_view slot;                 // into the plan or the pass type (both outlive this)
    const SlotBinding* binding = nullptr;  // null: a declared input the plan does not bind
    std::vector<TextureView> views;
    std::vector<BufferView> buffers;  // a buffer slot (SlotKind::Buffer) instead of views
    int first_unit = -1, units = 0;
};

struct Attachment {
    GLenum point = 0;  // GL_COLOR_ATTACHMENTi / GL_DEPTH_ATTACHMENT; GL_COLOR / GL_DEPTH on FBO 0
    int draw_buffer = 0;  // colour: the index glClearNamedFramebufferfv takes
    bool depth = false;
    const SlotBinding* binding = nullptr;
    TextureView view;  // what is attached
};

// A pass that returned with the GL state changed broke the contract of core/gl/pass_state.h;
// each difference is a GL error (tests fail on it) naming the pass. The next pass starts from
// the contract's state anyway.
void report_state_violations(const CompiledPass& cp) {
    for (const std::string& d : gl::pass_state_differences())
        gl::report_error(cp.name, "pass '" + cp.name + "' (" + cp.type_name +
                                      ") returned with the GL state changed: " + d);
}

// The levels of a texture a pass is the first to use (a level of a chain: that level only).
struct Poison {
    GLuint texture;
    Format format;
    int level, levels;
};

void poison_texture(const Poison& p) {
    for (int level = p.level; level < p.level + p.levels; ++level) {
        if (is_depth(p.format)) {
            const float zero = 0.0f;
            glClearTexImage(p.texture, level, GL_DEPTH_COMPONENT, GL_FLOAT, &zero);
        } else if (is_float(p.format)) {
            const float nan = std::numeric_limits<float>::quiet_NaN();
            const float value[4] = {nan, nan, nan, nan};
            glClearTexImage(p.texture, level, GL_RGBA, GL_FLOAT, value);
        } else {
            const float magenta[4] = {1.0f, 0.0f, 1.0f, 1.0f};
            glClearTexImage(p.texture, level, GL_RGBA, GL_FLOAT, magenta);
        }
    }
}

// Consecutive mip levels of one texture, as a slot lists them ("bloom.mip[1..3]" binds three
// level resources), become one view of those levels.
void merge_levels(std::vector<TextureView>& views, std::vector<int>* first_index = nullptr) {
    std::vector<TextureView> out;
    for (std::size_t k = 0; k < views.size(); ++k) {
        const TextureView& v = views[k];
        if (!out.empty() && v.texture != 0 && out.back().texture == v.texture &&
            out.back().layer == v.layer && v.level == out.back().level + out.back().levels) {
            out.back().levels += v.levels;
            out.back().desc.mips = out.back().levels;
            continue;
        }
        out.push_back(v);
        if (first_index) first_index->push_back(int(k));
    }
    views = std::move(out);
}

// One pass instance at run time: its Pass object, what the executor bound for it, and its
// timing history. Also the PassContext it sees.
class PassRuntime final : public PassContext {
public:
    const CompiledGraph* plan = nullptr;
    FrameData* const* current_frame =
        nullptr;  // the executor's frame pointer (null between frames)
    int index = -1;
    std::string name, type;  // identity across plans
    std::unique_ptr<Pass> object;

    std::vector<SlotViews> inputs, outputs, scratch_views;
    std::vector<Attachment> attachments;
    std::vector<DumpAttachment> dump_list;
    std::vector<GLenum> attached_points;  // currently attached to `fbo` (to detach on rebind)
    std::vector<GLenum> load_invalidate, store_invalidate;
    std::vector<Poison> poison;
    std::vector<BufferView> poison_buffers;  // buffers this pass is the first to use
    // Views made with the plan: inputs naming some levels of a chain, cube views (cube_view).
    std::vector<gl::Texture> level_views;
    gl::Framebuffer fbo;
    gl::Framebuffer level_fbo;  // target_level(): one level of an owned chain, made on first use
    GLenum level_point = 0;     // what level_fbo has attached
    gl::Framebuffer read_fbo;   // read_framebuffer(): an input as a blit source, on first use
    GLenum read_point = 0;      // what read_fbo has attached
    GLuint fbo_id = 0;
    bool has_attachments = false, default_fb = false;
    std::string broken;  // why this pass cannot run ("" = fine)
    bool warned_broken = false;
    Extent size;
    int element_value = -1;
    const std::vector<char>* history_valid_of = nullptr;  // the executor's, by resource
    std::vector<std::string>* content_tags = nullptr;     // the executor's, by resource

    QueryRing timer;
    SampleWindow cpu, gpu;

    const CompiledPass& pass() const override;
    // A slot the pass type does not declare is a bug in the pass: std::logic_error.
    void require_declared(std::string_view slot, SlotDir dir) const {
        const CompiledPass& cp = pass();
        if (cp.type) (void)cp.type->declared_slot(slot, dir, cp.name);
    }
    const TextureView* input(std::string_view slot) const override {
        require_declared(slot, SlotDir::Input);
        const SlotViews* s = find(inputs, slot);
        return s && !s->views.empty() && s->views[0].texture ? &s->views[0] : nullptr;
    }
    std::vector<TextureView> input_array(std::string_view slot) const override {
        require_declared(slot, SlotDir::Input);
        const SlotViews* s = find(inputs, slot);
        return s ? s->views : std::vector<TextureView>{};
    }
    const TextureView* output(std::string_view slot) const override {
        require_declared(slot, SlotDir::Output);
        const SlotViews* s = find(outputs, slot);
        return s && !s->views.empty() ? &s->views[0] : nullptr;
    }
    const BufferView* input_buffer(std::string_view slot) const override {
        require_declared(slot, SlotDir::Input);
        const SlotViews* s = find(inputs, slot);
        return s && !s->buffers.empty() ? &s->buffers[0] : nullptr;
    }
    std::vector<BufferView> input_buffers(std::string_view slot) const override {
        require_declared(slot, SlotDir::Input);
        const SlotViews* s = find(inputs, slot);
        return s ? s->buffers : std::vector<BufferView>{};
    }
    const BufferView* output_buffer(std::string_view slot) const override {
        require_declared(slot, SlotDir::Output);
        const SlotViews* s = find(outputs, slot);
        return s && !s->buffers.empty() ? &s->buffers[0] : nullptr;
    }
    GLuint framebuffer() const override { return fbo_id; }
    FrameData& frame() override;
    int element() const override { return element_value; }
    int input_unit(std::string_view slot) const override {
        require_declared(slot, SlotDir::Input);
        const SlotViews* s = find(inputs, slot);
        return s ? s->first_unit : -1;
    }
    Extent viewport() const override { return size; }
    const TextureView* scratch(std::string_view slot) const override {
        require_scratch(slot, false);
        if (const SlotViews* s = find(scratch_views, slot))
            return s->views.empty() ? nullptr : &s->views[0];
        return nullptr;  // declared, not allocated (its `unless_bound` output is bound)
    }
    const BufferView* scratch_buffer(std::string_view slot) const override {
        require_scratch(slot, true);
        const SlotViews* s = find(scratch_views, slot);
        return s && !s->buffers.empty() ? &s->buffers[0] : nullptr;
    }
    // A scratch texture (or buffer) of that name is declared, else std::logic_error.
    void require_scratch(std::string_view slot, bool buffer) const {
        const CompiledPass& cp = pass();
        const ScratchDecl* d = cp.type ? cp.type->find_scratch(slot) : nullptr;
        if (!d || d->buffer != buffer)
            throw std::logic_error("pass '" + cp.name + "' (" + cp.type_name + "): no scratch " +
                                   (buffer ? "buffer '" : "texture '") + std::string(slot) +
                                   "' declared");
    }

    void set_content_tag(std::string_view slot, std::string tag) override {
        const SlotBinding* b = pass().output(slot);
        if (!b)
            throw std::logic_error("pass '" + pass().name + "': set_content_tag: no output '" +
                                   std::string(slot) + "' bound");
        for (const int r : b->resources)
            (*content_tags)[std::size_t(r)] = tag;
    }
    std::string content_tag(std::string_view slot) const override {
        const SlotBinding* b = pass().input(slot);
        if (!b) b = pass().output(slot);
        if (!b || b->resources.empty() || !content_tags) return {};
        return (*content_tags)[std::size_t(b->resources.front())];
    }

    bool history_valid(std::string_view slot) const override {
        const SlotViews* s = find(inputs, slot);
        const CompiledPass& cp = pass();
        if (!s)
            throw std::logic_error("pass '" + cp.name + "' (" + cp.type_name + "): no input '" +
                                   std::string(slot) + "' declared");
        if (!s->binding || s->binding->resources.size() != 1 || !history_valid_of) return false;
        const int r = s->binding->resources.front();
        return plan->resources[std::size_t(r)].previous && (*history_valid_of)[std::size_t(r)] != 0;
    }

    GLuint target_level(const TextureView& target, int level) override {
        const TextureView* owned = nullptr;
        for (const auto* list : {&outputs, &scratch_views})
            for (const SlotViews& s : *list)
                for (const TextureView& v : s.views)
                    if (v.texture != 0 && v.texture == target.texture) owned = &v;
        const CompiledPass& cp = pass();
        const std::string who = "pass '" + cp.name + "' (" + cp.type_name + "): target_level";
        if (!owned)
            throw std::logic_error(who + ": the texture is not an output or scratch of this pass");
        const int base = std::max(0, owned->level);
        if (level < base || level >= base + std::max(1, owned->levels))
            throw std::logic_error(who + ": level " + std::to_string(level) +
                                   " is outside the chain");
        if (!level_fbo) level_fbo = gl::Framebuffer(cp.name + "/level");
        // A depth target (a height map) is the depth attachment, with no colour drawn.
        const bool depth = is_depth(owned->desc.format);
        const GLenum point = depth ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0;
        if (level_point != 0 && level_point != point)
            glNamedFramebufferTexture(level_fbo.id(), level_point, 0, 0);
        level_point = point;
        if (owned->layer >= 0)
            glNamedFramebufferTextureLayer(level_fbo.id(), point, target.texture, level,
                                           owned->layer);
        else
            glNamedFramebufferTexture(level_fbo.id(), point, target.texture, level);
        glNamedFramebufferDrawBuffer(level_fbo.id(), depth ? GL_NONE : GL_COLOR_ATTACHMENT0);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, level_fbo.id());
        // Level sizes of the physical texture: its level-0 size halved per level, at least 1.
        const int full_w = owned->desc.width << std::max(0, owned->level);
        const int full_h = owned->desc.height << std::max(0, owned->level);
        glViewport(0, 0, std::max(1, full_w >> level), std::max(1, full_h >> level));
        return level_fbo.id();
    }

    GLuint read_framebuffer(const TextureView& input) override {
        const TextureView* mine = nullptr;
        for (const SlotViews& s : inputs)
            for (const TextureView& v : s.views)
                if (v.texture != 0 && v.texture == input.texture) mine = &v;
        const CompiledPass& cp = pass();
        if (!mine)
            throw std::logic_error("pass '" + cp.name + "' (" + cp.type_name +
                                   "): read_framebuffer: the texture is not an input of this pass");
        if (!read_fbo) read_fbo = gl::Framebuffer(cp.name + "/read");
        const bool depth = is_depth(mine->desc.format);
        const GLenum point = depth ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0;
        if (read_point != 0 && read_point != point)
            glNamedFramebufferTexture(read_fbo.id(), read_point, 0, 0);
        if (mine->layer >= 0)
            glNamedFramebufferTextureLayer(read_fbo.id(), point, input.texture, 0, mine->layer);
        else
            glNamedFramebufferTexture(read_fbo.id(), point, input.texture, 0);
        read_point = point;
        glNamedFramebufferReadBuffer(read_fbo.id(), depth ? GL_NONE : GL_COLOR_ATTACHMENT0);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo.id());
        return read_fbo.id();
    }

private:
    static const SlotViews* find(const std::vector<SlotViews>& list, std::string_view slot) {
        for (const auto& s : list)
            if (s.slot == slot) return &s;
        return nullptr;
    }
};

const CompiledPass& PassRuntime::pass() const {
    return plan->passes[std::size_t(index)];
}
FrameData& PassRuntime::frame() {
    if (!*current_frame) throw std::logic_error("PassContext::frame() outside Executor::execute()");
    return **current_frame;
}

}  // namespace

struct Executor::Impl {
    bool has_plan = false;
    CompiledGraph plan;
    const Scene* scene = nullptr;
    std::vector<std::unique_ptr<PassRuntime>> passes;  // stable addresses: each is a PassContext
    ResourcePool pool;
    std::map<std::string, std::pair<GLuint, GLenum>, std::less<>> imports;
    bool bindings_dirty = false;
    RealizeStats stats;
    gl::VertexArray empty_vao;
    FrameData* frame = nullptr;
    const Scene* element_scene = nullptr;
    bool poison = false;
    DumpWriter* dump = nullptr;

    // Per resource: a previous frame ("x.prev") holding x's value at the end of the last frame.
    std::vector<char> history_valid;
    // Per resource: what its writer says it holds (PassContext::set_content_tag).
    std::vector<std::string> content_tags;

    bool timing = true;
    int window = 60;
    std::uint64_t frames = 0;
    SampleWindow frame_cpu, overhead;

    Impl() {
        frame_cpu.reset(window);
        overhead.reset(window);
    }

    TextureView view(int r) const {
        if (r < 0 || std::size_t(r) >= plan.resources.size())
            throw std::out_of_range("executor: no resource " + std::to_string(r));
        const CompiledResource& res = plan.resources[std::size_t(r)];
        TextureView v;
        v.desc = res.desc;
        v.resource = r;
        if (res.desc.buffer) return v;  // no texture: Executor::buffer()
        if (res.imported || res.physical < 0) {
            if (auto it = imports.find(res.name); it != imports.end()) {
                v.texture = it->second.first;
                v.target = it->second.second;
            } else {
                v.target = GL_TEXTURE_2D;  // texture 0: the default framebuffer
            }
        } else {
            v.texture = pool.texture(res.physical);
            v.target = pool.target(res.physical);
            v.layer = res.layer;
            if (res.level >= 0)
                v.level = res.level;
            else
                v.levels = std::max(1, res.desc.mips);  // the whole chain
        }
        return v;
    }

    BufferView buffer_view(int r) const {
        const CompiledResource& res = plan.resources[std::size_t(r)];
        BufferView b;
        b.resource = r;
        if (res.physical < 0) return b;
        b.buffer = pool.buffer(res.physical);
        b.data = pool.mapped(res.physical);
        b.bytes = res.desc.buffer_bytes;
        return b;
    }

    // Each repeated instance's element for scene `s` (the registered set's elements).
    void update_elements(const Scene* s) {
        element_scene = s;
        std::map<const RepeatSet*, std::vector<int>> cache;
        for (auto& rt : passes) {
            const CompiledPass& cp = plan.passes[std::size_t(rt->index)];
            rt->element_value = -1;
            if (cp.repeat.empty() || cp.instance < 0) continue;
            if (!cp.repeat_set || !cp.repeat_set->elements) {
                rt->element_value = cp.instance;  // a set the registry does not describe: its index
                continue;
            }
            auto it = cache.find(cp.repeat_set);
            if (it == cache.end())
                it = cache.emplace(cp.repeat_set, cp.repeat_set->elements(s)).first;
            const std::vector<int>& e = it->second;
            if (std::size_t(cp.instance) < e.size())
                rt->element_value = e[std::size_t(cp.instance)];
            else if (s)
                log::warn("pass '{}': instance {} of repeat \"{}\" has no element (the set has {})",
                          rt->name, cp.instance, cp.repeat, e.size());
        }
    }

    // A new plan's previous frames: invalid and black until a frame has written their source.
    void reset_history() {
        history_valid.assign(plan.resources.size(), 0);
        const float black[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        for (const CompiledResource& res : plan.resources)
            if (res.previous && res.physical >= 0 && res.desc.buffer) {
                if (std::byte* p = pool.mapped(res.physical))
                    std::memset(p, 0, std::size_t(res.desc.buffer_bytes));  // the fallback: zeros
            } else if (res.previous && res.physical >= 0)
                glClearTexImage(pool.texture(res.physical), 0,
                                is_depth(res.desc.format) ? GL_DEPTH_COMPONENT : GL_RGBA, GL_FLOAT,
                                black);
    }
    // After a frame: each history resource written this frame is copied to its previous frame.
    void keep_history(const std::vector<char>& ran) {
        for (std::size_t r = 0; r < plan.resources.size(); ++r) {
            const CompiledResource& prev = plan.resources[r];
            if (!prev.previous || prev.history < 0 || prev.physical < 0) continue;
            const CompiledResource& src = plan.resources[std::size_t(prev.history)];
            if (src.physical < 0 || std::none_of(src.writers.begin(), src.writers.end(),
                                                 [&](int k) { return ran[std::size_t(k)] != 0; }))
                continue;
            if (src.desc.buffer) {
                // Buffers are records their writers store through the mapping (BufferView):
                // copied the same way, so the next frame's readers see them without a wait.
                std::byte* to = pool.mapped(prev.physical);
                const std::byte* from = pool.mapped(src.physical);
                if (to && from)
                    std::memcpy(
                        to, from,
                        std::size_t(std::min(src.desc.buffer_bytes, prev.desc.buffer_bytes)));
                history_valid[r] = 1;
                continue;
            }
            glCopyImageSubData(pool.texture(src.physical), pool.target(src.physical), 0, 0, 0, 0,
                               pool.texture(prev.physical), pool.target(prev.physical), 0, 0, 0, 0,
                               src.desc.width, src.desc.height, 1);
            history_valid[r] = 1;
        }
    }

    void bind_pass(PassRuntime& rt);
    void bind_all() {
        for (auto& rt : passes)
            bind_pass(*rt);
        bindings_dirty = false;
    }
    void run(FrameData& frame);
};

void Executor::Impl::bind_pass(PassRuntime& rt) {
    const CompiledPass& cp = plan.passes[std::size_t(rt.index)];
    rt.inputs.clear();
    rt.outputs.clear();
    rt.scratch_views.clear();
    rt.attachments.clear();
    rt.dump_list.clear();
    rt.load_invalidate.clear();
    rt.store_invalidate.clear();
    rt.poison.clear();
    rt.poison_buffers.clear();
    rt.level_views.clear();
    rt.broken.clear();
    rt.warned_broken = false;

    // Inputs take texture units in the pass type's declaration order (a declared slot the plan
    // does not bind still reserves its unit, so units do not shift); undeclared ones follow.
    struct InputSlot {
        std::string_view name;
        const SlotBinding* binding;
    };
    std::vector<InputSlot> order;
    auto bound = [&](std::string_view name) -> const SlotBinding* {
        for (const auto& b : cp.inputs)
            if (b.slot == name) return &b;
        return nullptr;
    };
    if (cp.type)
        for (const auto& decl : cp.type->slots)
            if (decl.dir == SlotDir::Input) order.push_back({decl.name, bound(decl.name)});
    for (const auto& b : cp.inputs)
        if (std::none_of(order.begin(), order.end(),
                         [&](const InputSlot& i) { return i.binding == &b; }))
            order.push_back({b.slot, &b});
    int unit = int(PassContext::kFirstInputUnit);
    for (const InputSlot& in : order) {
        SlotViews s;
        s.slot = in.name;
        s.binding = in.binding;
        const SlotDecl* decl = cp.type ? cp.type->find_slot(in.name, SlotDir::Input) : nullptr;
        if (decl && decl->kind == SlotKind::Buffer) {
            // Read on the CPU through the mapping, or bound by the pass: no texture unit.
            if (in.binding)
                for (int r : in.binding->resources)
                    s.buffers.push_back(buffer_view(r));
            rt.inputs.push_back(std::move(s));
            continue;
        }
        if (in.binding)
            for (int r : in.binding->resources)
                s.views.push_back(view(r));
        merge_levels(s.views);
        for (TextureView& v : s.views) {
            const CompiledResource& res = plan.resources[std::size_t(v.resource)];
            if (res.level < 0 || res.physical < 0) continue;
            const ResolvedDesc& whole = plan.physical[std::size_t(res.physical)].desc;
            if (v.level == 0 && v.levels == whole.mips) continue;
            // Some levels of the chain: a view of exactly those (created with the plan, not
            // per frame).
            rt.level_views.push_back(gl::Texture::levels_of(
                v.texture, v.target, gl_format(whole.format).internal_format, v.level, v.levels,
                whole.layers, cp.name + "/" + std::string(s.slot)));
            const GLuint id = rt.level_views.back().id();
            const bool mipped = v.levels > 1;
            glTextureParameteri(id, GL_TEXTURE_MIN_FILTER,
                                mipped ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
            glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
            glTextureParameteri(id, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
            v.texture = id;
            v.level = 0;
        }
        // Cube (array) views of square 6·n-layer arrays, for inputs that ask for them.
        const SlotDecl* in_decl = cp.type ? cp.type->find_slot(in.name, SlotDir::Input) : nullptr;
        if (in_decl && in_decl->cube_view)
            for (TextureView& v : s.views) {
                if (v.texture == 0 || v.target != GL_TEXTURE_2D_ARRAY || v.layer >= 0 ||
                    v.desc.width != v.desc.height || v.desc.layers < 6 || v.desc.layers % 6 != 0)
                    continue;
                const GLenum cube_target =
                    v.desc.layers == 6 ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_CUBE_MAP_ARRAY;
                rt.level_views.push_back(gl::Texture::levels_of(
                    v.texture, cube_target, gl_format(v.desc.format).internal_format, v.level,
                    std::max(1, v.levels), v.desc.layers,
                    cp.name + "/" + std::string(s.slot) + " (cube)"));
                const GLuint id = rt.level_views.back().id();
                // With levels (the prefiltered roughnesses), a whole-number lod reads one level.
                glTextureParameteri(id, GL_TEXTURE_MIN_FILTER,
                                    v.levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
                glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
                glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
                glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
                v.cube = id;
            }
        s.first_unit = unit;
        // The elements of a layered array share one texture: one unit for all of them.
        const bool one_texture =
            !s.views.empty() &&
            std::all_of(s.views.begin(), s.views.end(), [&](const TextureView& v) {
                return v.layer >= 0 && v.texture == s.views.front().texture;
            });
        s.units = one_texture ? 1 : std::max<int>(1, int(s.views.size()));
        unit += s.units;
        rt.inputs.push_back(std::move(s));
    }

    // Outputs: every output is an attachment; colour ones in binding order.
    int color = 0;
    bool has_depth = false, has_textures = false;
    rt.default_fb = false;
    for (const auto& b : cp.outputs) {
        SlotViews s;
        s.slot = b.slot;
        s.binding = &b;
        const SlotDecl* decl = cp.type ? cp.type->find_slot(b.slot, SlotDir::Output) : nullptr;
        if (decl && decl->kind == SlotKind::Buffer) {
            for (const int r : b.resources)
                s.buffers.push_back(buffer_view(r));
            rt.outputs.push_back(std::move(s));
            continue;
        }
        for (const int r : b.resources)
            s.views.push_back(view(r));
        std::vector<int> first_index;
        merge_levels(s.views, &first_index);
        // A Written output is filled by the pass itself (upload, compute): never attached.
        const bool attach = !decl || decl->access != SlotAccess::Written;
        const bool per_layer = decl && decl->layer_attachments;
        for (std::size_t k = 0; k < s.views.size(); ++k) {
            const TextureView& v = s.views[k];
            rt.dump_list.push_back({&b, first_index[k], v});
            if (!attach) continue;
            if (per_layer && v.texture != 0 && v.layer < 0 && !is_depth(v.desc.format)) {
                // Each layer its own colour attachment (SlotDecl::layer_attachments).
                has_textures = true;
                for (int layer = 0; layer < std::max(1, v.desc.layers); ++layer) {
                    Attachment a;
                    a.binding = &b;
                    a.view = v;
                    a.view.layer = layer;
                    a.draw_buffer = color;
                    a.point = GLenum(GL_COLOR_ATTACHMENT0 + color++);
                    rt.attachments.push_back(a);
                    if (b.load == LoadOp::DontCare) rt.load_invalidate.push_back(a.point);
                    if (b.store == StoreOp::DontCare) rt.store_invalidate.push_back(a.point);
                }
                continue;
            }
            Attachment a;
            a.binding = &b;
            a.view = v;
            a.depth = is_depth(v.desc.format);
            if (v.texture == 0) {
                rt.default_fb = true;
                a.point = a.depth ? GL_DEPTH : GL_COLOR;
                a.draw_buffer = 0;
            } else {
                has_textures = true;
                if (a.depth) {
                    if (has_depth) rt.broken = "more than one depth output";
                    has_depth = true;
                    a.point = GL_DEPTH_ATTACHMENT;
                } else {
                    a.draw_buffer = color;
                    a.point = GLenum(GL_COLOR_ATTACHMENT0 + color++);
                }
            }
            rt.attachments.push_back(a);
            if (b.load == LoadOp::DontCare) rt.load_invalidate.push_back(a.point);
            if (b.store == StoreOp::DontCare) rt.store_invalidate.push_back(a.point);
        }
        rt.outputs.push_back(std::move(s));
    }
    rt.size = {};
    for (const auto& s : rt.outputs)
        for (const auto& v : s.views) {
            rt.size.width =
                rt.size.width == 0 ? v.desc.width : std::min(rt.size.width, v.desc.width);
            rt.size.height =
                rt.size.height == 0 ? v.desc.height : std::min(rt.size.height, v.desc.height);
        }
    // Scratch textures; attached ones join the framebuffer after the outputs (cleared).
    for (const auto& b : cp.scratch) {
        SlotViews s;
        s.slot = b.slot;
        s.binding = &b;
        for (const int r : b.resources) {
            if (plan.resources[std::size_t(r)].desc.buffer)
                s.buffers.push_back(buffer_view(r));
            else
                s.views.push_back(view(r));
        }
        const ScratchDecl* decl = cp.type ? cp.type->find_scratch(b.slot) : nullptr;
        if (decl && decl->attach && !s.views.empty() && !rt.default_fb) {
            Attachment a;
            a.binding = &b;
            a.view = s.views.front();
            a.depth = is_depth(a.view.desc.format);
            has_textures = true;
            if (a.depth) {
                if (has_depth) rt.broken = "a depth output and an attached depth scratch";
                has_depth = true;
                a.point = GL_DEPTH_ATTACHMENT;
            } else {
                a.draw_buffer = color;
                a.point = GLenum(GL_COLOR_ATTACHMENT0 + color++);
            }
            rt.attachments.push_back(a);
            rt.store_invalidate.push_back(a.point);
            if (rt.size.width == 0) rt.size = {a.view.desc.width, a.view.desc.height};
        }
        rt.scratch_views.push_back(std::move(s));
    }
    rt.has_attachments = !rt.attachments.empty();
    if (rt.default_fb && has_textures)
        rt.broken = "writes the default framebuffer and textures at once";

    if (has_textures && rt.broken.empty()) {
        if (!rt.fbo) {
            rt.fbo = gl::Framebuffer(cp.name);
            ++stats.framebuffers_created;
        } else {
            ++stats.framebuffers_reused;
        }
        for (GLenum p : rt.attached_points)
            glNamedFramebufferTexture(rt.fbo.id(), p, 0, 0);
        rt.attached_points.clear();
        std::vector<GLenum> draw;
        for (std::size_t k = 0; k < rt.attachments.size(); ++k) {
            const Attachment& a = rt.attachments[k];
            const TextureView& v = a.view;
            // An array element is one layer of the array's texture (a cube's first face: a
            // pass that writes cubes attaches each face itself).
            // A mip level range attaches its first level.
            if (v.layer >= 0)
                glNamedFramebufferTextureLayer(rt.fbo.id(), a.point, v.texture, v.level, v.layer);
            else
                glNamedFramebufferTexture(rt.fbo.id(), a.point, v.texture, v.level);
            rt.attached_points.push_back(a.point);
            if (!a.depth) draw.push_back(a.point);
        }
        if (draw.empty()) {
            glNamedFramebufferDrawBuffer(rt.fbo.id(), GL_NONE);
            glNamedFramebufferReadBuffer(rt.fbo.id(), GL_NONE);
        } else {
            glNamedFramebufferDrawBuffers(rt.fbo.id(), GLsizei(draw.size()), draw.data());
            glNamedFramebufferReadBuffer(rt.fbo.id(), draw[0]);
        }
        const GLenum status = glCheckNamedFramebufferStatus(rt.fbo.id(), GL_DRAW_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            rt.broken = log::format("framebuffer incomplete (status 0x{})", [status] {
                char buf[16];
                std::snprintf(buf, sizeof buf, "%04X", unsigned(status));
                return std::string(buf);
            }());
        rt.fbo_id = rt.fbo.id();
    } else {
        rt.fbo_id = 0;
    }
    if (!rt.broken.empty())
        log::error("pass '{}' ({}): {}; it will not run", cp.name, cp.type_name, rt.broken);

    // Transients first acquired by this pass (first use) get the debug poison.
    auto add_poison = [&](int r) {
        const CompiledResource& res = plan.resources[std::size_t(r)];
        if (res.first != rt.index || res.imported || res.physical < 0 || res.persistent ||
            plan.physical[std::size_t(res.physical)].persistent)
            return;
        if (res.desc.buffer) {
            rt.poison_buffers.push_back(buffer_view(r));
            return;
        }
        const GLuint tex = pool.texture(res.physical);
        const int level = std::max(0, res.level);
        const int levels = res.level >= 0 ? 1 : plan.physical[std::size_t(res.physical)].desc.mips;
        for (const auto& p : rt.poison)
            if (p.texture == tex && p.level == level) return;
        rt.poison.push_back({tex, res.desc.format, level, levels});
    };
    for (const auto& b : cp.inputs)
        for (int r : b.resources)
            add_poison(r);
    for (const auto& b : cp.outputs)
        for (int r : b.resources)
            add_poison(r);
    for (const auto& b : cp.scratch)
        for (int r : b.resources)
            add_poison(r);
}

void Executor::Impl::run(FrameData& f) {
    const auto t0 = Clock::now();
    if (bindings_dirty) bind_all();
    const Scene* s = f.scene ? f.scene : scene;
    if (s != element_scene) update_elements(s);

    frame = &f;
    struct FrameScope {
        Impl* impl;
        ~FrameScope() {
            impl->frame = nullptr;
            glDisable(GL_FRAMEBUFFER_SRGB);
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glBindVertexArray(0);
            glUseProgram(0);
        }
    } scope{this};

    const std::uint64_t frame_no = frames++;
    const bool record = timing && !dump;  // a dump frame's timings are not representative
    if (timing)
        for (auto& rt : passes)
            rt->timer.collect(rt->gpu, false);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);

    const bool check_state = gl::pass_state_check_enabled();
    double pass_cpu = 0.0;
    std::vector<char> ran(passes.size(), 0);  // by plan index, for keep_history
    for (auto& rtp : passes) {
        PassRuntime& rt = *rtp;
        const CompiledPass& cp = plan.passes[std::size_t(rt.index)];
        if (!rt.broken.empty()) {
            if (!rt.warned_broken) log::warn("skipping pass '{}': {}", cp.name, rt.broken);
            rt.warned_broken = true;
            continue;
        }
        if (!rt.object->needs_execute(rt)) continue;
        gl::DebugGroup group(cp.name);
        const auto tp = Clock::now();
        // The one state contract (core/gl/pass_state.h): whatever the pass before left.
        gl::establish_pass_state(empty_vao.id());
        if (poison)
            for (const Poison& p : rt.poison)
                poison_texture(p);
        if (poison)
            for (const BufferView& b : rt.poison_buffers)
                if (b.data) std::memset(b.data, 0xff, std::size_t(b.bytes));  // NaN floats

        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, rt.fbo_id);
        if (rt.has_attachments) glViewport(0, 0, rt.size.width, rt.size.height);
        // The default framebuffer keeps display-encoded values the pass writes itself.
        if (rt.fbo_id != 0)
            glEnable(GL_FRAMEBUFFER_SRGB);
        else
            glDisable(GL_FRAMEBUFFER_SRGB);
        for (const Attachment& a : rt.attachments) {
            if (a.binding->load != LoadOp::Clear) continue;
            if (a.depth)
                glClearNamedFramebufferfv(rt.fbo_id, GL_DEPTH, 0, &a.binding->clear_depth);
            else
                glClearNamedFramebufferfv(rt.fbo_id, GL_COLOR, a.draw_buffer,
                                          &a.binding->clear_color[0]);
        }
        // Poisoned frames keep the poison visible instead of letting the driver drop it.
        if (!poison && !rt.load_invalidate.empty())
            glInvalidateNamedFramebufferData(rt.fbo_id, GLsizei(rt.load_invalidate.size()),
                                             rt.load_invalidate.data());

        for (const SlotViews& in : rt.inputs) {
            for (int k = 0; k < in.units; ++k) {
                const GLuint unit = GLuint(in.first_unit + k);
                glBindTextureUnit(
                    unit, std::size_t(k) < in.views.size() ? in.views[std::size_t(k)].texture : 0);
                glBindSampler(unit, 0);
            }
        }

        if (record) rt.timer.begin(frame_no);
        try {
            rt.object->execute(rt);
        } catch (const std::exception& e) {
            if (record) rt.timer.end();
            log::error("pass '{}' ({}) failed: {}", cp.name, cp.type_name, e.what());
            throw;
        }
        if (record) rt.timer.end();
        ran[std::size_t(rt.index)] = 1;
        if (!gl::debug_output_active()) gl::drain_errors(cp.name);
        if (check_state) report_state_violations(cp);
        const double cpu = ms_since(tp);
        pass_cpu += cpu;
        if (record) rt.cpu.push(frame_no, cpu);

        if (dump && dump->wants(cp)) dump->write_pass(rt.index, cp, rt.dump_list, f);
        if (!poison && !rt.store_invalidate.empty())
            glInvalidateNamedFramebufferData(rt.fbo_id, GLsizei(rt.store_invalidate.size()),
                                             rt.store_invalidate.data());
    }
    keep_history(ran);
    if (record) {
        const double total = ms_since(t0);
        frame_cpu.push(frame_no, total);
        overhead.push(frame_no, std::max(0.0, total - pass_cpu));
    }
}

Executor::Executor() : impl_(std::make_unique<Impl>()) {}
Executor::~Executor() = default;

void Executor::set_plan(const CompiledGraph& graph, const Scene* scene) {
    Impl& m = *impl_;
    // 0. Textures this GL cannot create are refused before anything changes (last good plan).
    for (std::size_t i = 0; i < graph.physical.size(); ++i) {
        const std::string why =
            check_gl_limits(graph.physical[i].desc, physical_label(graph, int(i)), gl_limits());
        if (!why.empty()) throw GlLimitError(why);
    }
    CompiledGraph next = graph;

    // 1. Pass objects: keep those whose (name, type) survive, create the rest.
    std::vector<int> reuse(next.passes.size(), -1);
    std::vector<bool> claimed(m.passes.size(), false);
    std::vector<std::unique_ptr<Pass>> created(next.passes.size());
    for (std::size_t i = 0; i < next.passes.size(); ++i) {
        const CompiledPass& cp = next.passes[i];
        for (std::size_t j = 0; j < m.passes.size(); ++j) {
            if (!claimed[j] && m.passes[j]->name == cp.name && m.passes[j]->type == cp.type_name) {
                claimed[j] = true;
                reuse[i] = int(j);
                break;
            }
        }
        if (reuse[i] >= 0) continue;
        if (!cp.type || !cp.type->create)
            throw std::runtime_error("pass '" + cp.name + "': type '" + cp.type_name +
                                     "' has no runtime (factory)");
        created[i] = cp.type->create();
        if (!created[i])
            throw std::runtime_error("pass '" + cp.name + "': " + cp.type_name +
                                     " factory returned null");
    }

    // 2. prepare() everything before touching the current state, so a failure leaves the last
    // good pipeline running. Kept passes already re-prepared are prepared back for the old plan.
    for (std::size_t i = 0; i < next.passes.size(); ++i) {
        Pass* p = reuse[i] >= 0 ? m.passes[std::size_t(reuse[i])]->object.get() : created[i].get();
        try {
            p->prepare(PrepareContext{next.passes[i], next, scene});
        } catch (const std::exception& e) {
            log::error("pass '{}' ({}): prepare failed: {}", next.passes[i].name,
                       next.passes[i].type_name, e.what());
            if (m.has_plan) {
                for (std::size_t k = 0; k <= i; ++k) {
                    if (reuse[k] < 0) continue;
                    PassRuntime& old = *m.passes[std::size_t(reuse[k])];
                    try {
                        old.object->prepare(
                            PrepareContext{m.plan.passes[std::size_t(old.index)], m.plan, m.scene});
                    } catch (const std::exception& again) {
                        log::warn("pass '{}': could not return to the previous plan: {}", old.name,
                                  again.what());
                    }
                }
            }
            throw;
        }
    }

    // 3. Commit.
    RealizeStats stats;
    std::vector<std::unique_ptr<PassRuntime>> runtimes(next.passes.size());
    for (std::size_t i = 0; i < next.passes.size(); ++i) {
        if (reuse[i] >= 0) {
            runtimes[i] = std::move(m.passes[std::size_t(reuse[i])]);
            ++stats.passes_kept;
        } else {
            auto rt = std::make_unique<PassRuntime>();
            rt->name = next.passes[i].name;
            rt->type = next.passes[i].type_name;
            rt->object = std::move(created[i]);
            rt->cpu.reset(m.window);
            rt->gpu.reset(m.window);
            runtimes[i] = std::move(rt);
            ++stats.passes_created;
        }
        runtimes[i]->plan = &m.plan;
        runtimes[i]->current_frame = &m.frame;
        runtimes[i]->index = int(i);
        runtimes[i]->history_valid_of = &m.history_valid;
        runtimes[i]->content_tags = &m.content_tags;
    }
    m.passes = std::move(runtimes);  // passes that did not survive are destroyed here
    m.plan = std::move(next);
    m.scene = scene;
    m.has_plan = true;
    m.poison = m.plan.options.poison_transients;

    if (!m.empty_vao) m.empty_vao = gl::VertexArray("executor/empty vao");
    const auto pool_stats = m.pool.realize(m.plan);
    stats.textures_created = pool_stats.created;
    stats.textures_reused = pool_stats.reused;
    m.stats = stats;
    for (auto& rt : m.passes)
        if (m.timing && !rt->timer.created()) rt->timer.create(rt->name);
    m.reset_history();
    m.content_tags.assign(m.plan.resources.size(), std::string());
    m.bind_all();  // counts framebuffers into m.stats
    m.update_elements(scene);
    log::debug("executor: plan '{}': {} passes ({} kept), textures {} new / {} kept",
               m.plan.pipeline_name, m.passes.size(), stats.passes_kept, stats.textures_created,
               stats.textures_reused);
}

const CompiledGraph& Executor::plan() const {
    if (!impl_->has_plan) throw std::logic_error("Executor::plan() before set_plan()");
    return impl_->plan;
}
bool Executor::has_plan() const {
    return impl_->has_plan;
}
RealizeStats Executor::realize_stats() const {
    return impl_->stats;
}
GlObjectAccount Executor::gl_objects() const {
    GlObjectAccount a;
    const CompiledGraph& g = impl_->plan;
    for (std::size_t i = 0; i < impl_->pool.size() && i < g.physical.size(); ++i)
        (g.physical[i].desc.buffer ? a.buffers : a.textures) += 1;
    for (const auto& rt : impl_->passes) {
        a.views += int(rt->level_views.size());
        a.framebuffers += (rt->fbo ? 1 : 0) + (rt->level_fbo ? 1 : 0) + (rt->read_fbo ? 1 : 0);
    }
    return a;
}

void Executor::import_texture(const std::string& resource, GLuint texture, GLenum target) {
    if (texture == 0)
        impl_->imports.erase(resource);
    else
        impl_->imports[resource] = {texture, target};
    impl_->bindings_dirty = impl_->has_plan;
}

void Executor::execute(FrameData& frame) {
    if (!impl_->has_plan) throw std::logic_error("Executor::execute() before set_plan()");
    impl_->run(frame);
}

std::vector<std::filesystem::path> Executor::execute_with_dump(FrameData& frame,
                                                               const DumpOptions& options) {
    if (!impl_->has_plan) throw std::logic_error("Executor::execute_with_dump() before set_plan()");
    DumpWriter writer(options, impl_->plan);
    impl_->dump = &writer;
    try {
        impl_->run(frame);
    } catch (...) {
        impl_->dump = nullptr;
        throw;
    }
    impl_->dump = nullptr;
    return writer.finish(frame);
}

TextureView Executor::view(int resource) const {
    return impl_->view(resource);
}

BufferView Executor::buffer(int resource) const {
    if (resource < 0 || std::size_t(resource) >= impl_->plan.resources.size() ||
        !impl_->plan.resources[std::size_t(resource)].desc.buffer)
        throw std::out_of_range("executor: no buffer resource " + std::to_string(resource));
    return impl_->buffer_view(resource);
}

Image Executor::read_back(int resource, int layer) const {
    return to_float_rgba(read_texture_raw(impl_->view(resource), layer));
}

FrameReport Executor::report() const {
    const Impl& m = *impl_;
    FrameReport r;
    const std::uint64_t window = std::uint64_t(m.window);
    const std::uint64_t min_frame = m.frames > window ? m.frames - window : 0;
    r.frame_cpu_ms = m.frame_cpu.median(min_frame, &r.frames);
    r.executor_overhead_ms = m.overhead.median(min_frame);
    for (const auto& rt : m.passes) {
        PassTiming t;
        t.pass = rt->name;
        t.type = rt->type;
        t.cpu_ms = rt->cpu.median(min_frame, &t.cpu_samples);
        if (t.cpu_samples == 0) continue;
        t.gpu_ms = rt->gpu.median(min_frame, &t.gpu_samples);
        r.frame_gpu_ms += t.gpu_ms;
        r.passes.push_back(std::move(t));
    }
    return r;
}

void Executor::set_timing_window(int frames) {
    Impl& m = *impl_;
    m.window = std::max(1, frames);
    m.frame_cpu.reset(m.window);
    m.overhead.reset(m.window);
    for (auto& rt : m.passes) {
        rt->cpu.reset(m.window);
        rt->gpu.reset(m.window);
    }
}

void Executor::set_timing_enabled(bool on) {
    impl_->timing = on;
    if (on)
        for (auto& rt : impl_->passes)
            if (!rt->timer.created()) rt->timer.create(rt->name);
}

void Executor::flush_timings() {
    if (!impl_->timing) return;
    glFinish();
    for (auto& rt : impl_->passes)
        rt->timer.collect(rt->gpu, true);
}

void Executor::set_poison_transients(bool on) {
    impl_->poison = on;
}

std::vector<std::filesystem::path> Executor::watched_files() const {
    std::vector<std::filesystem::path> files;
    for (const auto& rt : impl_->passes)
        for (auto& f : rt->object->watched_files())
            if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
    return files;
}

}  // namespace facet::graph
