// The layered lobes as PBRForward runs them (shaders/common/layers.glsl with FACET_SPECULAR_EXT,
// FACET_CLEARCOAT and FACET_SHEEN: layers_eval_cos), evaluated on the GPU by a compute shader:
// finite and non-negative at roughness 0 and 1, ior 1 and 3, N·V and N·L → 0 and L = −V; and a
// white furnace per lobe and per combination: ∫ f (N·L) dω ≤ 1 + 2 % for a coat over a white metal,
// a sheen over a black base (where the integral is also the baked table's E, passes/sheen_lut.h),
// and a sheen or a coat over a white dielectric never adds to what the dielectric alone reflects.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include <glm/glm.hpp>

#include <doctest/doctest.h>

#include "core/gl/gl.h"
#include "core/gl/shader.h"
#include "core/scene/gpu_scene.h"
#include "passes/bound_program.h"
#include "passes/forward_layers.h"
#include "passes/sheen_lut.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

constexpr int kPhi = 512, kMu = 256;  // furnace grid: φ × cos θ (dω = dφ dμ)

// One case: the base, the lobes, the view, and an explicit L (explicit mode) or the furnace grid.
struct Case {
    glm::vec3 base{1.0f};
    float roughness = 0.5f, metallic = 0.0f;
    float ndotv = 1.0f;
    float clearcoat = 0.0f, clearcoat_roughness = 0.0f;
    float ior = 1.5f, specular_weight = 1.0f;
    glm::vec3 sheen{0.0f};
    float sheen_roughness = 0.0f;
    glm::vec3 L{0, 0, 1};
};

const char* kSource = R"(#version 450 core
#include "common/surface.glsl"
#include "common/brdf.glsl"
#include "common/layers.glsl"
layout(local_size_x = 256) in;
struct CaseData { vec4 a, b, c, d, l; };  // base + roughness | metallic, ndotv, mode, - |
                                          // clearcoat, cc roughness, ior, specular weight |
                                          // sheen rgb + roughness | L
layout(std430, binding = 0) readonly buffer Cases { CaseData cases[]; };
layout(std430, binding = 2) writeonly buffer Out { vec4 results[]; };
layout(location = 0) uniform int u_count;
layout(location = 1) uniform int u_phi;
layout(location = 2) uniform int u_mu;
void main() {
    uint gid = gl_GlobalInvocationID.x;
    if (int(gid) >= u_count) return;
    int c = int(gid) / (u_phi * u_mu);
    int k = int(gid) % (u_phi * u_mu);
    CaseData p = cases[c];
    vec3 N = vec3(0, 0, 1);
    float nv = p.b.y;
    vec3 V = vec3(sqrt(max(1.0 - nv * nv, 0.0)), 0.0, nv);
    vec3 L;
    if (p.b.z < 0.5) {
        L = p.l.xyz;
    } else {
        float mu = (float(k % u_mu) + 0.5) / float(u_mu);
        float phi = (float(k / u_mu) + 0.5) / float(u_phi) * 6.28318530718;
        float s = sqrt(max(1.0 - mu * mu, 0.0));
        L = vec3(s * cos(phi), s * sin(phi), mu);
    }
    Layers ly;
    ly.specular_weight = p.c.w;
    ly.f0_dielectric = vec3(layers_f0_from_ior(p.c.z));
    ly.clearcoat = p.c.x;
    ly.clearcoat_roughness = p.c.y;
    ly.clearcoat_normal = N;
    ly.clearcoat_f0 = vec3(layers_f0_from_ior(p.c.z));
    ly.sheen_color = p.d.rgb;
    ly.sheen_roughness = p.d.w;
    BrdfInput m = BrdfInput(p.a.rgb, p.b.x, p.a.w);
    results[gid] = vec4(layers_eval_cos(m, ly, N, V, L), 0.0);
}
)";

