#include "core/gl/pass_state.h"

#include "core/gl/gl.h"

#include <cstdlib>
#include <cstring>
#include <optional>

namespace facet::gl {

namespace {

// Capabilities the contract keeps disabled.
struct Capability {
    GLenum cap;
    const char* name;
};
constexpr Capability kDisabled[] = {
    {GL_DEPTH_TEST, "GL_DEPTH_TEST"},
    {GL_BLEND, "GL_BLEND"},
    {GL_CULL_FACE, "GL_CULL_FACE"},
    {GL_SCISSOR_TEST, "GL_SCISSOR_TEST"},
    {GL_STENCIL_TEST, "GL_STENCIL_TEST"},
    {GL_POLYGON_OFFSET_FILL, "GL_POLYGON_OFFSET_FILL"},
    {GL_DEPTH_CLAMP, "GL_DEPTH_CLAMP"},
    {GL_RASTERIZER_DISCARD, "GL_RASTERIZER_DISCARD"},
    {GL_SAMPLE_ALPHA_TO_COVERAGE, "GL_SAMPLE_ALPHA_TO_COVERAGE"},
};

// Enumerated state, each with its getter and the value the contract sets.
struct Enumerated {
    GLenum query;
    const char* name;
    GLint expected;
    const char* expected_name;
};
constexpr Enumerated kEnumerated[] = {
    {GL_DEPTH_FUNC, "depth func", GL_LESS, "GL_LESS"},
    {GL_CULL_FACE_MODE, "cull face", GL_BACK, "GL_BACK"},
    {GL_FRONT_FACE, "front face", GL_CCW, "GL_CCW"},
    {GL_BLEND_SRC_RGB, "blend src rgb", GL_ONE, "GL_ONE"},
    {GL_BLEND_SRC_ALPHA, "blend src alpha", GL_ONE, "GL_ONE"},
    {GL_BLEND_DST_RGB, "blend dst rgb", GL_ZERO, "GL_ZERO"},
    {GL_BLEND_DST_ALPHA, "blend dst alpha", GL_ZERO, "GL_ZERO"},
    {GL_BLEND_EQUATION_RGB, "blend equation rgb", GL_FUNC_ADD, "GL_FUNC_ADD"},
    {GL_BLEND_EQUATION_ALPHA, "blend equation alpha", GL_FUNC_ADD, "GL_FUNC_ADD"},
};

std::optional<bool> g_check_override;

std::string hex(GLint v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%04X", unsigned(v));
    return buf;
}

}  // namespace

void restore_pass_state() {
    for (const Capability& c : kDisabled)
        glDisable(c.cap);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glBlendFunc(GL_ONE, GL_ZERO);
    glBlendEquation(GL_FUNC_ADD);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPolygonOffset(0.0f, 0.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void establish_pass_state(unsigned vao) {
    restore_pass_state();
    glUseProgram(0);
    glBindVertexArray(vao);
}

std::vector<std::string> pass_state_differences() {
    std::vector<std::string> out;
    for (const Capability& c : kDisabled)
        if (glIsEnabled(c.cap))
            out.push_back(std::string(c.name) + " is enabled, the contract says disabled");
    for (const Enumerated& e : kEnumerated) {
        GLint v = 0;
        glGetIntegerv(e.query, &v);
        if (v != e.expected)
            out.push_back(std::string(e.name) + " is " + hex(v) + ", the contract says " +
                          e.expected_name);
    }
    GLboolean depth_mask = GL_TRUE;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
    if (!depth_mask) out.push_back("depth writes are off, the contract says on");
    GLboolean mask[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    if (!(mask[0] && mask[1] && mask[2] && mask[3]))
        out.push_back("a colour channel is masked, the contract writes all four");
    GLint polygon[2] = {GL_FILL, GL_FILL};
    glGetIntegerv(GL_POLYGON_MODE, polygon);
    if (polygon[0] != GL_FILL)
        out.push_back("polygon mode is " + hex(polygon[0]) + ", the contract says GL_FILL");
    GLfloat factor = 0.0f, units = 0.0f;
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &factor);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &units);
    if (factor != 0.0f || units != 0.0f) out.push_back("polygon offset is not (0, 0)");
    return out;
}

bool pass_state_check_enabled() {
    if (g_check_override) return *g_check_override;
    if (const char* v = std::getenv("FACET_CHECK_GL_STATE"); v && *v)
        return std::strcmp(v, "0") != 0;
#ifdef NDEBUG
    return false;
#else
    return true;
#endif
}

void set_pass_state_check(bool on) {
    g_check_override = on;
}

}  // namespace facet::gl
