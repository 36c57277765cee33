// Tonemap: linear HDR → display colour (operator, exposure, encoding) in an RGBA8 target, and
// optionally the count of non-finite input pixels into its `stats` buffer output.
#include "passes/tonemap.h"

#include <stdexcept>
#include <string>

#include "passes/bound_program.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

// The storage binding Tonemap gives the shader's TonemapStats block (by that name).
constexpr GLuint kStatsBinding = 7;
// The executor binds inputs to units in declaration order from kFirstInputUnit: hdr is the first.
constexpr GLuint kHdrUnit = graph::PassContext::kFirstInputUnit;

ProgramInterface tonemap_interface() {
    ProgramInterface iface;
    iface.samplers = {{"u_hdr", kHdrUnit}};
    iface.storage_blocks = {{"TonemapStats", kStatsBinding}};
    return iface;
}

// With `stats` bound the shader counts non-finite pixels into it (FACET_TONEMAP_STATS).
gl::ProgramDesc tonemap_program(bool stats) {
    gl::ProgramDesc d{stats ? "Tonemap/tonemap+stats" : "Tonemap/tonemap",
                      {{GL_VERTEX_SHADER, "common/fullscreen.vert"},
                       {GL_FRAGMENT_SHADER, "tonemap/tonemap.frag"}},
                      {}};
    if (stats) d.defines.push_back("FACET_TONEMAP_STATS");
    return d;
}

class TonemapPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        // Both variants: whether `stats` has a buffer is known per frame (ctx.output_buffer).
        // Bound by the names tonemap.frag declares, uniform locations read once here.
        const std::string where = pass_label(ctx.pass);
        BoundProgram plain =
            build_bound_program(where, tonemap_program(false), tonemap_interface(), watched_);
        BoundProgram stats =
            build_bound_program(where, tonemap_program(true), tonemap_interface(), watched_);
        program_ = std::move(plain);
        stats_program_ = std::move(stats);
        if (!vao_) vao_ = make_empty_vao("Tonemap/vao");
    }

    void execute(graph::PassContext& ctx) override {
        const graph::TextureView* hdr = ctx.input("hdr");
        const graph::BufferView* stats = ctx.output_buffer("stats");
        TonemapStats* counts = stats ? stats->as<TonemapStats>() : nullptr;
        const BoundProgram& bound = counts ? stats_program_ : program_;
        const GLuint program = bound.id();
        const graph::PassType& type = *ctx.pass().type;
        const auto& params = ctx.params();
        reset_gl_state();
        glUseProgram(program);
        glProgramUniform1i(program, bound.uniform("u_operator"),
                           enum_index(type, params, "operator"));
        glProgramUniform1i(program, bound.uniform("u_encoding"),
                           enum_index(type, params, "encoding"));
        glProgramUniform1f(program, bound.uniform("u_exposure"), params.get_float("exposure"));
        if (GLuint(ctx.input_unit("hdr")) != kHdrUnit)
            throw std::logic_error(pass_label(ctx.pass()) + ": hdr is on unit " +
                                   std::to_string(ctx.input_unit("hdr")) + ", the program reads " +
                                   std::to_string(kHdrUnit));
        glBindTextureUnit(kHdrUnit, hdr ? hdr->texture : 0);
        glBindSampler(kHdrUnit, 0);
        if (counts) {
            *counts = TonemapStats{};  // a coherent mapping: the draw below sees the zero
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kStatsBinding, stats->buffer);
        }
        glBindVertexArray(vao_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        if (counts) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kStatsBinding, 0);
        glUseProgram(0);
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    BoundProgram program_, stats_program_;
    gl::VertexArray vao_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_Tonemap() {
    using namespace graph;
    PassType t;
    t.name = "Tonemap";
    t.help = "HDR to display colour: tone-mapping operator, exposure and output encoding (RGBA8; "
             "NaN/Inf input is counted and never spreads)";
    t.slots.push_back(sampled_input("hdr", SlotKind::Color, SampleReq::Single, true, "",
                                    "linear HDR colour (single-sample: resolve MSAA first)"));
    SlotDecl ldr =
        color_output("ldr", OutputInit::Overwrite, "display-encoded colour (RGBA8 UNORM)");
    ldr.samples = SampleReq::Single;
    ldr.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA8;
        return d;
    };
    t.slots.push_back(std::move(ldr));
    SlotDecl stats;
    stats.name = "stats";
    stats.dir = SlotDir::Output;
    stats.kind = SlotKind::Buffer;
    stats.access = SlotAccess::Written;
    stats.init = OutputInit::Overwrite;
    stats.default_desc = [](const ParamSet&) { return buffer_desc(sizeof(TonemapStats)); };
    stats.required = false;
    stats.help = "optional: the frame's count of HDR pixels with a NaN or Inf channel (a "
                 "buffer holding TonemapStats, passes/tonemap.h; the GPU writes it, so wait for "
                 "the frame before reading it on the CPU)";
    t.slots.push_back(std::move(stats));
    t.params.push_back(
        param_enum("operator", "khronos_neutral",
                   {"none", "reinhard", "exposure", "aces", "aces_narkowicz", "khronos_neutral"},
                   "none = clamp; reinhard x/(1+x); exposure 1-e^-x; aces = Hill's "
                   "RRT+ODT fit; aces_narkowicz; khronos_neutral = Khronos PBR Neutral"));
    t.params.push_back(
        param_float("exposure", 1.0f, 0.0, 1000.0,
                    "linear multiplier applied before the operator (all operators)"));
    t.params.push_back(
        param_enum("encoding", "srgb", {"srgb", "gamma", "linear"},
                   "srgb = exact piecewise sRGB curve; gamma = x^(1/2.2); linear = none"));
    t.create = [] { return std::make_unique<TonemapPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_Tonemap() {
    return {tonemap_program(false), tonemap_program(true)};
}

}  // namespace facet::passes
