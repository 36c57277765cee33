// The one GL state contract between passes (core/gl/pass_state.h), checked by the executor:
// a pass that returns with the state changed is reported by name as a GL error, and the next
// pass starts from the contract's state anyway. A lookup of a slot the pass type does not
// declare throws instead of reading as the fallback.
#include <doctest/doctest.h>

#include "core/gl/debug.h"
#include "core/gl/pass_state.h"
#include "graph/runtime/executor.h"
#include "tests/runtime/runtime_support.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::graph;
using namespace facet::test::rt;

namespace {

// What the next pass saw on entry.
std::vector<std::string>& entry_differences() {
    static std::vector<std::string> d;
    return d;
}

class LeakyPass final : public Pass {
public:
    void execute(PassContext&) override {
        glEnable(GL_BLEND);
        glDepthFunc(GL_LEQUAL);
    }
};
class ProbePass final : public Pass {
public:
    void execute(PassContext&) override { entry_differences() = gl::pass_state_differences(); }
};
class MisspeltPass final : public Pass {
public:
    void execute(PassContext& ctx) override { (void)ctx.input("scr"); }
};

SlotDecl color_out(const std::string& name) {
    SlotDecl s;
    s.name = name;
    s.dir = SlotDir::Output;
    s.access = SlotAccess::Attachment;
    return s;
}
SlotDecl color_in(const std::string& name) {
    SlotDecl s;
    s.name = name;
    s.dir = SlotDir::Input;
    return s;
}

template <typename P> const PassType& type_of(const char* name, std::vector<SlotDecl> slots) {
    static const PassType t = [&] {
        PassType p;
        p.name = name;
        p.help = "test pass";
        p.slots = std::move(slots);
        p.create = [] { return std::make_unique<P>(); };
        return p;
    }();
    return t;
}

struct CheckScope {
    explicit CheckScope(bool on) { gl::set_pass_state_check(on); }
    ~CheckScope() { gl::set_pass_state_check(true); }
};

CompiledGraph leaky_then_probe() {
    PlanBuilder b("contract", {4, 4});
    const int x = b.resource("x", Format::RGBA8);
    const int y = b.resource("y", Format::RGBA8);
    b.output(b.pass("leaky", type_of<LeakyPass>("Leaky", {color_out("out")})), "out", {x});
    b.output(b.pass("probe", type_of<ProbePass>("Probe", {color_out("out")})), "out", {y});
    b.set_output(y);
    return b.build();
}

}  // namespace

TEST_CASE("a pass that returns with the GL state changed is reported by name, field by field") {
    test::gl_context();
    CheckScope check(true);
    Executor ex;
    ex.set_plan(leaky_then_probe(), nullptr);
    gl::reset_error_count();
    FrameData frame;
    ex.execute(frame);
    const auto errors = gl::recent_errors();
    REQUIRE(errors.size() == 2);
    CHECK(errors[0].scope == "leaky");
    CHECK(errors[0].text ==
          "pass 'leaky' (Leaky) returned with the GL state changed: GL_BLEND is enabled, the "
          "contract says disabled");
    CHECK(errors[1].text ==
          "pass 'leaky' (Leaky) returned with the GL state changed: depth func is 0x0203, the "
          "contract says GL_LESS");
    // The executor re-established the contract: the next pass saw none of it.
    CHECK(entry_differences().empty());
    gl::reset_error_count();
}

TEST_CASE("with the check off the leak is not reported, and the next pass still starts clean") {
    test::gl_context();
    CheckScope check(false);
    Executor ex;
    ex.set_plan(leaky_then_probe(), nullptr);
    gl::reset_error_count();
    entry_differences() = {"not run"};
    FrameData frame;
    ex.execute(frame);
    CHECK(gl::error_count() == 0);
    CHECK(entry_differences().empty());
}

TEST_CASE("restore_pass_state() undoes every state the contract lists") {
    test::GlErrorGuard guard;
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBlendEquation(GL_MAX);
    glCullFace(GL_FRONT);
    glFrontFace(GL_CW);
    glDepthMask(GL_FALSE);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    const auto before = gl::pass_state_differences();
    CHECK(before.size() == 15);
    gl::restore_pass_state();
    CHECK(gl::pass_state_differences().empty());
}

TEST_CASE("a pass asking for a slot its type does not declare fails loudly, naming both") {
    test::gl_context();
    PlanBuilder b("misspelt", {4, 4});
    const int src = b.resource("src", Format::RGBA8);
    const int out = b.resource("out", Format::RGBA8);
    b.output(b.pass("fill", fill_type(), fill_params({1, 0, 0})), "out", {src});
    const int p =
        b.pass("blur", type_of<MisspeltPass>("Misspelt", {color_in("src"), color_out("dst")}));
    b.input(p, "src", {src});
    b.output(p, "dst", {out});
    b.set_output(out);
    Executor ex;
    ex.set_plan(b.build(), nullptr);
    FrameData frame;
    CHECK_THROWS_WITH_AS(ex.execute(frame),
                         "pass 'blur' (Misspelt) asked for input slot 'scr', which Misspelt does "
                         "not declare (its inputs: src)",
                         std::logic_error);
    gl::reset_error_count();
}
