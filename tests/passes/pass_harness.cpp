#include "tests/passes/pass_harness.h"

#include <algorithm>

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
    inputs_[slot] = view;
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
    if (decl->access != graph::SlotAccess::Written) {
        const GLenum attachment =
            graph::is_depth(desc.format) ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0;
        glNamedFramebufferTexture(fbo_.id(), attachment, t.texture.id(), 0);
    }
    auto& stored = outputs_[slot] = std::move(t);
    prepared_ = false;
    return stored.view;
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
void PassHarness::allocate_scratch(int width, int height) {
    for (const auto& [name, tex] : scratch_)
        if (tex.attach_point != GL_NONE)
            glNamedFramebufferTexture(fbo_.id(), tex.attach_point, 0, 0);
    scratch_.clear();
    GLenum next_color = GL_COLOR_ATTACHMENT1;
    for (const graph::ScratchDecl& d : type_->scratch) {
        if (!d.unless_bound.empty() && outputs_.count(d.unless_bound)) continue;
        int w = width, h = height;
        const graph::TextureView* rel = d.relative_to.empty() ? nullptr : input(d.relative_to);
        if (!rel && !d.relative_to.empty()) rel = output(d.relative_to);
        if (rel) {
            w = rel->desc.width;
            h = rel->desc.height;
        }
        auto scaled = [&](int v) { return std::max(1, int(double(v) * d.scale + 0.5)); };
        graph::ResolvedDesc desc{d.format, d.width > 0 ? d.width : scaled(w),
                                 d.height > 0 ? d.height : scaled(h), 1, 1};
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

const graph::TextureView* PassHarness::scratch(std::string_view name) const {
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
    glNamedFramebufferTexture(level_fbo_.id(), GL_COLOR_ATTACHMENT0, target.texture, level);
    glNamedFramebufferDrawBuffer(level_fbo_.id(), GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, level_fbo_.id());
    glViewport(0, 0, std::max(1, owned->desc.width >> level),
               std::max(1, owned->desc.height >> level));
    return level_fbo_.id();
}

void PassHarness::run(graph::FrameData& frame) {
    frame_ = &frame;
    if (frame.scene && frame.shadows.size() < frame.scene->lights.size())
        frame.shadows.resize(frame.scene->lights.size());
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
    if (!prepared_) {
        allocate_scratch(w, h);
        graph::PrepareContext pc{pass_, graph_, frame.scene};
        pass_obj_->prepare(pc);
        prepared_ = true;
    }
    // What the executor does before execute(): bind the framebuffer, set the viewport, apply
    // the outputs' load actions, clear the attached scratch.
    std::vector<GLenum> draw;
    if (has_color) draw.push_back(GL_COLOR_ATTACHMENT0);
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
    const auto it = inputs_.find(slot);
    return it == inputs_.end() ? nullptr : &it->second;
}

std::vector<graph::TextureView> PassHarness::input_array(std::string_view slot) const {
    const auto it = arrays_.find(slot);
    return it == arrays_.end() ? std::vector<graph::TextureView>{} : it->second;
}

const graph::TextureView* PassHarness::output(std::string_view slot) const {
    const auto it = outputs_.find(slot);
    return it == outputs_.end() ? nullptr : &it->second.view;
}

}  // namespace facet::test
