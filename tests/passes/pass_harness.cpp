#include "tests/passes/pass_harness.h"

#include <algorithm>
#include <cstring>

#include <stdexcept>

#include "graph/runtime/gl_format.h"
#include "passes/registry.h"

namespace facet::test {

TestTexture make_texture(const graph::ResolvedDesc& desc, const std::string& label) {
    TestTexture t;
    t.texture = graph::create_texture(desc, label);
    t.view.texture = t.texture.id();
    t.view.target = graph::texture_target(desc);
    t.view.desc = desc;
    t.view.levels = std::max(1, desc.mips);
    return t;
}

TestTexture make_float_texture(int width, int height, const std::vector<float>& rgba,
                               graph::Format format) {
    graph::ResolvedDesc d{format, width, height, 1, 1};
    TestTexture t = make_texture(d, "test/input");
    glTextureSubImage2D(t.texture.id(), 0, 0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    return t;
}

TestBuffer make_buffer(std::uint64_t bytes, const std::string& label) {
    constexpr GLbitfield flags =
        GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    TestBuffer b;
    b.buffer = gl::Buffer(label, GLsizeiptr(bytes), nullptr, flags | GL_DYNAMIC_STORAGE_BIT);
    b.view.buffer = b.buffer.id();
    b.view.bytes = bytes;
    b.view.data =
        static_cast<std::byte*>(glMapNamedBufferRange(b.buffer.id(), 0, GLsizeiptr(bytes), flags));
    if (!b.view.data) throw std::runtime_error("cannot map test buffer " + label);
    std::memset(b.view.data, 0, std::size_t(bytes));
    return b;
}

std::vector<float> read_rgba(const graph::TextureView& v) {
    std::vector<float> px(std::size_t(v.desc.width) * std::size_t(v.desc.height) * 4);
    glGetTextureImage(v.texture, 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * sizeof(float)),
                      px.data());
    return px;
}

std::vector<float> read_depth(const graph::TextureView& v) {
    std::vector<float> px(std::size_t(v.desc.width) * std::size_t(v.desc.height));
    // An array element (v.layer >= 0): its first layer only.
    glGetTextureSubImage(v.texture, 0, 0, 0, std::max(v.layer, 0), v.desc.width, v.desc.height, 1,
                         GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(px.size() * sizeof(float)),
                         px.data());
    return px;
}

PassHarness::PassHarness(const std::string& type_name, const std::string& instance_name) {
    type_ = passes::builtin_registry().find(type_name);
    if (!type_) throw std::runtime_error("no pass type " + type_name);
    pass_.name = instance_name.empty() ? type_name : instance_name;
    pass_.base_name = pass_.name;
    pass_.type_name = type_name;
    pass_.type = type_;
    for (const auto& p : type_->params)
        pass_.params.set(p.name, p.default_value);
    fbo_ = gl::Framebuffer("test/" + pass_.name);
}

PassHarness::~PassHarness() = default;

void PassHarness::set(const std::string& param, graph::ParamValue value) {
    if (!type_->find_param(param)) throw std::runtime_error("no param " + param);
    pass_.params.set(param, std::move(value));
}

void PassHarness::input(const std::string& slot, const graph::TextureView& view) {
    graph::TextureView v = view;
    // As the executor: a cube (array) view for inputs declared cube_view.
    const graph::SlotDecl* decl = type_->find_slot(slot, graph::SlotDir::Input);
    cube_views_.erase(slot);
    if (decl && decl->cube_view && v.texture && v.target == GL_TEXTURE_2D_ARRAY &&
        v.desc.width == v.desc.height && v.desc.layers >= 6 && v.desc.layers % 6 == 0) {
        gl::Texture cube = gl::Texture::levels_of(
            v.texture, v.desc.layers == 6 ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_CUBE_MAP_ARRAY,
            graph::gl_format(v.desc.format).internal_format, v.level, std::max(1, v.levels),
            v.desc.layers, "test/" + pass_.name + "/" + slot + " (cube)");
        glTextureParameteri(cube.id(), GL_TEXTURE_MIN_FILTER,
                            v.levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
        glTextureParameteri(cube.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(cube.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(cube.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        v.cube = cube.id();
        cube_views_[slot] = std::move(cube);
    }
    inputs_[slot] = v;
}

GLuint PassHarness::read_framebuffer(const graph::TextureView& in) {
    bool mine = false;
    for (const auto& [slot, v] : inputs_)
        mine = mine || (v.texture != 0 && v.texture == in.texture);
    if (!mine) throw std::logic_error("read_framebuffer: not an input of " + pass_.name);
    if (!read_fbo_) read_fbo_ = gl::Framebuffer("test/" + pass_.name + "/read");
    const bool depth = graph::is_depth(in.desc.format);
    glNamedFramebufferTexture(read_fbo_.id(), depth ? GL_COLOR_ATTACHMENT0 : GL_DEPTH_ATTACHMENT, 0,
                              0);
    glNamedFramebufferTexture(read_fbo_.id(), depth ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0,
                              in.texture, 0);
    glNamedFramebufferReadBuffer(read_fbo_.id(), depth ? GL_NONE : GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo_.id());
    return read_fbo_.id();
}

void PassHarness::input_array(const std::string& slot, std::vector<graph::TextureView> views) {
    arrays_[slot] = std::move(views);
}

const graph::TextureView& PassHarness::output(const std::string& slot,
                                              const graph::ResolvedDesc& desc) {
    const graph::SlotDecl* decl = type_->find_slot(slot, graph::SlotDir::Output);
    if (!decl) throw std::runtime_error("no output slot " + slot);
    TestTexture t = make_texture(desc, "test/" + pass_.name + "/" + slot);
    // As the executor: a Written output (the pass uploads it) is not attached.
    if (decl->access != graph::SlotAccess::Written && decl->layer_attachments &&
        !graph::is_depth(desc.format)) {
        // Each layer its own colour attachment, from GL_COLOR_ATTACHMENT0.
        for (int layer = 0; layer < std::max(1, desc.layers); ++layer)
            glNamedFramebufferTextureLayer(fbo_.id(), GLenum(GL_COLOR_ATTACHMENT0 + layer),
                                           t.texture.id(), 0, layer);
        color_layers_ = std::max(1, desc.layers);
    } else if (decl->access != graph::SlotAccess::Written) {
        const GLenum attachment =
            graph::is_depth(desc.format) ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0;
        glNamedFramebufferTexture(fbo_.id(), attachment, t.texture.id(), 0);
    }
    auto& stored = outputs_[slot] = std::move(t);
    prepared_ = false;
    return stored.view;
}

void PassHarness::input_buffers(const std::string& slot, std::vector<graph::BufferView> views) {
    const graph::SlotDecl* decl = type_->find_slot(slot, graph::SlotDir::Input);
    if (!decl || decl->kind != graph::SlotKind::Buffer)
        throw std::runtime_error("no buffer input slot " + slot);
    buffer_inputs_[slot] = std::move(views);
}

const graph::BufferView& PassHarness::buffer_output(const std::string& slot) {
    if (const auto it = buffer_outputs_.find(slot); it != buffer_outputs_.end())
        return it->second.view;
    const graph::SlotDecl* decl = type_->find_slot(slot, graph::SlotDir::Output);
    if (!decl || decl->kind != graph::SlotKind::Buffer || !decl->default_desc)
        throw std::runtime_error("no buffer output slot " + slot);
    const graph::ResourceDesc d = decl->default_desc(pass_.params);
    auto& stored = buffer_outputs_[slot] =
        make_buffer(d.buffer_bytes, "test/" + pass_.name + "/" + slot);
    return stored.view;
}

namespace {
std::map<GLuint, std::string>& harness_tags() {
    static std::map<GLuint, std::string> m;
    return m;
}
}  // namespace

void PassHarness::set_content_tag(std::string_view output_slot, std::string tag) {
    const graph::TextureView* out = output(output_slot);
    if (!out) throw std::logic_error("set_content_tag: no output " + std::string(output_slot));
    harness_tags()[out->texture] = std::move(tag);
}
std::string PassHarness::content_tag(std::string_view slot) const {
    const graph::TextureView* v = input(slot);
    if (!v) v = output(slot);
    return v ? tag_of(v->texture) : std::string();
}
std::string PassHarness::tag_of(GLuint texture) {
    const auto it = harness_tags().find(texture);
    return it == harness_tags().end() ? std::string() : it->second;
}

const graph::BufferView* PassHarness::input_buffer(std::string_view slot) const {
    (void)type_->declared_slot(slot, graph::SlotDir::Input, pass_.name);
    const auto it = buffer_inputs_.find(slot);
    return it == buffer_inputs_.end() || it->second.empty() ? nullptr : &it->second.front();
}
std::vector<graph::BufferView> PassHarness::input_buffers(std::string_view slot) const {
    (void)type_->declared_slot(slot, graph::SlotDir::Input, pass_.name);
    const auto it = buffer_inputs_.find(slot);
    return it == buffer_inputs_.end() ? std::vector<graph::BufferView>{} : it->second;
}
const graph::BufferView* PassHarness::output_buffer(std::string_view slot) const {
    (void)type_->declared_slot(slot, graph::SlotDir::Output, pass_.name);
    const auto it = buffer_outputs_.find(slot);
    return it == buffer_outputs_.end() ? nullptr : &it->second.view;
}

const graph::TextureView& PassHarness::output_layer(const std::string& slot,
                                                    const graph::TextureView& view) {
    if (!type_->find_slot(slot, graph::SlotDir::Output))
        throw std::runtime_error("no output slot " + slot);
    const GLenum attachment =
        graph::is_depth(view.desc.format) ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0;
    glNamedFramebufferTextureLayer(fbo_.id(), attachment, view.texture, 0, std::max(view.layer, 0));
    TestTexture t;
    t.view = view;
    auto& stored = outputs_[slot] = std::move(t);
    prepared_ = false;
    return stored.view;
}

void PassHarness::rebuild_plan() {
    graph_ = {};
    pass_.outputs.clear();
    for (auto& [slot, tex] : outputs_) {
        graph::CompiledResource r;
        r.name = pass_.name + "." + slot;
        r.desc = tex.view.desc;
        tex.view.resource = int(graph_.resources.size());
        graph_.resources.push_back(r);
        graph::SlotBinding b;
        b.slot = slot;
        b.resources = {tex.view.resource};
        pass_.outputs.push_back(b);
    }
    graph_.passes = {pass_};
}

// The type's scratch textures, sized as the compiler sizes them (relative to a bound slot, else
// the outputs' size), attached after the outputs like the executor does (GL_COLOR_ATTACHMENT1
// on: the harness's colour output, if any, is attachment 0).
void PassHarness::allocate_scratch(int width, int height, const Scene* scene) {
    for (const auto& [name, tex] : scratch_)
        if (tex.attach_point != GL_NONE)
            glNamedFramebufferTexture(fbo_.id(), tex.attach_point, 0, 0);
    scratch_.clear();
    GLenum next_color = GLenum(GL_COLOR_ATTACHMENT0 + std::max(1, color_layers_));
    for (const graph::ScratchDecl& d : type_->scratch) {
        if (d.buffer) continue;  // allocate_scratch_buffers()
        if (!d.unless_bound.empty() && outputs_.count(d.unless_bound)) continue;
        // As the compiler: a scratch of a set is allocated only when the scene has its elements.
        if (!d.only_with_set.empty()) {
            const auto sets = passes::builtin_registry().set_sizes(scene);
            const auto it = sets.find(d.only_with_set);
            if (it == sets.end() || it->second <= 0) continue;
        }
        int w = width, h = height;
        // relative_to names an input or an output of the type (checked at registration).
        const graph::TextureView* rel = nullptr;
        if (type_->find_slot(d.relative_to, graph::SlotDir::Input)) rel = input(d.relative_to);
        if (!rel && type_->find_slot(d.relative_to, graph::SlotDir::Output))
            rel = output(d.relative_to);
        if (rel) {
            w = rel->desc.width;
            h = rel->desc.height;
        }
        auto scaled = [&](int v) { return std::max(1, int(double(v) * d.scale + 0.5)); };
        if (!d.size_param.empty()) w = h = std::max(1, pass_.params.get_int(d.size_param));
        const bool by_param = !d.size_param.empty();
        graph::ResolvedDesc desc{d.format,
                                 by_param      ? w
                                 : d.width > 0 ? d.width
                                               : scaled(w),
                                 by_param       ? h
                                 : d.height > 0 ? d.height
                                                : scaled(h),
                                 1, d.cube ? 6 : std::max(1, d.layers)};
        desc.cube = d.cube;
        int full = 1;  // the compiler's clamp: no more levels than the size has
        while ((std::max(desc.width, desc.height) >> full) > 0)
            ++full;
        desc.mips = std::clamp(d.mips, 1, full);
        Scratch s;
        s.tex = make_texture(desc, "test/" + pass_.name + "/" + d.name);
        if (d.attach) {
            s.attach_point = graph::is_depth(d.format) ? GL_DEPTH_ATTACHMENT : next_color++;
            glNamedFramebufferTexture(fbo_.id(), s.attach_point, s.tex.texture.id(), 0);
        }
        scratch_[d.name] = std::move(s);
    }
}

void PassHarness::allocate_scratch_buffers(const Scene* scene) {
    const auto sizes = passes::builtin_registry().set_sizes(scene);
    for (const graph::ScratchDecl& d : type_->scratch) {
        if (!d.buffer) continue;
        int elements = 0;
        if (const auto it = sizes.find(d.per_element_of); it != sizes.end()) elements = it->second;
        const std::uint64_t bytes =
            d.bytes + d.bytes_per_element * std::uint64_t(std::max(elements, d.min_elements));
        const auto it = scratch_buffers_.find(d.name);
        if (it != scratch_buffers_.end() && it->second.view.bytes == bytes) continue;
        scratch_buffers_[d.name] = make_buffer(bytes, "test/" + pass_.name + "/" + d.name);
    }
}

const graph::BufferView* PassHarness::scratch_buffer(std::string_view name) const {
    const graph::ScratchDecl* d = type_->find_scratch(name);
    if (!d || !d->buffer)
        throw std::logic_error("pass type " + type_->name + " declares no scratch buffer '" +
                               std::string(name) + "'");
    const auto it = scratch_buffers_.find(name);
    return it == scratch_buffers_.end() ? nullptr : &it->second.view;
}

const graph::TextureView* PassHarness::scratch(std::string_view name) const {
    if (const graph::ScratchDecl* d = type_->find_scratch(name); d && d->buffer)
        throw std::logic_error("pass type " + type_->name + ": scratch '" + std::string(name) +
                               "' is a buffer (scratch_buffer())");
    if (!type_->find_scratch(name))
        throw std::logic_error("pass type " + type_->name + " declares no scratch '" +
                               std::string(name) + "'");
    const auto it = scratch_.find(name);
    return it == scratch_.end() ? nullptr : &it->second.tex.view;
}

GLuint PassHarness::target_level(const graph::TextureView& target, int level) {
    const graph::TextureView* owned = nullptr;
    for (const auto& [slot, tex] : outputs_)
        if (tex.view.texture == target.texture) owned = &tex.view;
    for (const auto& [name, s] : scratch_)
        if (s.tex.view.texture == target.texture) owned = &s.tex.view;
    if (!owned) throw std::logic_error("target_level: not an output or scratch of " + pass_.name);
    if (level < 0 || level >= std::max(1, owned->levels))
        throw std::logic_error("target_level: no level " + std::to_string(level));
    if (!level_fbo_) level_fbo_ = gl::Framebuffer("test/" + pass_.name + "/level");
    // As the executor: a depth target is the depth attachment, with no colour drawn.
    const bool depth = graph::is_depth(target.desc.format);
    glNamedFramebufferTexture(level_fbo_.id(), depth ? GL_COLOR_ATTACHMENT0 : GL_DEPTH_ATTACHMENT,
                              0, 0);
    glNamedFramebufferTexture(level_fbo_.id(), depth ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0,
                              target.texture, level);
    glNamedFramebufferDrawBuffer(level_fbo_.id(), depth ? GL_NONE : GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, level_fbo_.id());
    glViewport(0, 0, std::max(1, owned->desc.width >> level),
               std::max(1, owned->desc.height >> level));
    return level_fbo_.id();
}

void PassHarness::run(graph::FrameData& frame) {
    frame_ = &frame;
    for (const graph::SlotDecl& d : type_->slots)
        if (d.dir == graph::SlotDir::Output && d.kind == graph::SlotKind::Buffer)
            buffer_output(d.name);
    if (!pass_obj_) pass_obj_ = type_->create();
    rebuild_plan();
    bool has_color = false;
    int w = 0, h = 0;
    for (auto& [slot, tex] : outputs_) {
        w = tex.view.desc.width;
        h = tex.view.desc.height;
        const graph::SlotDecl* decl = type_->find_slot(slot, graph::SlotDir::Output);
        if (!graph::is_depth(tex.view.desc.format) && decl->access != graph::SlotAccess::Written)
            has_color = true;
    }
    allocate_scratch_buffers(frame.scene);
    if (!prepared_) {
        allocate_scratch(w, h, frame.scene);
        graph::PrepareContext pc{pass_, graph_, frame.scene};
        pass_obj_->prepare(pc);
        prepared_ = true;
    }
    // What the executor does before execute(): bind the framebuffer, set the viewport, apply
    // the outputs' load actions, clear the attached scratch.
    std::vector<GLenum> draw;
    if (has_color)
        for (int layer = 0; layer < std::max(1, color_layers_); ++layer)
            draw.push_back(GLenum(GL_COLOR_ATTACHMENT0 + layer));
    for (const auto& [name, s] : scratch_)
        if (s.attach_point != GL_NONE && s.attach_point != GL_DEPTH_ATTACHMENT)
            draw.push_back(s.attach_point);
    std::sort(draw.begin(), draw.end());
    if (draw.empty())
        glNamedFramebufferDrawBuffer(fbo_.id(), GL_NONE);
    else
        glNamedFramebufferDrawBuffers(fbo_.id(), GLsizei(draw.size()), draw.data());
    if (!outputs_.empty()) {
        const GLenum status = glCheckNamedFramebufferStatus(fbo_.id(), GL_DRAW_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("test framebuffer incomplete");
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, outputs_.empty() ? 0 : fbo_.id());
    glViewport(0, 0, w, h);
    viewport_ = {w, h};
    for (const auto& [name, s] : scratch_) {
        if (s.attach_point == GL_NONE) continue;
        if (s.attach_point == GL_DEPTH_ATTACHMENT) {
            const float one = 1.0f;
            glClearNamedFramebufferfv(fbo_.id(), GL_DEPTH, 0, &one);
        } else {
            const float zero[4] = {0, 0, 0, 0};
            const auto index =
                GLint(std::find(draw.begin(), draw.end(), s.attach_point) - draw.begin());
            glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, index, zero);
        }
    }
    for (auto& [slot, tex] : outputs_) {
        const graph::SlotDecl* decl = type_->find_slot(slot, graph::SlotDir::Output);
        if (decl->init == graph::OutputInit::Overwrite ||
            decl->access == graph::SlotAccess::Written ||
            (keep_preserved_ && decl->init == graph::OutputInit::Preserve))
            continue;
        if (graph::is_depth(tex.view.desc.format)) {
            const float one = 1.0f;
            glClearNamedFramebufferfv(fbo_.id(), GL_DEPTH, 0, &one);
        } else {
            glm::vec4 c = clear_color_;
            if (pass_.params.has("clear_color") && decl->init == graph::OutputInit::Clear)
                c = glm::vec4(pass_.params.get_vec3("clear_color"), 1.0f);
            glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, 0, &c[0]);
        }
    }
    pass_obj_->execute(*this);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
}

const graph::TextureView* PassHarness::input(std::string_view slot) const {
    (void)type_->declared_slot(slot, graph::SlotDir::Input, pass_.name);
    const auto it = inputs_.find(slot);
    return it == inputs_.end() ? nullptr : &it->second;
}

std::vector<graph::TextureView> PassHarness::input_array(std::string_view slot) const {
    (void)type_->declared_slot(slot, graph::SlotDir::Input, pass_.name);
    const auto it = arrays_.find(slot);
    return it == arrays_.end() ? std::vector<graph::TextureView>{} : it->second;
}

const graph::TextureView* PassHarness::output(std::string_view slot) const {
    (void)type_->declared_slot(slot, graph::SlotDir::Output, pass_.name);
    const auto it = outputs_.find(slot);
    return it == outputs_.end() ? nullptr : &it->second.view;
}

int PassHarness::input_unit(std::string_view slot) const {
    (void)type_->declared_slot(slot, graph::SlotDir::Input, pass_.name);
    int unit = int(graph::PassContext::kFirstInputUnit);
    for (const graph::SlotDecl& s : type_->slots) {
        if (s.dir != graph::SlotDir::Input) continue;
        if (s.kind == graph::SlotKind::Buffer) {
            if (s.name == slot) return -1;
            continue;
        }
        if (s.name == slot) return unit;
        int units = 1;
        if (const auto it = arrays_.find(s.name); it != arrays_.end() && !it->second.empty()) {
            const auto& v = it->second;
            const bool one_texture = std::all_of(v.begin(), v.end(), [&](const auto& e) {
                return e.layer >= 0 && e.texture == v.front().texture;
            });
            units = one_texture ? 1 : int(v.size());
        }
        unit += units;
    }
    return -1;
}

}  // namespace facet::test
