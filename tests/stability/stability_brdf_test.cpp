// The GLSL BRDF (shaders/common/brdf.glsl, what PBRForward runs) evaluated on the GPU by a
// compute shader: finite and non-negative at roughness 0 and 1 with N·V and N·L → 0 (and past
// 0), L = −V, and a white furnace: a white surface reflects at most what it receives — true for
// metals and for dielectrics seen from near the normal; a white dielectric at grazing view gains
// energy (the glTF 1 − F(V·H) diffuse weighting), which the test reports and bounds.
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <glm/glm.hpp>

#include <doctest/doctest.h>

#include "core/gl/gl.h"
#include "core/gl/shader.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

constexpr int kPhi = 512, kMu = 256;  // furnace grid: φ × cos θ (uniform in cos θ: dω = dφ dμ)

// Case i: roughness, metallic, N·V, and either an explicit L (mode 0) or the furnace grid (mode 1).
struct Case {
    float roughness, metallic, ndotv;
    glm::vec3 L;
};

const char* kMain = R"(
layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Cases { vec4 cases[]; };   // roughness, metallic, ndotv, mode
layout(std430, binding = 1) readonly buffer Ls { vec4 ls[]; };
layout(std430, binding = 2) writeonly buffer Out { vec4 results[]; };
layout(location = 0) uniform int u_count;
layout(location = 1) uniform int u_phi;
layout(location = 2) uniform int u_mu;
void main() {
    uint gid = gl_GlobalInvocationID.x;
    if (int(gid) >= u_count) return;
    int c = int(gid) / (u_phi * u_mu);
    int k = int(gid) % (u_phi * u_mu);
    vec4 p = cases[c];
    vec3 N = vec3(0, 0, 1);
    float nv = p.z;
    vec3 V = vec3(sqrt(max(1.0 - nv * nv, 0.0)), 0.0, nv);
    vec3 L;
    if (p.w < 0.5) {
        if (k != 0) return;
        L = ls[c].xyz;
    } else {
        float mu = (float(k % u_mu) + 0.5) / float(u_mu);
        float phi = (float(k / u_mu) + 0.5) / float(u_phi) * 6.28318530718;
        float s = sqrt(max(1.0 - mu * mu, 0.0));
        L = vec3(s * cos(phi), s * sin(phi), mu);
    }
    BrdfInput m = BrdfInput(vec3(1.0), p.y, p.x);
    results[gid] = vec4(brdf_eval_cos(m, N, V, L), 0.0);
}
)";

std::string read_text(const std::filesystem::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

// Runs the cases; explicit cases give one vec3 each, furnace cases kPhi × kMu.
std::vector<glm::vec4> run(const std::vector<glm::vec4>& cases, const std::vector<glm::vec4>& ls,
                           int per_case) {
    const std::string src =
        "#version 450 core\n" + read_text(gl::shader_root() / "common" / "brdf.glsl") + kMain;
    const char* text = src.c_str();
    const GLuint prog = glCreateShaderProgramv(GL_COMPUTE_SHADER, 1, &text);
    GLint ok = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetProgramInfoLog(prog, sizeof log, nullptr, log);
        FAIL("compute shader: " << log);
    }
    GLuint bufs[3];
    glCreateBuffers(3, bufs);
    const int count = int(cases.size()) * per_case;
    glNamedBufferStorage(bufs[0], GLsizeiptr(cases.size() * sizeof(glm::vec4)), cases.data(), 0);
    glNamedBufferStorage(bufs[1], GLsizeiptr(ls.size() * sizeof(glm::vec4)), ls.data(), 0);
    std::vector<glm::vec4> out(std::size_t(count), glm::vec4(-7.0f));
    glNamedBufferStorage(bufs[2], GLsizeiptr(out.size() * sizeof(glm::vec4)), out.data(),
                         GL_DYNAMIC_STORAGE_BIT);
    for (GLuint i = 0; i < 3; ++i)
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, i, bufs[i]);
    glUseProgram(prog);
    glProgramUniform1i(prog, 0, count);
    glProgramUniform1i(prog, 1, per_case == 1 ? 1 : kPhi);
    glProgramUniform1i(prog, 2, per_case == 1 ? 1 : kMu);
    glDispatchCompute(GLuint((count + 255) / 256), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glGetNamedBufferSubData(bufs[2], 0, GLsizeiptr(out.size() * sizeof(glm::vec4)), out.data());
    glUseProgram(0);
    for (GLuint i = 0; i < 3; ++i)
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, i, 0);
    glDeleteBuffers(3, bufs);
    glDeleteProgram(prog);
    return out;
}

}  // namespace

