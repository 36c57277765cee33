// Tonemap: linear HDR → display colour (operator, exposure, encoding) in an RGBA8 target.
#include "passes/tonemap.h"

#include <map>
#include <string>

#include "passes/pass_common.h"

namespace facet::passes {
namespace {

constexpr GLuint kStatsBinding = 7;  // TonemapStats in shaders/tonemap/tonemap.frag

gl::ProgramDesc tonemap_program() {
    return {"Tonemap/tonemap",
            {{GL_VERTEX_SHADER, "common/fullscreen.vert"},
             {GL_FRAGMENT_SHADER, "tonemap/tonemap.frag"}},
            {}};
}

class TonemapPass;
std::map<std::string, const TonemapPass*, std::less<>>& live_passes() {
    static std::map<std::string, const TonemapPass*, std::less<>> m;
    return m;
}

class TonemapPass final : public graph::Pass {
public:
    ~TonemapPass() override { unregister(); }

    void prepare(const graph::PrepareContext& ctx) override {
        watched_.clear();
        program_ = build_pass_program(ctx, tonemap_program(), watched_);
        if (!vao_) vao_ = make_empty_vao("Tonemap/vao");
        if (!stats_) {
            const std::uint32_t zero = 0;
            stats_ = gl::Buffer("Tonemap/nonfinite", sizeof zero, &zero, GL_DYNAMIC_STORAGE_BIT);
        }
        unregister();
        name_ = ctx.pass.name;
        live_passes()[name_] = this;
    }

    void execute(graph::PassContext& ctx) override {
        const graph::TextureView* hdr = ctx.input("hdr");
        const graph::PassType& type = *ctx.pass().type;
        const auto& params = ctx.params();
        reset_gl_state();
        glUseProgram(program_.id());
        glProgramUniform1i(program_.id(), 10, enum_index(type, params, "operator"));
        glProgramUniform1i(program_.id(), 11, enum_index(type, params, "encoding"));
        glProgramUniform1f(program_.id(), 12, params.get_float("exposure"));
        glBindTextureUnit(graph::PassContext::kFirstInputUnit, hdr ? hdr->texture : 0);
        glBindSampler(graph::PassContext::kFirstInputUnit, 0);
        const std::uint32_t zero = 0;
        glNamedBufferSubData(stats_.id(), 0, sizeof zero, &zero);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kStatsBinding, stats_.id());
        glBindVertexArray(vao_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kStatsBinding, 0);
        glUseProgram(0);
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

    std::uint32_t nonfinite_pixels() const {
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        std::uint32_t n = 0;
        glGetNamedBufferSubData(stats_.id(), 0, sizeof n, &n);
        return n;
    }

private:
    void unregister() {
        auto& m = live_passes();
        if (auto it = m.find(name_); it != m.end() && it->second == this) m.erase(it);
    }

    gl::Program program_;
    gl::VertexArray vao_;
    gl::Buffer stats_;
    std::string name_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

std::optional<std::uint32_t> tonemap_nonfinite_pixels(std::string_view pass_name) {
    auto& m = live_passes();
    const auto it = m.find(pass_name);
    if (it == m.end()) return std::nullopt;
    return it->second->nonfinite_pixels();
}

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
    return {tonemap_program()};
}

}  // namespace facet::passes
