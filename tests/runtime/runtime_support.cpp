#include "tests/runtime/runtime_support.h"

#include "core/gl/pass_state.h"

#include <cstring>
#include <fstream>
#include <stdexcept>

#include "core/gl/shader.h"
#include "tests/support/gl_fixture.h"

namespace facet::test::rt {
namespace fs = std::filesystem;
using namespace facet::graph;

// ---------------------------------------------------------------- PlanBuilder

PlanBuilder::PlanBuilder(std::string name, Extent screen) {
    g_.pipeline_name = std::move(name);
    g_.file = "<hand-built " + g_.pipeline_name + ">";
    g_.options.screen = screen;
}

int PlanBuilder::resource(const std::string& name, Format format, int width, int height,
                          int samples, int layers) {
    CompiledResource r;
    r.name = name;
    r.desc = {format, width ? width : g_.options.screen.width,
              height ? height : g_.options.screen.height, samples, layers};
    g_.resources.push_back(r);
    return int(g_.resources.size()) - 1;
}

int PlanBuilder::persistent(const std::string& name, Format format, int width, int height) {
    const int r = resource(name, format, width, height);
    g_.resources[std::size_t(r)].persistent = true;
    return r;
}

int PlanBuilder::imported(const std::string& name, Format format, int width, int height) {
    const int r = resource(name, format, width, height);
    g_.resources[std::size_t(r)].imported = true;
    return r;
}

int PlanBuilder::pass(const std::string& name, const PassType& type, ParamSet params) {
    CompiledPass p;
    p.name = name;
    p.base_name = name;
    p.type_name = type.name;
    p.type = &type;
    p.file_index = int(g_.passes.size());
    p.params = std::move(params);
    p.pointer = "/passes/" + std::to_string(g_.passes.size());
    g_.passes.push_back(std::move(p));
    return int(g_.passes.size()) - 1;
}

int PlanBuilder::instance(const std::string& base, int i, const PassType& type, ParamSet params) {
    const int p = pass(base + "[" + std::to_string(i) + "]", type, std::move(params));
    g_.passes[std::size_t(p)].base_name = base;
    g_.passes[std::size_t(p)].instance = i;
    // Repeated over the scene's shadow-casting lights, as the host's "shadow_lights" set does.
    static const RepeatSet shadow_casters{
        "shadow_lights", "test: every shadow-casting light",
        [](const Scene* s) { return s ? s->shadow_light_indices() : std::vector<int>{}; }};
    g_.passes[std::size_t(p)].repeat = shadow_casters.name;
    g_.passes[std::size_t(p)].repeat_set = &shadow_casters;
    return p;
}

void PlanBuilder::input(int pass, const std::string& slot, std::vector<int> resources) {
    SlotBinding b;
    b.slot = slot;
    b.resources = std::move(resources);
    g_.passes[std::size_t(pass)].inputs.push_back(std::move(b));
}

void PlanBuilder::fallback(int pass, const std::string& slot) {
    SlotBinding b;
    b.slot = slot;
    b.fallback = true;
    g_.passes[std::size_t(pass)].inputs.push_back(std::move(b));
}

SlotBinding& PlanBuilder::output(int pass, const std::string& slot, std::vector<int> resources,
                                 LoadOp load) {
    SlotBinding b;
    b.slot = slot;
    b.resources = std::move(resources);
    b.load = load;
    auto& outs = g_.passes[std::size_t(pass)].outputs;
    outs.push_back(std::move(b));
    return outs.back();
}

void PlanBuilder::culled(const std::string& name, const std::string& reason) {
    g_.culled.push_back({name, reason});
}

CompiledGraph PlanBuilder::build(bool alias) const {
    CompiledGraph g = g_;
    g.options.alias = alias;
    for (auto& r : g.resources) {
        r.first = r.last = -1;
        r.writers.clear();
        r.readers.clear();
        r.physical = -1;
    }
    for (std::size_t p = 0; p < g.passes.size(); ++p) {
        auto use = [&](int r, bool write) {
            auto& res = g.resources[std::size_t(r)];
            if (res.first < 0) res.first = int(p);
            res.last = int(p);
            (write ? res.writers : res.readers).push_back(int(p));
        };
        for (const auto& b : g.passes[p].inputs)
            for (int r : b.resources)
                use(r, false);
        for (const auto& b : g.passes[p].outputs)
            for (int r : b.resources)
                use(r, true);
    }
    if (g.output < 0 && !g.resources.empty()) g.output = int(g.resources.size()) - 1;
    // The output and persistent resources are kept to the end of the frame.
    for (std::size_t r = 0; r < g.resources.size(); ++r) {
        auto& res = g.resources[r];
        if (res.imported) continue;
        const bool keep = res.persistent || int(r) == g.output;
        int shared = -1;
        if (alias && !keep && res.first >= 0) {
            for (std::size_t i = 0; i < g.physical.size() && shared < 0; ++i) {
                const auto& ph = g.physical[i];
                if (ph.persistent || !(ph.desc == res.desc)) continue;
                bool free = true;
                for (int other : ph.resources) {
                    const auto& o = g.resources[std::size_t(other)];
                    if (int(other) == g.output || !(o.last < res.first || res.last < o.first))
                        free = false;
                }
                if (free) shared = int(i);
            }
        }
        if (shared < 0) {
            PhysicalTexture ph;
            ph.desc = res.desc;
            ph.persistent = res.persistent;
            g.physical.push_back(ph);
            shared = int(g.physical.size()) - 1;
        }
        g.physical[std::size_t(shared)].resources.push_back(int(r));
        res.physical = shared;
    }
    g.bytes_aliased = g.bytes_unaliased = g.bytes_persistent = 0;
    for (const auto& ph : g.physical)
        (ph.persistent ? g.bytes_persistent : g.bytes_aliased) += ph.desc.bytes();
    for (const auto& r : g.resources)
        if (!r.imported && !r.persistent) g.bytes_unaliased += r.desc.bytes();
    return g;
}

// ---------------------------------------------------------------- fake passes

Counters& counters() {
    static Counters c;
    return c;
}

ParamSet fill_params(glm::vec3 color, float alpha) {
    ParamSet p;
    p.set("color", color);
    p.set("alpha", alpha);
    return p;
}

bool bit_identical(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.channels == b.channels &&
           a.is_float == b.is_float && a.f32.size() == b.f32.size() && a.u8 == b.u8 &&
           std::memcmp(a.f32.data(), b.f32.data(), a.f32.size() * sizeof(float)) == 0;
}

namespace {

// The fake passes' shaders live in a temporary folder (absolute paths work with build_program),
// one per process: test processes running side by side (ctest --parallel) rewrote one shared
// folder's files while another compiled them, and a truncated add.frag failed a test now and then.
const fs::path& shader_dir() {
    static const fs::path dir = [] {
        const fs::path d = test::temp_dir("runtime-shaders");
        auto write = [&](const char* name, const char* text) { std::ofstream(d / name) << text; };
        write("fullscreen.vert", R"(#version 450 core
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)");
        write("fill.frag", R"(#version 450 core
uniform vec4 u_color;
layout(location = 0) out vec4 o_color;
void main() { o_color = u_color; }
)");
        write("gradient.frag", R"(#version 450 core
uniform vec2 u_size;
uniform float u_scale;
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(gl_FragCoord.xy / u_size * u_scale, 0.25, 1.0); }
)");
        write("add.frag", R"(#version 450 core
uniform sampler2D u_a;
uniform sampler2D u_b;
uniform float u_has_b;
layout(location = 0) out vec4 o_color;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    o_color = texelFetch(u_a, p, 0) + u_has_b * texelFetch(u_b, p, 0);
}
)");
        write("halve.frag", R"(#version 450 core
uniform sampler2D u_src;
layout(location = 0) out vec4 o_color;
void main() {
    ivec2 p = 2 * ivec2(gl_FragCoord.xy);
    o_color = 0.25 * (texelFetch(u_src, p, 0) + texelFetch(u_src, p + ivec2(1, 0), 0) +
                      texelFetch(u_src, p + ivec2(0, 1), 0) + texelFetch(u_src, p + ivec2(1, 1), 0));
}
)");
        write("depth_ramp.frag", R"(#version 450 core
uniform vec2 u_size;
void main() {
    if (gl_FragCoord.x > u_size.x * 0.5) discard;
    gl_FragDepth = gl_FragCoord.x / u_size.x;
}
)");
        return d;
    }();
    return dir;
}

