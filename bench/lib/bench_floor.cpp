#include "bench/lib/bench_floor.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <random>
#include <vector>

#include "bench/lib/bench.h"
#include "bench/lib/bench_measure.h"
#include "bench/lib/bench_runner.h"
#include "core/gl/objects.h"
#include "core/gl/program_uniforms.h"
#include "core/gl/shader.h"
#include "passes/registry.h"

namespace facet::app::bench {
namespace {

// A 2048² RGBA8 map of noise with a full mip chain: trilinear filtering reads two levels of
// varied texels, as a real model's maps do (a constant map would let caches hide the cost).
gl::Texture noise_map(std::uint32_t seed, const char* label) {
    constexpr int kSize = 2048;
    gl::Texture t(GL_TEXTURE_2D, label);
    int levels = 1;
    while ((kSize >> levels) > 0)
        ++levels;
    glTextureStorage2D(t.id(), levels, GL_RGBA8, kSize, kSize);
    std::vector<std::uint8_t> px(std::size_t(kSize) * kSize * 4);
    std::mt19937 rng(seed);
    for (auto& b : px)
        b = std::uint8_t(rng() & 0xffu);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(t.id(), 0, 0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glGenerateTextureMipmap(t.id());
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    return t;
}

// Two 2048² depth layers (as the default pipeline's two directional maps), compare mode on.
gl::Texture shadow_maps() {
    constexpr int kSize = 2048;
    gl::Texture t(GL_TEXTURE_2D_ARRAY, "bench/floor/shadow");
    glTextureStorage3D(t.id(), 1, GL_DEPTH_COMPONENT32F, kSize, kSize, 2);
    std::vector<float> depth(std::size_t(kSize) * kSize);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.3f, 0.7f);
    for (auto& d : depth)
        d = u(rng);
    for (int layer = 0; layer < 2; ++layer)
        glTextureSubImage3D(t.id(), 0, 0, 0, layer, kSize, kSize, 1, GL_DEPTH_COMPONENT, GL_FLOAT,
                            depth.data());
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(t.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

// Pixels PBRForward shades: where the resolved colour's alpha is above 0 with clear_alpha 0.
std::size_t covered_pixels(const Image& hdr) {
    std::size_t n = 0;
    for (std::size_t p = 0; p < hdr.pixel_count(); ++p)
        if (hdr.f32[p * std::size_t(hdr.channels) + 3] > 0.0f) ++n;
    return n;
}

}  // namespace

FloorTiming time_floor(graph::Extent size, int samples, int warmup, int frames) {
    const gl::ProgramDesc desc = passes::shading_floor_program();
    gl::Program program = gl::build_program(desc);
    // The five maps on units 0-4 and the shadow array on unit 5, as the draw binds them.
    const gl::ProgramUniforms uniforms(program.id(), desc.label);
    uniforms.bind_units({{"u_base", 0},
                         {"u_normal", 1},
                         {"u_mr", 2},
                         {"u_occlusion", 3},
                         {"u_emissive", 4},
                         {"u_shadow", 5}});
    const gl::Texture maps[5] = {noise_map(1, "bench/floor/base"),
                                 noise_map(2, "bench/floor/normal"), noise_map(3, "bench/floor/mr"),
                                 noise_map(4, "bench/floor/occlusion"),
                                 noise_map(5, "bench/floor/emissive")};
    const gl::Texture shadow = shadow_maps();
    // The target: RGBA16F like PBRForward's colour, multisampled as asked.
    gl::Texture target(samples > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D,
                       "bench/floor/target");
    if (samples > 1)
        glTextureStorage2DMultisample(target.id(), samples, GL_RGBA16F, size.width, size.height,
                                      GL_TRUE);
    else
        glTextureStorage2D(target.id(), 1, GL_RGBA16F, size.width, size.height);
    FloorTiming result;
    result.samples = samples;
    if (samples > 1)
        glGetTextureLevelParameteriv(target.id(), 0, GL_TEXTURE_SAMPLES, &result.samples);
    gl::Framebuffer fbo("bench/floor");
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, target.id(), 0);
    gl::VertexArray vao("bench/floor/vao");
    gl::Query query(GL_TIME_ELAPSED, "bench/floor/timer");

    const GLuint prog = program.id();
    // The maps repeat about once per 300 pixels: minified like a model's maps on a few hundred
    // pixels of screen, so trilinear reads two levels.
    glProgramUniform2f(prog, uniforms.location("u_uv_scale"), float(size.width) / 300.0f,
                       float(size.height) / 300.0f);
    const float dirs[6] = {-0.4f, -0.8f, -0.45f, 0.6f, -0.5f, -0.6f};
    const float colors[6] = {3.0f, 3.0f, 3.0f, 1.0f, 1.0f, 1.2f};
    glProgramUniform3fv(prog, uniforms.location("u_light_dir"), 2, dirs);
    glProgramUniform3fv(prog, uniforms.location("u_light_color"), 2, colors);
    std::vector<double> ms, wall_ms;
    for (int f = 0; f < warmup + frames; ++f) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo.id());
        glViewport(0, 0, size.width, size.height);
        glUseProgram(prog);
        for (GLuint u = 0; u < 5; ++u)
            glBindTextureUnit(u, maps[u].id());
        glBindTextureUnit(5, shadow.id());
        glBindVertexArray(vao.id());
        glFinish();
        const auto t0 = std::chrono::steady_clock::now();
        glBeginQuery(GL_TIME_ELAPSED, query.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glEndQuery(GL_TIME_ELAPSED);
        glFinish();
        const double wall =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        GLuint64 ns = 0;
        glGetQueryObjectui64v(query.id(), GL_QUERY_RESULT, &ns);
        if (f >= warmup) {
            ms.push_back(double(ns) * 1e-6);
            wall_ms.push_back(wall);
        }
    }
    glBindVertexArray(0);
    for (GLuint u = 0; u < 6; ++u)
        glBindTextureUnit(u, 0);
    glUseProgram(0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    result.median_ms = median(wall_ms);
    result.query_ms = median(ms);
    result.min_ms = wall_ms.empty() ? 0.0 : *std::min_element(wall_ms.begin(), wall_ms.end());
    result.max_ms = wall_ms.empty() ? 0.0 : *std::max_element(wall_ms.begin(), wall_ms.end());
    result.ns_per_pixel = result.median_ms * 1e6 /
                          double(std::max<std::int64_t>(1, std::int64_t(size.width) * size.height));
    return result;
}

void run_floor(const std::filesystem::path& out_dir, graph::Extent size, int warmup, int frames,
               std::ostream& out) {
    const FloorTiming floor1 = time_floor(size, 1, warmup, frames);
    const FloorTiming floor4 = time_floor(size, 4, warmup, frames);
    std::vector<BenchScene> scenes;
    scenes.push_back(builtin_scene());
    for (auto& s : asset_scenes(default_assets_dir()))
        scenes.push_back(std::move(s));

    std::ofstream csv(out_dir / "floor.csv");
    if (!csv) throw std::runtime_error("cannot write " + (out_dir / "floor.csv").string());
    csv << "row,scene,msaa,width,height,covered_px,gpu_ms,gpu_min_ms,gpu_max_ms,ns_per_covered_px,"
           "floor_ns_per_px,ratio,"
           "floor_query_ms\n";
    auto floor_row = [&](const FloorTiming& f) {
        csv << "floor,-," << f.samples << "," << size.width << "," << size.height << ","
            << std::int64_t(size.width) * size.height << "," << f.median_ms << "," << f.min_ms
            << "," << f.max_ms << "," << f.ns_per_pixel << "," << f.ns_per_pixel << ",1,"
            << f.query_ms << "\n";
    };
    floor_row(floor1);
    floor_row(floor4);
    std::ofstream md(out_dir / "floor.md");
    md << "# The shading floor\n\n`facet bench --no-sweep --no-scaling --no-graph-cost "
          "--no-stability --no-ibl "
          "--no-shadow-fit` writes this file and floor.csv (bench/lib/bench_floor.cpp). The floor "
          "is a "
          "fullscreen pass (shaders/bench/floor.frag) doing the per-pixel work of the default "
          "forward pass: five trilinear 2048² map lookups, a two-light GGX BRDF, 2 × 9 "
          "shadow-compare "
          "taps. PBRForward's GPU time (median of "
       << frames << " frames after " << warmup
       << " warm-up, `forward.json` and `forward_nomsaa.json`) is divided by the pixels it covers "
          "(alpha > 0 with `clear_alpha` 0) and compared with the floor's time per pixel at the "
          "same "
          "sample count. The floor is timed on the wall clock (glFinish before and after its one "
          "draw): llvmpipe's GL_TIME_ELAPSED query around a lone draw ends before the tiles are "
          "rasterized and reads a fraction of it (`floor_query_ms` in floor.csv). PBRForward's "
          "time is "
          "the executor's per-pass query (what `facet render --stats` reports), whose accuracy on "
          "llvmpipe this does not establish: read the ratio as an estimate.\n\n"
       << "| row | MSAA | covered px | GPU ms (min–max) | ns / covered px | floor ns / px | ratio "
          "|\n"
       << "|---|---|---|---|---|---|---|\n";
    auto md_floor = [&](const FloorTiming& f) {
        md << "| floor | " << f.samples << "× | " << size.width * size.height << " | "
           << f.median_ms << " (" << f.min_ms << "–" << f.max_ms << ") | " << f.ns_per_pixel
           << " | " << f.ns_per_pixel << " | 1 |\n";
    };
    md_floor(floor1);
    md_floor(floor4);
    for (BenchScene& s : scenes) {
        Renderer r(std::move(s.scene), s.camera);
        for (int msaa : {1, 4}) {
            SweepPoint p = default_point();
            p.msaa = msaa;
            graph::PipelineDesc d = point_desc(p);
            set(d, "forward.clear_alpha=0");
            r.use(d, size);
            const FrameTiming t = r.time_frames(warmup, frames);
            r.render();
            const std::size_t covered = covered_pixels(r.read("hdr"));
            double gpu = 0.0;
            for (const auto& pt : t.report.passes)
                if (pt.pass == "forward") gpu = pt.gpu_ms;
            const FloorTiming& f = msaa > 1 ? floor4 : floor1;
            const double ns = covered ? gpu * 1e6 / double(covered) : 0.0;
            const double ratio = f.ns_per_pixel > 0 ? ns / f.ns_per_pixel : 0.0;
            csv << "forward," << s.name << "," << (msaa > 1 ? f.samples : 1) << "," << size.width
                << "," << size.height << "," << covered << "," << gpu << ",,," << ns << ","
                << f.ns_per_pixel << "," << ratio << ",\n";
            md << "| PBRForward, " << s.name << " | " << (msaa > 1 ? f.samples : 1) << "× | "
               << covered << " | " << gpu << " | " << ns << " | " << f.ns_per_pixel << " | **"
               << ratio << "×** |\n";
            out << "bench: floor: " << s.name << " " << msaa << "x: PBRForward " << gpu
                << " ms over " << covered << " px = " << ns << " ns/px, floor " << f.ns_per_pixel
                << " ns/px: " << ratio << "x\n";
        }
    }
    md << "\nPer-pass GPU medians are the executor's (GL_TIME_ELAPSED, never waited for); the "
          "floor's "
          "are single draws waited for. The min–max of the forward rows is not recorded (the "
          "executor keeps medians only).\n";
}

}  // namespace facet::app::bench
