// GpuScene upload and shaders/common/material.glsl: the default scene and DamagedHelmet upload
// without GL errors, colour maps get sRGB formats with full mip chains, and a shader built on
// material.glsl reads the right material values back.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "core/gl/objects.h"
#include "core/scene/default_scene.h"
#include "core/scene/gpu_scene.h"
#include "core/scene/import.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {
std::string material_glsl() {
    std::ifstream in(std::string(FACET_SOURCE_ROOT) + "/shaders/common/material.glsl");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

GLuint compile(GLenum stage, const std::string& src) {
    const GLuint s = glCreateShader(stage);
    const char* p = src.c_str();
    glShaderSource(s, 1, &p, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(s, sizeof(log), nullptr, log);
        FAIL("shader compile failed: " << log);
    }
    return s;
}

// Output: 0 = base colour, 1 = world normal * 0.5 + 0.5 (w = |n|), 2 = (metallic, roughness,
// occlusion, alpha).
gl::Program material_program() {
    const std::string lib = material_glsl();
    const std::string vs = "#version 450 core\n#define FACET_MATERIAL_ATTRIBUTES_ONLY\n" + lib + R"(
layout(location = FACET_ATTR_POSITION) in vec3 a_position;
layout(location = FACET_ATTR_NORMAL) in vec3 a_normal;
layout(location = FACET_ATTR_UV0) in vec2 a_uv0;
layout(location = FACET_ATTR_UV1) in vec2 a_uv1;
layout(location = FACET_ATTR_TANGENT) in vec4 a_tangent;
layout(location = 0) uniform mat4 u_view_proj;
layout(location = 1) uniform mat4 u_model;
layout(location = 2) uniform mat3 u_normal_matrix;
out vec3 v_normal; out vec4 v_tangent; out vec2 v_uv0; out vec2 v_uv1;
void main() {
    v_normal = u_normal_matrix * a_normal;
    v_tangent = vec4(mat3(u_model) * a_tangent.xyz, a_tangent.w);
    v_uv0 = a_uv0; v_uv1 = a_uv1;
    gl_Position = u_view_proj * u_model * vec4(a_position, 1.0);
})";
    const std::string fs = "#version 450 core\n" + lib + R"(
in vec3 v_normal; in vec4 v_tangent; in vec2 v_uv0; in vec2 v_uv1;
layout(location = 3) uniform int u_output;
layout(location = 0) out vec4 o_color;
void main() {
    MaterialSample m = sample_material(v_uv0, v_uv1, v_normal, v_tangent, gl_FrontFacing);
    if (material_discard(m)) discard;
    if (u_output == 0) o_color = vec4(m.base_color, 1.0);
    else if (u_output == 1) o_color = vec4(m.normal * 0.5 + 0.5, length(m.normal));
    else o_color = vec4(m.metallic, m.roughness, m.occlusion, m.alpha);
})";
    const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
    const GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    REQUIRE(ok);
    // material.glsl names its block and maps only: point them at GpuScene's binding and units
    // (what passes::material_interface() does for the scene passes).
    glUniformBlockBinding(p, glGetUniformBlockIndex(p, "FacetMaterial"), kMaterialUboBinding);
    const std::pair<const char*, GLuint> maps[] = {
        {"u_base_color_map", kUnitBaseColor}, {"u_metallic_roughness_map", kUnitMetallicRoughness},
        {"u_metallic_map", kUnitMetallic},    {"u_roughness_map", kUnitRoughness},
        {"u_normal_map", kUnitNormal},        {"u_occlusion_map", kUnitOcclusion},
        {"u_emissive_map", kUnitEmissive}};
    for (const auto& [name, unit] : maps)
        glProgramUniform1i(p, glGetUniformLocation(p, name), GLint(unit));
    return gl::Program::adopt(p);
}

// Renders every draw with `output` into a size x size RGBA32F target; returns the pixels.
std::vector<float> render(const Scene& scene, const GpuScene& gpu, const gl::Program& prog,
                          int output, int size) {
    gl::Texture color(GL_TEXTURE_2D, "test/scene color");
    glTextureStorage2D(color.id(), 1, GL_RGBA32F, size, size);
    gl::Texture depth(GL_TEXTURE_2D, "test/scene depth");
    glTextureStorage2D(depth.id(), 1, GL_DEPTH_COMPONENT32F, size, size);
    gl::Framebuffer fbo("test/scene fbo");
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, color.id(), 0);
    glNamedFramebufferTexture(fbo.id(), GL_DEPTH_ATTACHMENT, depth.id(), 0);
    REQUIRE(glCheckNamedFramebufferStatus(fbo.id(), GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
    const float clear[4] = {-1, -1, -1, -1};
    glClearNamedFramebufferfv(fbo.id(), GL_COLOR, 0, clear);
    glClearNamedFramebufferfi(fbo.id(), GL_DEPTH_STENCIL, 0, 1.0f, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glViewport(0, 0, size, size);
    glEnable(GL_DEPTH_TEST);
    glUseProgram(prog.id());
    const Camera& cam = scene.cameras.front();
    const glm::mat4 vp = cam.projection(1.0f) * cam.view();
    glProgramUniformMatrix4fv(prog.id(), 0, 1, GL_FALSE, &vp[0][0]);
    glProgramUniform1i(prog.id(), 3, output);
    glBindVertexArray(gpu.vertex_array());
    for (const DrawItem& d : gpu.draws()) {
        glProgramUniformMatrix4fv(prog.id(), 1, 1, GL_FALSE, &d.model[0][0]);
        glProgramUniformMatrix3fv(prog.id(), 2, 1, GL_FALSE, &d.normal_matrix[0][0]);
        gpu.bind_material(d.material);
        gpu.draw(d);
    }
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDisable(GL_DEPTH_TEST);
    std::vector<float> px(std::size_t(size * size * 4));
    glGetTextureImage(color.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * sizeof(float)),
                      px.data());
    return px;
}
}  // namespace

