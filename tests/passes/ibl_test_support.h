#pragma once
// The IBL pass chain run by hand through PassHarness (EnvironmentCubemap → DiffuseIrradiance,
// SpecularPrefilter; BRDFLut) at test sizes, and readbacks of 2D-array resources.
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "graph/pass.h"
#include "tests/passes/pass_harness.h"
#include "tests/support/gl_fixture.h"

namespace facet::test {

struct IblSizes {
    int env = 16, irradiance = 8, prefiltered = 32, levels = 6, samples = 64, lut = 64,
        lut_samples = 512;
};

struct IblChain {
    std::unique_ptr<PassHarness> env, irradiance, prefilter, lut;
    graph::TextureView env_view, irradiance_view, prefiltered_view, lut_view;
    graph::FrameData frame;

    // `file` "" = procedural (`procedural` = "sky" or "uniform").
    IblChain(const std::string& file, const std::string& procedural, const IblSizes& s,
             bool no_cache = false) {
        env = std::make_unique<PassHarness>("EnvironmentCubemap");
        env->set("file", file);
        env->set("procedural", procedural);
        env->set("size", s.env);
        env->set("no_cache", no_cache);
        graph::ResolvedDesc env_desc{graph::Format::RGBA16F, s.env, s.env, 1, 6};
        env_desc.mips = graph::full_mip_count(s.env, s.env);  // as EnvironmentCubemap declares
        env_view = env->output("environment", env_desc);
        irradiance = std::make_unique<PassHarness>("DiffuseIrradiance");
        irradiance->set("size", s.irradiance);
        irradiance->set("no_cache", no_cache);
        irradiance->input("environment", env_view);
        irradiance_view = irradiance->output(
            "irradiance", {graph::Format::RGBA16F, s.irradiance, s.irradiance, 1, 6});
        prefilter = std::make_unique<PassHarness>("SpecularPrefilter");
        prefilter->set("size", s.prefiltered);
        prefilter->set("levels", s.levels);
        prefilter->set("samples", s.samples);
        prefilter->set("no_cache", no_cache);
        prefilter->input("environment", env_view);
        graph::ResolvedDesc pre_desc{graph::Format::RGBA16F, s.prefiltered, s.prefiltered, 1, 6};
        pre_desc.mips = s.levels;  // a roughness per mip level
        prefiltered_view = prefilter->output("prefiltered", pre_desc);
        lut = std::make_unique<PassHarness>("BRDFLut");
        lut->set("size", s.lut);
        lut->set("samples", s.lut_samples);
        lut->set("no_cache", no_cache);
        lut_view = lut->output("lut", {graph::Format::RG16F, s.lut, s.lut, 1, 1});
    }
    void run() {
        env->run(frame);
        irradiance->run(frame);
        prefilter->run(frame);
        lut->run(frame);
    }
};

// Every layer of mip level `level` of a (2D-array) colour texture as float RGBA.
inline std::vector<float> read_level(const graph::TextureView& v, int level) {
    const graph::ResolvedDesc l = graph::level_desc(v.desc, level);
    std::vector<float> px(std::size_t(l.width) * std::size_t(l.height) *
                          std::size_t(std::max(1, v.desc.layers)) * 4);
    glGetTextureImage(v.texture, level, GL_RGBA, GL_FLOAT, GLsizei(px.size() * sizeof(float)),
                      px.data());
    return px;
}
// Every layer of every mip level (level 0 first) as float RGBA.
inline std::vector<float> read_layers(const graph::TextureView& v) {
    std::vector<float> px;
    for (int level = 0; level < std::max(1, v.desc.mips); ++level) {
        const std::vector<float> l = read_level(v, level);
        px.insert(px.end(), l.begin(), l.end());
    }
    return px;
}
// The raw half floats of every level of an RGBA16F/RG16F texture (bit-exact comparisons).
inline std::vector<std::uint16_t> read_half_bits(const graph::TextureView& v) {
    const int channels = v.desc.format == graph::Format::RG16F ? 2 : 4;
    std::vector<std::uint16_t> px;
    for (int level = 0; level < std::max(1, v.desc.mips); ++level) {
        const graph::ResolvedDesc l = graph::level_desc(v.desc, level);
        std::vector<std::uint16_t> lp(std::size_t(l.width) * std::size_t(l.height) *
                                      std::size_t(std::max(1, v.desc.layers)) *
                                      std::size_t(channels));
        glGetTextureImage(v.texture, level, channels == 2 ? GL_RG : GL_RGBA, GL_HALF_FLOAT,
                          GLsizei(lp.size() * sizeof(std::uint16_t)), lp.data());
        px.insert(px.end(), lp.begin(), lp.end());
    }
    return px;
}

// Points the disk cache at a fresh folder for the test (and restores nothing: every IBL test
// sets its own).
inline std::filesystem::path use_temp_cache(const std::string& name) {
    const std::filesystem::path dir = temp_dir(name);
    setenv("XDG_CACHE_HOME", dir.c_str(), 1);
    unsetenv("FACET_NO_CACHE");
    return dir;
}

}  // namespace facet::test