gl::Program program(const std::string& label, const char* frag) {
    return gl::build_program({label,
                              {{GL_VERTEX_SHADER, shader_dir() / "fullscreen.vert"},
                               {GL_FRAGMENT_SHADER, shader_dir() / frag}},
                              {}});
}

template <typename T> const T* param(const ParamSet& p, const std::string& name) {
    auto it = p.values().find(name);
    return it == p.values().end() ? nullptr : std::get_if<T>(&it->second);
}

class Counted : public Pass {
public:
    Counted() { ++counters().creates; }
    void prepare(const PrepareContext&) override { ++counters().prepares; }
};

class FillPass final : public Counted {
public:
    void prepare(const PrepareContext& c) override {
        Counted::prepare(c);
        if (!program_) program_ = program("Fill", "fill.frag");
    }
    void execute(PassContext& ctx) override {
        ++counters().executes;
        const auto* color = param<glm::vec3>(ctx.params(), "color");
        const auto* alpha = param<float>(ctx.params(), "alpha");
        const glm::vec3 c = color ? *color : glm::vec3(0.0f);
        glUseProgram(program_.id());
        glUniform4f(glGetUniformLocation(program_.id(), "u_color"), c.x, c.y, c.z,
                    alpha ? *alpha : 1.0f);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }

private:
    gl::Program program_;
};

