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

// The units the bakes bind the environment and the output to.
constexpr GLuint kEnvUnit = 0, kOutImageUnit = 0;

void dispatch_cube(int size) {
    glDispatchCompute(GLuint((size + 7) / 8), GLuint((size + 7) / 8), 6);
}
}  // namespace

gl::ProgramUniforms bake_program_uniforms(const gl::Program& program, const gl::ProgramDesc& desc) {
    gl::ProgramUniforms u(program.id(), desc.label);
    u.bind_units({{"u_env", kEnvUnit}, {"u_out", kOutImageUnit}});
    return u;
}

void bake_irradiance(const gl::ProgramUniforms& u, const graph::TextureView& env,
                     const graph::TextureView& out) {
    const GLuint p = u.program();
    const int src = env.desc.width;
    int lod = 0;
    while ((src >> lod) > kIrradianceSourceSize)
        ++lod;
    glUseProgram(p);
    glProgramUniform1i(p, u.location("u_size"), out.desc.width);
    glProgramUniform1i(p, u.location("u_src_size"), std::max(1, src >> lod));
    glProgramUniform1f(p, u.location("u_src_lod"), float(lod));
    glBindTextureUnit(kEnvUnit, env.cube);
    glBindSampler(kEnvUnit, 0);
    glBindImageTexture(kOutImageUnit, out.texture, 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    dispatch_cube(out.desc.width);
    glMemoryBarrier(GL_ALL_BARRIER_BITS);
    glBindImageTexture(kOutImageUnit, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindTextureUnit(kEnvUnit, 0);
    glUseProgram(0);
}

void bake_prefilter(const gl::ProgramUniforms& u, const graph::TextureView& env,
                    const graph::TextureView& out, int samples) {
    const GLuint p = u.program();
    const int src = env.desc.width;
    const int levels = std::max(1, out.desc.mips);
    glUseProgram(p);
    glProgramUniform1i(p, u.location("u_samples"), samples);
    glProgramUniform1i(p, u.location("u_src_size"), src);
    glProgramUniform1f(p, u.location("u_src_max_lod"), float(std::max(1, env.levels) - 1));
    const GLint size_location = u.location("u_size"),
                roughness_location = u.location("u_roughness");
    glBindTextureUnit(kEnvUnit, env.cube);
    glBindSampler(kEnvUnit, 0);
    for (int level = 0; level < levels; ++level) {
        // Mip level `level` of the output: its own size, its own roughness.
        const int size = std::max(1, out.desc.width >> level);
        glBindImageTexture(kOutImageUnit, out.texture, out.level + level, GL_TRUE, 0, GL_WRITE_ONLY,
                           GL_RGBA16F);
        glProgramUniform1i(p, size_location, size);
        glProgramUniform1f(p, roughness_location, prefilter_roughness(level, levels));
        dispatch_cube(size);
    }
    glMemoryBarrier(GL_ALL_BARRIER_BITS);
    glBindImageTexture(kOutImageUnit, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindTextureUnit(kEnvUnit, 0);
    glUseProgram(0);
}

namespace {
// Every level of `v`, level 0 first, as RGBA floats.
std::vector<std::vector<float>> read_levels(const graph::TextureView& v) {
    std::vector<std::vector<float>> levels;
    for (int level = 0; level < std::max(1, v.desc.mips); ++level) {
        const graph::ResolvedDesc l = graph::level_desc(v.desc, level);
        std::vector<float> px(std::size_t(l.width) * std::size_t(l.height) *
                              std::size_t(v.desc.layers) * 4);
        glGetTextureImage(v.texture, level, GL_RGBA, GL_FLOAT, GLsizei(px.size() * sizeof(float)),
                          px.data());
        levels.push_back(std::move(px));
    }
    return levels;
}
double luminance(const float* p) {
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}
}  // namespace

std::vector<ConvergencePoint> specular_convergence(const graph::TextureView& env_in, int size,
                                                   int levels, const std::vector<int>& samples,
                                                   int reference) {
    // The cube view bake_prefilter reads (an executor's view() of the resource has none).
    graph::TextureView env = env_in;
    gl::Texture cube;
    if (!env.cube) {
        cube = gl::Texture::levels_of(env.texture, GL_TEXTURE_CUBE_MAP,
                                      graph::gl_format(env.desc.format).internal_format, env.level,
                                      std::max(1, env.levels), 6, "convergence/env");
        glTextureParameteri(cube.id(), GL_TEXTURE_MIN_FILTER,
                            env.levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
        glTextureParameteri(cube.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        env.cube = cube.id();
    }
    const gl::ProgramDesc desc = prefilter_program_desc();
    gl::Program program = gl::build_program(desc);
    const gl::ProgramUniforms uniforms = bake_program_uniforms(program, desc);
    graph::ResolvedDesc d{graph::Format::RGBA16F, size, size, 1, 6};
    d.mips = levels;
    auto make = [&](const char* label) {
        gl::Texture t = graph::create_texture(d, label);
        graph::TextureView v;
        v.texture = t.id();
        v.target = GL_TEXTURE_2D_ARRAY;
        v.desc = d;
        return std::pair{std::move(t), v};
    };
    auto [ref_tex, ref_view] = make("convergence/reference");
    bake_prefilter(uniforms, env, ref_view, reference);
    const std::vector<std::vector<float>> ref = read_levels(ref_view);

    std::vector<ConvergencePoint> series;
    auto [tex, view] = make("convergence/test");
    for (int n : samples) {
        glFinish();
        const auto t0 = std::chrono::steady_clock::now();
        bake_prefilter(uniforms, env, view, n);
        glFinish();
        ConvergencePoint pt;
        pt.samples = n;
        pt.bake_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        const std::vector<std::vector<float>> got = read_levels(view);
        double se_all = 0.0, mean_all = 0.0;
        std::size_t count = 0;
        for (int level = 1; level < levels; ++level) {
            const auto& ref_level = ref[std::size_t(level)];
            const auto& got_level = got[std::size_t(level)];
            const std::size_t per_level = ref_level.size() / 4;
            double se = 0.0, mean = 0.0;
            for (std::size_t i = 0; i < per_level; ++i) {
                const std::size_t k = i * 4;
                const double r = luminance(&ref_level[k]), g = luminance(&got_level[k]);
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