TEST_CASE("GLSL BRDF: roughness 0 and 1, N·V and N·L → 0 and below, L = −V: finite, ≥ 0") {
    test::GlErrorGuard guard;
    std::vector<glm::vec4> cases, ls;
    const float ndotvs[] = {1.0f, 0.5f, 1e-3f, 1e-7f, 0.0f, -1e-7f, -0.3f};
    const float ndotls[] = {1.0f, 0.5f, 1e-3f, 1e-7f, 0.0f, -1e-7f, -0.5f};
    for (float rough : {0.0f, 1e-4f, 0.045f, 0.5f, 1.0f})
        for (float metal : {0.0f, 1.0f})
            for (float nv : ndotvs) {
                const glm::vec3 V(std::sqrt(std::max(1.0f - nv * nv, 0.0f)), 0.0f, nv);
                for (float nl : ndotls)
                    for (float side : {1.0f, -1.0f}) {  // mirror direction and the same side as V
                        const float s = std::sqrt(std::max(1.0f - nl * nl, 0.0f));
                        cases.push_back({rough, metal, nv, 0.0f});
                        ls.push_back({side * s, 0.0f, nl, 0.0f});
                    }
                cases.push_back({rough, metal, nv, 0.0f});  // L = −V exactly
                ls.push_back(glm::vec4(-V, 0.0f));
            }
    const auto out = run(cases, ls, 1);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const float rough = cases[i].x, metal = cases[i].y, nv = cases[i].z, lz = ls[i].z;
        CAPTURE(rough);
        CAPTURE(metal);
        CAPTURE(nv);
        CAPTURE(lz);
        for (int c = 0; c < 3; ++c) {
            REQUIRE(std::isfinite(out[i][c]));
            REQUIRE(out[i][c] >= 0.0f);
        }
        // No light from below the surface.
        if (ls[i].z <= 0.0f) CHECK(out[i].x == 0.0f);
    }
}

TEST_CASE("GLSL BRDF: white furnace ≤ 1 over roughness, metallic and view angle") {
    test::GlErrorGuard guard;
    std::vector<glm::vec4> cases;
    for (float rough : {0.25f, 0.5f, 0.75f, 1.0f})
        for (float metal : {0.0f, 1.0f})
            for (float nv : {1.0f, 0.7f, 0.3f, 0.1f})
                cases.push_back({rough, metal, nv, 1.0f});
    const auto out = run(cases, std::vector<glm::vec4>(cases.size()), kPhi * kMu);
    const double d_omega = (2.0 * M_PI / kPhi) * (1.0 / kMu);
    for (std::size_t c = 0; c < cases.size(); ++c) {
        double e = 0.0;
        bool finite = true;
        for (int k = 0; k < kPhi * kMu; ++k) {
            const float v = out[c * std::size_t(kPhi * kMu) + std::size_t(k)].x;
            finite = finite && std::isfinite(v);
            e += double(v) * d_omega;
        }
        const float rough = cases[c].x, metal = cases[c].y, nv = cases[c].z;
        CAPTURE(rough);
        CAPTURE(metal);
        CAPTURE(nv);
        CAPTURE(e);
        REQUIRE(finite);
        CHECK(e > 0.3);  // it does reflect
        if (metal > 0.5f || nv >= 0.7f) {
            CHECK(e <= 1.0 + 0.01);  // 1% for the grid's integration error
        } else {
            // A white dielectric seen at grazing angles reflects more than it receives: glTF's
            // mix weights the diffuse lobe by 1 − F(V·H) per light direction, which does not
            // remove what the specular lobe gains towards the horizon (measured: up to ~1.3 at
            // roughness 0.25, N·V 0.1; each lobe alone stays ≤ 1, tests/passes checks that).
            // Reported, not hidden: WARN shows it on every run; the CHECK bounds it.
            WARN(e <= 1.0 + 0.01);
            CHECK(e <= 1.4);
        }
    }
}
