#include "passes/ibl_bake.h"

#include <chrono>
#include <cmath>

#include "graph/runtime/gl_format.h"
#include "passes/ibl_common.h"

namespace facet::passes {

gl::ProgramDesc irradiance_program_desc() {
    return {"DiffuseIrradiance/irradiance", {{GL_COMPUTE_SHADER, "ibl/irradiance.comp"}}, {}};
}
gl::ProgramDesc prefilter_program_desc() {
    return {"SpecularPrefilter/prefilter", {{GL_COMPUTE_SHADER, "ibl/prefilter.comp"}}, {}};
}

gl::ProgramDesc charlie_prefilter_program_desc() {
    return {
        "SheenPrefilter/prefilter", {{GL_COMPUTE_SHADER, "ibl/prefilter.comp"}}, {"IBL_CHARLIE"}};
}

float prefilter_roughness(int level, int levels) {
    return levels <= 1 ? 0.0f : float(level) / float(levels - 1);
}

namespace {
// The environment mip irradiance reads: ≤ 16 texels a face (a cosine lobe needs no more;
// 6·16² = 1536 taps per output texel).
constexpr int kIrradianceSourceSize = 16;

void dispatch_cube(int size) {
    glDispatchCompute(GLuint((size + 7) / 8), GLuint((size + 7) / 8), 6);
}
}  // namespace

void bake_irradiance(GLuint p, const graph::TextureView& env, const graph::TextureView& out) {
    gl::Texture cube = make_mipped_cube(env, "DiffuseIrradiance/source");
    const int src = env.desc.width;
    int lod = 0;
    while ((src >> lod) > kIrradianceSourceSize)
        ++lod;
    glUseProgram(p);
    glProgramUniform1i(p, 0, out.desc.width);
    glProgramUniform1i(p, 1, std::max(1, src >> lod));
    glProgramUniform1f(p, 2, float(lod));
    glBindTextureUnit(0, cube.id());
    glBindSampler(0, 0);
    glBindImageTexture(0, out.texture, 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    dispatch_cube(out.desc.width);
    glMemoryBarrier(GL_ALL_BARRIER_BITS);
    glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindTextureUnit(0, 0);
    glUseProgram(0);
}

void bake_prefilter(GLuint p, const graph::TextureView& env, const graph::TextureView& out,
                    int samples) {
    gl::Texture cube = make_mipped_cube(env, "SpecularPrefilter/source");
    const int src = env.desc.width;
    const int levels = out.desc.layers / 6;
    glUseProgram(p);
    glProgramUniform1i(p, 0, out.desc.width);
    glProgramUniform1i(p, 3, samples);
    glProgramUniform1i(p, 4, src);
    glProgramUniform1f(p, 5, float(mip_levels(src) - 1));
    glBindTextureUnit(0, cube.id());
    glBindSampler(0, 0);
    glBindImageTexture(0, out.texture, 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    for (int level = 0; level < levels; ++level) {
        glProgramUniform1i(p, 1, level);
        glProgramUniform1f(p, 2, prefilter_roughness(level, levels));
        dispatch_cube(out.desc.width);
    }
    glMemoryBarrier(GL_ALL_BARRIER_BITS);
    glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindTextureUnit(0, 0);
    glUseProgram(0);
}

namespace {
std::vector<float> read_layers(const graph::TextureView& v) {
    std::vector<float> px(std::size_t(v.desc.width) * std::size_t(v.desc.height) *
                          std::size_t(v.desc.layers) * 4);
    glGetTextureImage(v.texture, 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * sizeof(float)),
                      px.data());
    return px;
}
double luminance(const float* p) {
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}
}  // namespace

std::vector<ConvergencePoint> specular_convergence(const graph::TextureView& env, int size,
                                                   int levels, const std::vector<int>& samples,
                                                   int reference) {
    gl::Program program = gl::build_program(prefilter_program_desc());
    graph::ResolvedDesc d{graph::Format::RGBA16F, size, size, 1, 6 * levels};
    auto make = [&](const char* label) {
        gl::Texture t = graph::create_texture(d, label);
        graph::TextureView v;
        v.texture = t.id();
        v.target = GL_TEXTURE_2D_ARRAY;
        v.desc = d;
        return std::pair{std::move(t), v};
    };
    auto [ref_tex, ref_view] = make("convergence/reference");
    bake_prefilter(program.id(), env, ref_view, reference);
    const std::vector<float> ref = read_layers(ref_view);
    const std::size_t per_level = std::size_t(size) * std::size_t(size) * 6;

    std::vector<ConvergencePoint> series;
    auto [tex, view] = make("convergence/test");
    for (int n : samples) {
        glFinish();
        const auto t0 = std::chrono::steady_clock::now();
        bake_prefilter(program.id(), env, view, n);
        glFinish();
        ConvergencePoint pt;
        pt.samples = n;
        pt.bake_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        const std::vector<float> got = read_layers(view);
        double se_all = 0.0, mean_all = 0.0;
        std::size_t count = 0;
        for (int level = 1; level < levels; ++level) {
            double se = 0.0, mean = 0.0;
            for (std::size_t i = 0; i < per_level; ++i) {
                const std::size_t k = (std::size_t(level) * per_level + i) * 4;
                const double r = luminance(&ref[k]), g = luminance(&got[k]);
                se += (g - r) * (g - r);
                mean += r;
            }
            se_all += se;
            mean_all += mean;
            count += per_level;
            const double err =
                std::sqrt(se / double(per_level)) / std::max(mean / double(per_level), 1e-12);
            pt.max_level_error = std::max(pt.max_level_error, err);
        }
        pt.rms_relative =
            count ? std::sqrt(se_all / double(count)) / std::max(mean_all / double(count), 1e-12)
                  : 0.0;
        series.push_back(pt);
    }
    return series;
}

int pick_samples(const std::vector<ConvergencePoint>& series, double tolerance) {
    for (const auto& p : series)
        if (p.max_level_error <= tolerance) return p.samples;
    return series.empty() ? 0 : series.back().samples;
}

}  // namespace facet::passes