TEST_CASE("GpuScene: the default scene uploads, sorts and shades with material.glsl") {
    test::GlErrorGuard guard;
    const Scene scene = make_default_scene();
    const GpuScene gpu(scene);
    CHECK(gpu.draws().size() == 13);
    CHECK(gpu.material_count() == 13);
    CHECK(gpu.texture_count() == 0);
    CHECK(gpu.material_stride() % 16 == 0);
    for (const auto& d : gpu.draws()) {
        CHECK(d.alpha_mode == AlphaMode::Opaque);
        CHECK(!d.mirrored);
        CHECK(d.index_count > 0);
    }
    CHECK(gpu.material(6).params.x == 1.0f);  // metal row
    CHECK(gpu.material(0).params.x == 0.0f);
    CHECK_REL(gpu.material(5).params.y, 1.0, 1e-6);
    CHECK(gpu.material(0).uv_xform[0] == glm::vec4(1, 0, 0, 0));
    CHECK(gpu.material(0).uv_xform[1] == glm::vec4(0, 1, 0, 0));

    const gl::Program prog = material_program();
    const int size = 96;
    const auto base = render(scene, gpu, prog, 0, size);
    int ground = 0, red = 0, gold = 0, other = 0, empty = 0;
    for (int i = 0; i < size * size; ++i) {
        const glm::vec3 c(base[std::size_t(4 * i)], base[std::size_t(4 * i + 1)],
                          base[std::size_t(4 * i + 2)]);
        auto is = [&](glm::vec3 want) { return glm::length(c - want) < 1e-3f; };
        if (c.x < 0)
            ++empty;
        else if (is(glm::vec3(0.55f)))
            ++ground;
        else if (is({0.8f, 0.18f, 0.12f}))
            ++red;
        else if (is({0.95f, 0.78f, 0.45f}))
            ++gold;
        else
            ++other;
    }
    MESSAGE("ground " << ground << ", dielectric " << red << ", metal " << gold << ", empty "
                      << empty);
    CHECK(other == 0);  // factors arrive exactly (no texture: no fallback tint)
    CHECK(ground > size * size / 4);
    CHECK(red > 100);
    CHECK(gold > 100);
    const auto mr = render(scene, gpu, prog, 2, size);
    const auto nrm = render(scene, gpu, prog, 1, size);
    for (int i = 0; i < size * size; ++i) {
        if (mr[std::size_t(4 * i)] < -0.5f) continue;
        CHECK(mr[std::size_t(4 * i + 2)] == 1.0f);  // no occlusion map
        // length(normalize(n)) on the GPU: a few float ulps; 1e-5 absolute (was epsilon(1e-3),
        // ±2e-3, which an unnormalized normal 0.2 % long would have passed).
        CHECK_ABS(nrm[std::size_t(4 * i + 3)], 1.0, 1e-5);
    }
}

TEST_CASE("GpuScene: DamagedHelmet gets sRGB colour maps, mip chains and unit normals") {
    const auto path = test::asset_or_skip("damaged_helmet/glTF/DamagedHelmet.gltf");
    if (path.empty()) return;
    const Scene scene = import_scene(path);
    test::GlErrorGuard guard;
    const GpuScene gpu(scene);
    REQUIRE(gpu.texture_count() == 5);
    MESSAGE("max anisotropy " << gpu.max_anisotropy());
    for (std::size_t i = 0; i < gpu.texture_count(); ++i) {
        GLint fmt = 0, levels = 0;
        glGetTextureLevelParameteriv(gpu.texture(i), 0, GL_TEXTURE_INTERNAL_FORMAT, &fmt);
        glGetTextureParameteriv(gpu.texture(i), GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
        CHECK(levels == 12);  // 2048 → 1
        const bool srgb = scene.textures[i].srgb;
        CHECK((fmt == GL_SRGB8 || fmt == GL_SRGB8_ALPHA8) == srgb);
    }
    CHECK(gpu.material(0).has0 == glm::ivec4(1, 1, 0, 0));
    CHECK(gpu.material(0).has1 == glm::ivec4(1, 1, 1, 0));
    const gl::Program prog = material_program();
    const int size = 64;
    const auto nrm = render(scene, gpu, prog, 1, size);
    const auto base = render(scene, gpu, prog, 0, size);
    int covered = 0;
    for (int i = 0; i < size * size; ++i) {
        if (nrm[std::size_t(4 * i + 3)] < 0) continue;
        ++covered;
        CHECK_ABS(nrm[std::size_t(4 * i + 3)], 1.0, 1e-5);  // as above (was epsilon(1e-3))

        for (int c = 0; c < 3; ++c)
            CHECK(std::isfinite(base[std::size_t(4 * i + c)]));
    }
    CHECK(covered > size * size / 10);  // the orbit camera frames the helmet (its bounding sphere)
}
