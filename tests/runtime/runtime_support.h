#pragma once
// Hand-built plans and fake pass types for the executor tests: they need no compiler and no
// real passes, so the executor is tested on its own.
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/gl/objects.h"
#include "graph/pass.h"
#include "graph/plan.h"

namespace facet::test::rt {

using graph::Format;

// Builds a CompiledGraph the way the compiler would: resources, passes in execution order,
// bindings; build() computes first/last/writers/readers and the physical map.
class PlanBuilder {
public:
    explicit PlanBuilder(std::string name = "test", graph::Extent screen = {8, 6});

    int resource(const std::string& name, Format format, int width = 0, int height = 0,
                 int samples = 1,
                 int layers = 1);  // width 0 = screen size
    int persistent(const std::string& name, Format format, int width = 0, int height = 0);
    int imported(const std::string& name, Format format, int width = 0, int height = 0);

    // A pass of `type` (its `create` must be set). Returns the pass index.
    int pass(const std::string& name, const graph::PassType& type, graph::ParamSet params = {});
    // Repeated-pass instance: name "base[i]", repeated over the scene's shadow-casting lights.
    int instance(const std::string& base, int i, const graph::PassType& type,
                 graph::ParamSet params = {});

    void input(int pass, const std::string& slot, std::vector<int> resources);
    void fallback(int pass, const std::string& slot);  // optional input with no producer
    graph::SlotBinding& output(int pass, const std::string& slot, std::vector<int> resources,
                               graph::LoadOp load = graph::LoadOp::DontCare);
    void culled(const std::string& name, const std::string& reason);
    void set_output(int resource) { g_.output = resource; }

    // alias: greedy sharing of physical textures between transients with equal descriptions
    // and disjoint lifetimes (what the compiler's memory plan does); false: one each.
    graph::CompiledGraph build(bool alias = true) const;

private:
    graph::CompiledGraph g_;
};

// --- Fake pass types (params read through ParamSet::values(), no compiler needed) ---
// "Fill": draws a fullscreen triangle of colour `color` (vec3) and `alpha` (float) into "out".
const graph::PassType& fill_type();
// "Gradient": out = ((x+0.5)/w * scale, (y+0.5)/h * scale, 0.25, 1).
const graph::PassType& gradient_type();
// "Add": out = a + b (b optional: fallback "black"); both read with texelFetch.
const graph::PassType& add_type();
// "DepthRamp": depth output gets gl_FragDepth = (x+0.5)/w on the left half, the right half
// keeps the clear value.
const graph::PassType& depth_ramp_type();
// "Halve": dst(p) = mean of src's 2x2 block at 2p, read with texelFetch at lod 0 (a mip chain
// step: src "x.mip[k-1]" is a view whose level 0 is level k-1).
const graph::PassType& halve_type();
// "Nothing": declares an output "out" and draws nothing (load actions only).
const graph::PassType& nothing_type();
// "BadGL": issues an invalid GL call (GL_INVALID_ENUM) inside its execute().
const graph::PassType& bad_gl_type();
// "FailPrepare": prepare() throws std::runtime_error("FailPrepare: refused").
const graph::PassType& fail_prepare_type();
// "Shadowish": repeated per light; records ctx.element().
const graph::PassType& shadowish_type();
// "Once": needs_execute() is true only until it has executed once.
const graph::PassType& once_type();

// How many times prepare() / execute() ran on pass objects of the fake types, and the
// lights the Shadowish instances saw, in execution order.
struct Counters {
    int prepares = 0, executes = 0, creates = 0;
    std::vector<int> lights_seen;
    std::vector<std::pair<int, int>> add_units;  // Add passes: (input_unit("a"), input_unit("b"))
};
Counters& counters();

graph::ParamSet fill_params(glm::vec3 color, float alpha = 1.0f);

// Bytes of two float images compare equal (bit-identical, NaN included).
bool bit_identical(const Image& a, const Image& b);

}  // namespace facet::test::rt
