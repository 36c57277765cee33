// The C++ structs that mirror GLSL std140 / std430 blocks (LightBlockStd140, LightDataStd430,
// GpuMaterial) against the layout GL gives the linked program: every member's offset
// (glGetProgramResourceiv GL_OFFSET) equals the struct's offsetof, arrays have the struct's
// stride, and the blocks are the struct's size. A drift on either side fails here instead of
// shading with shifted fields.
#include <cstddef>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/scene/gpu_scene.h"
#include "passes/bound_program.h"
#include "passes/forward_variant.h"
#include "passes/light_block.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

struct Member {
    const char* glsl;  // the resource name GL lists
    std::size_t offset;
};

// The forward variant that declares all three blocks (and reads every light group).
passes::BoundProgram forward_program() {
    passes::ForwardVariant v;
    v.map_lights = v.cube_lights = v.plain_lights = true;
    std::vector<std::filesystem::path> watched;
    return passes::build_bound_program("test", passes::forward_program_desc(v),
                                       passes::forward_interface(), watched);
}

GLint resource_prop(GLuint program, GLenum interface, const char* name, GLenum prop) {
    const GLuint index = glGetProgramResourceIndex(program, interface, name);
    REQUIRE_MESSAGE(index != GL_INVALID_INDEX, name << " is not an active resource");
    GLint value = -1;
    glGetProgramResourceiv(program, interface, index, 1, &prop, 1, nullptr, &value);
    return value;
}

void check_offsets(GLuint program, GLenum interface, const std::vector<Member>& members) {
    for (const Member& m : members) {
        INFO(m.glsl);
        CHECK(resource_prop(program, interface, m.glsl, GL_OFFSET) == GLint(m.offset));
    }
}

}  // namespace

#define FACET_MEMBER(Struct, glsl, field)                                                          \
    Member {                                                                                       \
        glsl, offsetof(Struct, field)                                                              \
    }

TEST_CASE("LightBlockStd140 matches the std140 LightBlock of common/lights.glsl") {
    test::GlErrorGuard guard;
    const passes::BoundProgram p = forward_program();
    using B = passes::LightBlockStd140;
    check_offsets(p.id(), GL_UNIFORM,
                  {FACET_MEMBER(B, "u_light_config", config),
                   FACET_MEMBER(B, "u_shadow_config", shadow_config),
                   FACET_MEMBER(B, "u_ambient", ambient),
                   FACET_MEMBER(B, "u_view_depth", view_depth)});
    CHECK(resource_prop(p.id(), GL_UNIFORM_BLOCK, "LightBlock", GL_BUFFER_DATA_SIZE) ==
          GLint(sizeof(B)));
}

TEST_CASE("LightDataStd430 matches the std430 LightData records of common/lights.glsl") {
    test::GlErrorGuard guard;
    const passes::BoundProgram p = forward_program();
    using L = passes::LightDataStd430;
    check_offsets(p.id(), GL_BUFFER_VARIABLE,
                  {FACET_MEMBER(L, "u_lights[0].position_range", position_range),
                   FACET_MEMBER(L, "u_lights[0].direction_type", direction_type),
                   FACET_MEMBER(L, "u_lights[0].radiance", radiance),
                   FACET_MEMBER(L, "u_lights[0].cone", cone),
                   FACET_MEMBER(L, "u_lights[0].shadow_matrix", shadow_matrix),
                   FACET_MEMBER(L, "u_lights[0].shadow_params", shadow_params),
                   FACET_MEMBER(L, "u_lights[0].cascade", cascade),
                   FACET_MEMBER(L, "u_lights[0].cascade_far", cascade_far)});
    CHECK(resource_prop(p.id(), GL_BUFFER_VARIABLE, "u_lights[0].position_range",
                        GL_TOP_LEVEL_ARRAY_STRIDE) == GLint(sizeof(L)));
    CHECK(resource_prop(p.id(), GL_BUFFER_VARIABLE, "u_lights[0].shadow_matrix",
                        GL_MATRIX_STRIDE) == GLint(sizeof(glm::vec4)));
}

TEST_CASE("GpuMaterial matches the std140 FacetMaterial of common/material.glsl") {
    test::GlErrorGuard guard;
    const passes::BoundProgram p = forward_program();
    using M = GpuMaterial;
    check_offsets(p.id(), GL_UNIFORM,
                  {FACET_MEMBER(M, "FacetMaterial.base_color_factor", base_color_factor),
                   FACET_MEMBER(M, "FacetMaterial.emissive", emissive),
                   FACET_MEMBER(M, "FacetMaterial.params", params),
                   FACET_MEMBER(M, "FacetMaterial.alpha", alpha),
                   FACET_MEMBER(M, "FacetMaterial.has0", has0),
                   FACET_MEMBER(M, "FacetMaterial.has1", has1),
                   FACET_MEMBER(M, "FacetMaterial.channels", channels),
                   FACET_MEMBER(M, "FacetMaterial.uv_sets0", uv_sets0),
                   FACET_MEMBER(M, "FacetMaterial.uv_sets1", uv_sets1),
                   FACET_MEMBER(M, "FacetMaterial.uv_xform[0]", uv_xform),
                   FACET_MEMBER(M, "FacetMaterial.specular_glossiness", specular_glossiness),
                   FACET_MEMBER(M, "FacetMaterial.layer_specular", layer_specular),
                   FACET_MEMBER(M, "FacetMaterial.layer_clearcoat", layer_clearcoat),
                   FACET_MEMBER(M, "FacetMaterial.layer_sheen", layer_sheen),
                   FACET_MEMBER(M, "FacetMaterial.has2", has2),
                   FACET_MEMBER(M, "FacetMaterial.has3", has3),
                   FACET_MEMBER(M, "FacetMaterial.uv_sets2", uv_sets2),
                   FACET_MEMBER(M, "FacetMaterial.uv_sets3", uv_sets3),
                   FACET_MEMBER(M, "FacetMaterial.layer_uv_xform[0]", layer_uv_xform),
                   FACET_MEMBER(M, "FacetMaterial.layer_transmission", layer_transmission),
                   FACET_MEMBER(M, "FacetMaterial.layer_attenuation", layer_attenuation),
                   FACET_MEMBER(M, "FacetMaterial.has4", has4),
                   FACET_MEMBER(M, "FacetMaterial.uv_sets4", uv_sets4),
                   FACET_MEMBER(M, "FacetMaterial.layer_uv_xform2[0]", layer_uv_xform2),
                   FACET_MEMBER(M, "FacetMaterial.layer_iridescence", layer_iridescence),
                   FACET_MEMBER(M, "FacetMaterial.layer_anisotropy", layer_anisotropy)});
    for (const char* array : {"FacetMaterial.uv_xform[0]", "FacetMaterial.layer_uv_xform[0]",
                              "FacetMaterial.layer_uv_xform2[0]"}) {
        INFO(array);
        CHECK(resource_prop(p.id(), GL_UNIFORM, array, GL_ARRAY_STRIDE) ==
              GLint(sizeof(glm::vec4)));
    }
    CHECK(resource_prop(p.id(), GL_UNIFORM_BLOCK, "FacetMaterial", GL_BUFFER_DATA_SIZE) ==
          GLint(sizeof(M)));
}