class GradientPass final : public Counted {
public:
    void prepare(const PrepareContext& c) override {
        Counted::prepare(c);
        if (!program_) program_ = program("Gradient", "gradient.frag");
    }
    void execute(PassContext& ctx) override {
        ++counters().executes;
        const auto* scale = param<float>(ctx.params(), "scale");
        const Extent size = ctx.viewport();
        glUseProgram(program_.id());
        glUniform2f(glGetUniformLocation(program_.id(), "u_size"), float(size.width),
                    float(size.height));
        glUniform1f(glGetUniformLocation(program_.id(), "u_scale"), scale ? *scale : 1.0f);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }

private:
    gl::Program program_;
};

class AddPass final : public Counted {
public:
    void prepare(const PrepareContext& c) override {
        Counted::prepare(c);
        if (!program_) program_ = program("Add", "add.frag");
    }
    void execute(PassContext& ctx) override {
        ++counters().executes;
        counters().add_units.emplace_back(ctx.input_unit("a"), ctx.input_unit("b"));
        glUseProgram(program_.id());
        // The executor has bound the inputs to their units; fallbacks keep a unit, unbound.
        glUniform1i(glGetUniformLocation(program_.id(), "u_a"), ctx.input_unit("a"));
        glUniform1i(glGetUniformLocation(program_.id(), "u_b"), ctx.input_unit("b"));
        glUniform1f(glGetUniformLocation(program_.id(), "u_has_b"), ctx.input("b") ? 1.0f : 0.0f);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }

private:
    gl::Program program_;
};

class HalvePass final : public Counted {
public:
    void prepare(const PrepareContext& c) override {
        Counted::prepare(c);
        if (!program_) program_ = program("Halve", "halve.frag");
    }
    void execute(PassContext& ctx) override {
        ++counters().executes;
        glUseProgram(program_.id());
        glUniform1i(glGetUniformLocation(program_.id(), "u_src"), ctx.input_unit("src"));
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }

private:
    gl::Program program_;
};