// Explicit cases give one value each, furnace cases kPhi × kMu.
std::vector<glm::vec4> run(const std::vector<Case>& cases, bool furnace) {
    const std::filesystem::path dir = test::temp_dir("stability_layers");
    const std::filesystem::path file = dir / "layers_probe.comp";
    std::ofstream(file) << kSource;
    gl::ProgramDesc desc{"test/layers probe",
                         {{GL_COMPUTE_SHADER, file}},
                         {"FACET_SPECULAR_EXT", "FACET_CLEARCOAT", "FACET_SHEEN"}};
    const gl::Program prog = gl::build_program(desc);
    // The shaders name their samplers and blocks only (as PBRForward: the sheen table by name).
    // FacetMaterial is active (surface.glsl) but the probe binds no material buffer: it stays
    // on GpuScene's binding point, with nothing there, as before by-name binding.
    passes::ProgramInterface iface;
    iface.samplers = {{"u_sheen_lut", passes::kSheenLutUnit}};
    iface.uniform_blocks = {{"FacetMaterial", kMaterialUboBinding}};
    iface.storage_blocks = {{"Cases", 0}, {"Out", 2}};  // the probe's own explicit bindings
    passes::bind_program_interface(prog.id(), desc.label, iface);

    std::vector<glm::vec4> data;
    for (const Case& c : cases) {
        data.push_back(glm::vec4(c.base, c.roughness));
        data.push_back({c.metallic, c.ndotv, furnace ? 1.0f : 0.0f, 0.0f});
        data.push_back({c.clearcoat, c.clearcoat_roughness, c.ior, c.specular_weight});
        data.push_back(glm::vec4(c.sheen, c.sheen_roughness));
        data.push_back(glm::vec4(c.L, 0.0f));
    }
    const int per_case = furnace ? kPhi * kMu : 1;
    const int count = int(cases.size()) * per_case;
    GLuint bufs[2];
    glCreateBuffers(2, bufs);
    glNamedBufferStorage(bufs[0], GLsizeiptr(data.size() * sizeof(glm::vec4)), data.data(), 0);
    std::vector<glm::vec4> out(std::size_t(count), glm::vec4(-7.0f));
    glNamedBufferStorage(bufs[1], GLsizeiptr(out.size() * sizeof(glm::vec4)), out.data(),
                         GL_DYNAMIC_STORAGE_BIT);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, bufs[0]);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, bufs[1]);

    const std::vector<float>& table = passes::sheen::albedo_table();
    GLuint lut = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &lut);
    glTextureStorage2D(lut, 1, GL_R32F, passes::sheen::kLutSize, passes::sheen::kLutSize);
    glTextureSubImage2D(lut, 0, 0, 0, passes::sheen::kLutSize, passes::sheen::kLutSize, GL_RED,
                        GL_FLOAT, table.data());
    glTextureParameteri(lut, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(lut, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(lut, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(lut, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTextureUnit(passes::kSheenLutUnit, lut);

    glUseProgram(prog.id());
    glProgramUniform1i(prog.id(), 0, count);
    glProgramUniform1i(prog.id(), 1, furnace ? kPhi : 1);
    glProgramUniform1i(prog.id(), 2, furnace ? kMu : 1);
    glDispatchCompute(GLuint((count + 255) / 256), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glGetNamedBufferSubData(bufs[1], 0, GLsizeiptr(out.size() * sizeof(glm::vec4)), out.data());
    glUseProgram(0);
    glBindTextureUnit(passes::kSheenLutUnit, 0);
    glDeleteTextures(1, &lut);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, 0);
    glDeleteBuffers(2, bufs);
    return out;
}

// ∫ f (N·L) dω per case (max over the channels), and whether every sample was finite and ≥ 0.
std::vector<double> furnace(const std::vector<Case>& cases, bool& sane) {
    const auto out = run(cases, true);
    const double d_omega = (2.0 * M_PI / kPhi) * (1.0 / kMu);
    std::vector<double> e(cases.size(), 0.0);
    sane = true;
    for (std::size_t c = 0; c < cases.size(); ++c) {
        glm::dvec3 sum(0.0);
        for (int k = 0; k < kPhi * kMu; ++k) {
            const glm::vec4 v = out[c * std::size_t(kPhi * kMu) + std::size_t(k)];
            for (int i = 0; i < 3; ++i)
                sane = sane && std::isfinite(v[i]) && v[i] >= 0.0f;
            sum += glm::dvec3(v) * d_omega;
        }
        e[c] = std::max(sum.x, std::max(sum.y, sum.z));
    }
    return e;
}

}  // namespace

TEST_CASE(
    "GLSL layers: roughness 0 and 1, ior 1 and 3, grazing and opposite directions: finite, >= 0") {
    test::GlErrorGuard guard;
    std::vector<Case> cases;
    const std::vector<glm::vec3> ls = {
        {0, 0, 1}, {0.6f, 0, 0.8f},  {1, 0, 0}, {0.9999f, 0, 0.0141f},
        {0, 1, 0}, {0.6f, 0, -0.8f}, {0, 0, -1}};
    for (float r : {0.0f, 1.0f})
        for (float ior : {1.0f, 1.5f, 3.0f, 0.0f})
            for (float nv : {1.0f, 0.5f, 1e-5f, 0.0f})
                for (const glm::vec3& L : ls) {
                    Case c;
                    c.roughness = r;
                    c.clearcoat = 1.0f;
                    c.clearcoat_roughness = r;
                    c.sheen = glm::vec3(1.0f);
                    c.sheen_roughness = r;
                    c.ior = ior;
                    c.ndotv = nv;
                    c.L = glm::normalize(L);
                    cases.push_back(c);
                    // L = −V as well.
                    c.L = -glm::vec3(std::sqrt(std::max(0.0f, 1.0f - nv * nv)), 0.0f, nv);
                    cases.push_back(c);
                }
    const auto out = run(cases, false);
    int bad = 0;
    for (std::size_t i = 0; i < cases.size(); ++i)
        for (int k = 0; k < 3; ++k)
            // Bounded by the lobes' peaks: GGX D·V at the roughness floor (0.025: about 2e5 at
            // normal incidence; the earlier floor 0.045 gave 2e4), base and coat together.
            if (!std::isfinite(out[i][k]) || out[i][k] < 0.0f || out[i][k] > 4e6f) {
                if (bad++ < 5)
                    MESSAGE("case " << i << ": roughness " << cases[i].roughness << " ior "
                                    << cases[i].ior << " n.v " << cases[i].ndotv << " -> "
                                    << out[i][k]);
            }
    CHECK(bad == 0);
}

TEST_CASE("GLSL layers: white furnace <= 1 + 2 % per lobe and per combination") {
    test::GlErrorGuard guard;
    std::vector<Case> cases;
    struct Expect {
        enum Kind { AtMostOne, NoGain, SheenTable } kind;
        int reference = -1;  // NoGain: the case without the lobe
    };
    std::vector<Expect> expect;
    auto add = [&](Case c, Expect e) {
        cases.push_back(c);
        expect.push_back(e);
        return int(cases.size()) - 1;
    };
    for (float nv : {1.0f, 0.5f, 0.1f}) {
        for (float r : {0.25f, 0.6f, 1.0f}) {
            // Coat over a white metal (base roughness 0.5): the coat takes clearcoat × F and the
            // metal keeps the rest.
            Case coat;
            coat.metallic = 1.0f;
            coat.ndotv = nv;
            coat.clearcoat = 1.0f;
            coat.clearcoat_roughness = r;
            add(coat, {Expect::AtMostOne});
            // Coat at ior 3 (F0 0.25) over the same metal.
            coat.ior = 3.0f;
            add(coat, {Expect::AtMostOne});
            // Sheen alone (black base, no specular): its integral is the table's E.
            Case sheen;
            sheen.base = glm::vec3(0.0f);
            sheen.specular_weight = 0.0f;
            sheen.ndotv = nv;
            sheen.sheen = glm::vec3(1.0f);
            sheen.sheen_roughness = r;
            add(sheen, {Expect::SheenTable});
            // Sheen over a white dielectric, and coat + sheen over it: no gain over the
            // dielectric alone (which itself exceeds 1 at grazing view: glTF's 1 − F(V·H)
            // diffuse weighting, tests/stability/stability_brdf_test.cpp).
            Case plain;
            plain.ndotv = nv;
            const int ref = add(plain, {Expect::NoGain, -1});
            Case over = plain;
            over.sheen = glm::vec3(1.0f);
            over.sheen_roughness = r;
            add(over, {Expect::NoGain, ref});
            over.clearcoat = 1.0f;
            over.clearcoat_roughness = r;
            add(over, {Expect::NoGain, ref});
            // ior 1 (no dielectric reflection) and 3 with a coat: each at most 1 near the normal.
            for (float ior : {1.0f, 3.0f}) {
                Case d = plain;
                d.ior = ior;
                d.clearcoat = 1.0f;
                d.clearcoat_roughness = r;
                add(d, {nv >= 0.5f ? Expect::AtMostOne : Expect::NoGain, ref});
            }
        }
    }
    bool sane = true;
    const std::vector<double> e = furnace(cases, sane);
    CHECK(sane);
    double worst_one = 0.0, worst_table = 0.0, worst_gain = 0.0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        if (expect[i].kind == Expect::AtMostOne) worst_one = std::max(worst_one, e[i]);
        if (expect[i].kind == Expect::SheenTable)
            worst_table = std::max(
                worst_table,
                std::abs(e[i] - passes::sheen::albedo(cases[i].ndotv, cases[i].sheen_roughness)));
        if (expect[i].kind == Expect::NoGain && expect[i].reference >= 0)
            worst_gain =
                std::max(worst_gain, e[i] / std::max(1.0, e[std::size_t(expect[i].reference)]));
    }
    std::printf("layers furnace: %zu cases; coat over metal / ior 1, 3 near the normal: max %.4f; "
                "sheen alone vs "
                "the table: max |diff| %.4f; over a white dielectric: max ratio to it %.4f\n",
                cases.size(), worst_one, worst_table, worst_gain);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        CAPTURE(i);
        CAPTURE(c.ndotv);
        CAPTURE(c.clearcoat_roughness);
        CAPTURE(c.sheen_roughness);
        CAPTURE(c.ior);
        CAPTURE(e[i]);
        switch (expect[i].kind) {
        case Expect::AtMostOne:
            CHECK(e[i] <= 1.02);
            break;
        case Expect::SheenTable: {
            const double table = passes::sheen::albedo(c.ndotv, c.sheen_roughness);
            CAPTURE(table);
            CHECK(e[i] <= 1.02);
            CHECK(std::abs(e[i] - table) <= 0.02 * std::max(table, 0.05));
            break;
        }
        case Expect::NoGain:
            if (expect[i].reference >= 0) {
                CAPTURE(e[std::size_t(expect[i].reference)]);
                CHECK(e[i] <= std::max(1.0, e[std::size_t(expect[i].reference)]) * 1.02);
            }
            break;
        }
        CHECK(e[i] > 0.0);
    }
}