class DepthRampPass final : public Counted {
public:
    void prepare(const PrepareContext& c) override {
        Counted::prepare(c);
        if (!program_) program_ = program("DepthRamp", "depth_ramp.frag");
    }
    void execute(PassContext& ctx) override {
        ++counters().executes;
        const Extent size = ctx.viewport();
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glUseProgram(program_.id());
        glUniform2f(glGetUniformLocation(program_.id(), "u_size"), float(size.width),
                    float(size.height));
        glDrawArrays(GL_TRIANGLES, 0, 3);
        gl::restore_pass_state();  // the contract (core/gl/pass_state.h)
    }

private:
    gl::Program program_;
};

class NothingPass final : public Counted {
public:
    void execute(PassContext&) override { ++counters().executes; }
};

class BadGlPass final : public Counted {
public:
    void execute(PassContext&) override {
        ++counters().executes;
        glEnable(0xFFFF);  // GL_INVALID_ENUM, on purpose
    }
};

class FailPreparePass final : public Pass {
public:
    void prepare(const PrepareContext&) override {
        throw std::runtime_error("FailPrepare: refused");
    }
    void execute(PassContext&) override {}
};

class ShadowishPass final : public Counted {
public:
    void execute(PassContext& ctx) override {
        ++counters().executes;
        counters().lights_seen.push_back(ctx.element());
    }
};

class OncePass final : public Counted {
public:
    bool needs_execute(const PassContext&) const override { return !done_; }
    void execute(PassContext&) override {
        ++counters().executes;
        done_ = true;
    }

private:
    bool done_ = false;
};

SlotDecl out_slot(const std::string& name, SlotKind kind = SlotKind::Color) {
    SlotDecl s;
    s.name = name;
    s.dir = SlotDir::Output;
    s.kind = kind;
    s.access = SlotAccess::Attachment;
    return s;
}

SlotDecl in_slot(const std::string& name, bool required = true) {
    SlotDecl s;
    s.name = name;
    s.dir = SlotDir::Input;
    s.required = required;
    if (!required) s.fallback = "black";
    return s;
}

template <typename P> PassType make_type(const std::string& name, std::vector<SlotDecl> slots) {
    PassType t;
    t.name = name;
    t.help = "test pass";
    t.slots = std::move(slots);
    t.create = [] { return std::make_unique<P>(); };
    return t;
}

}  // namespace

const PassType& fill_type() {
    static const PassType t = make_type<FillPass>("Fill", {out_slot("out")});
    return t;
}
const PassType& gradient_type() {
    static const PassType t = make_type<GradientPass>("Gradient", {out_slot("out")});
    return t;
}
const PassType& add_type() {
    // "b" is declared before "a": units follow the declaration, not the binding order.
    static const PassType t =
        make_type<AddPass>("Add", {in_slot("b", false), in_slot("a"), out_slot("out")});
    return t;
}
const PassType& halve_type() {
    static const PassType t = make_type<HalvePass>("Halve", {in_slot("src"), out_slot("dst")});
    return t;
}
const PassType& depth_ramp_type() {
    static const PassType t =
        make_type<DepthRampPass>("DepthRamp", {out_slot("depth", SlotKind::Depth)});
    return t;
}
const PassType& nothing_type() {
    static const PassType t = make_type<NothingPass>("Nothing", {out_slot("out")});
    return t;
}
const PassType& bad_gl_type() {
    static const PassType t = make_type<BadGlPass>("BadGL", {out_slot("out")});
    return t;
}
const PassType& fail_prepare_type() {
    static const PassType t = make_type<FailPreparePass>("FailPrepare", {out_slot("out")});
    return t;
}
const PassType& shadowish_type() {
    static const PassType t =
        make_type<ShadowishPass>("Shadowish", {out_slot("depth", SlotKind::Depth)});
    return t;
}
const PassType& once_type() {
    static const PassType t = make_type<OncePass>("Once", {out_slot("out")});
    return t;
}

}  // namespace facet::test::rt
