// The scene passes bind by the names their shaders declare (passes/bound_program.h): every
// sampler of a forward variant lands on its own unit, the one the C++ binds, the blocks on their
// binding points, and an active sampler or block the pass does not feed is refused by name.
#include <algorithm>
#include <map>
#include <set>

#include <doctest/doctest.h>

#include "core/gl/program_reflect.h"
#include "core/scene/gpu_scene.h"
#include "passes/bound_program.h"
#include "passes/forward_variant.h"
#include "passes/light_block.h"
#include "passes/scene_bindings.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

// Every lobe, IBL with the sheen cube, AO and all three light groups: the most samplers a
// forward variant reads at once.
passes::ForwardVariant every_feature() {
    passes::ForwardVariant v;
    v.ibl = v.ao = true;
    v.map_lights = v.cube_lights = v.plain_lights = true;
    v.specular_ext = v.clearcoat = v.sheen = v.transmission = v.iridescence = v.anisotropy = true;
    v.sheen_cube = true;
    return v;
}
passes::ForwardVariant with_visibility() {
    passes::ForwardVariant v;
    v.visibility = v.plain_lights = true;
    return v;
}

passes::BoundProgram build(const passes::ForwardVariant& v,
                           const passes::ProgramInterface& iface = passes::forward_interface()) {
    std::vector<std::filesystem::path> watched;
    return passes::build_bound_program("test", passes::forward_program_desc(v), iface, watched);
}

GLuint interface_unit(const std::vector<passes::NamedUnit>& table, const std::string& name) {
    for (const auto& e : table)
        if (e.name == name) return e.unit;
    FAIL("no entry for " << name);
    return 0;
}

GLint block_binding(GLuint program, GLenum interface, const char* name) {
    const GLuint index = glGetProgramResourceIndex(program, interface, name);
    REQUIRE_MESSAGE(index != GL_INVALID_INDEX, name);
    const GLenum prop = GL_BUFFER_BINDING;
    GLint binding = -1;
    glGetProgramResourceiv(program, interface, index, 1, &prop, 1, nullptr, &binding);
    return binding;
}

}  // namespace

TEST_CASE("a forward variant with every feature gets each sampler on its own unit, by name") {
    test::GlErrorGuard guard;
    const passes::BoundProgram p = build(every_feature());
    const auto samplers = gl::program_samplers(p.id());
    std::map<GLint, std::string> by_unit;
    for (const auto& s : samplers) {
        GLint unit = -1;
        glGetUniformiv(p.id(), s.location, &unit);
        INFO(s.name << " on unit " << unit);
        CHECK(GLuint(unit) == interface_unit(passes::forward_interface().samplers, s.name));
        const auto [it, fresh] = by_unit.emplace(unit, s.name);
        CHECK_MESSAGE(fresh, "shares its unit with " << it->second);
    }
    // The variant does read all of these (else the check above would prove little).
    std::set<std::string> names;
    for (const auto& s : samplers)
        names.insert(s.name);
    for (const char* expected :
         {"u_base_color_map", "u_normal_map", "u_emissive_map", "u_shadow_maps", "u_shadow_cubes",
          "u_ibl_irradiance", "u_ibl_prefiltered", "u_ibl_brdf_lut", "u_ao", "u_sheen_lut",
          "u_sheen_prefiltered", "u_scene_color", "u_layer_specular_map",
          "u_layer_clearcoat_normal_map", "u_layer_sheen_roughness_map", "u_layer_thickness_map",
          "u_layer_iridescence_thickness_map", "u_layer_anisotropy_map"})
        CHECK_MESSAGE(names.count(expected) == 1, expected);
    CHECK(by_unit.at(GLint(kUnitBaseColor)) == "u_base_color_map");
    CHECK(by_unit.at(GLint(passes::kShadowMapUnit)) == "u_shadow_maps");
    CHECK(by_unit.at(GLint(kFirstLayerUnit + kLayerUnitCount - 1)) == "u_layer_anisotropy_map");

    CHECK(block_binding(p.id(), GL_UNIFORM_BLOCK, "FacetMaterial") == GLint(kMaterialUboBinding));
    CHECK(block_binding(p.id(), GL_UNIFORM_BLOCK, "LightBlock") ==
          GLint(passes::kLightBlockBinding));
    CHECK(block_binding(p.id(), GL_SHADER_STORAGE_BLOCK, "LightBuffer") ==
          GLint(passes::kLightBufferBinding));
    // scene.vert's per-draw uniforms were looked up at link.
    CHECK(p.view_proj() >= 0);
    CHECK(p.model() >= 0);
    CHECK(p.normal_matrix() >= 0);
    CHECK(p.model() == glGetUniformLocation(p.id(), "u_model"));
    CHECK(p.uniform("u_camera_pos") == glGetUniformLocation(p.id(), "u_camera_pos"));
    CHECK(p.uniform("u_no_such_uniform") == -1);
}

TEST_CASE("every name the forward pass binds is one its shaders read in some variant") {
    // A misspelt or stale name in forward_interface() would be skipped as "compiled out" for
    // ever; these two variants between them read every one.
    test::GlErrorGuard guard;
    std::set<std::string> active;
    for (const passes::ForwardVariant& v : {every_feature(), with_visibility()}) {
        const passes::BoundProgram p = build(v);
        for (const auto& s : gl::program_samplers(p.id()))
            active.insert(s.name);
        for (GLenum iface : {GLenum(GL_UNIFORM_BLOCK), GLenum(GL_SHADER_STORAGE_BLOCK)}) {
            GLint count = 0;
            glGetProgramInterfaceiv(p.id(), iface, GL_ACTIVE_RESOURCES, &count);
            for (GLint i = 0; i < count; ++i) {
                char name[64] = {};
                glGetProgramResourceName(p.id(), iface, GLuint(i), sizeof name, nullptr, name);
                active.insert(name);
            }
        }
    }
    const passes::ProgramInterface& f = passes::forward_interface();
    for (const auto* table : {&f.samplers, &f.uniform_blocks, &f.storage_blocks})
        for (const auto& e : *table)
            CHECK_MESSAGE(active.count(std::string(e.name)) == 1, std::string(e.name));
    CHECK(active.count("u_visibility") == 1);
}

TEST_CASE("a scene program refuses an active sampler or block its pass does not feed") {
    test::GlErrorGuard guard;
    const passes::ForwardVariant v = every_feature();
    const std::string label = passes::forward_program_desc(v).label;
    passes::ProgramInterface no_ao = passes::forward_interface();
    std::erase_if(no_ao.samplers, [](const passes::NamedUnit& e) { return e.name == "u_ao"; });
    CHECK_THROWS_WITH_AS(build(v, no_ao),
                         (label + ": sampler 'u_ao' is read by the shaders but the pass binds "
                                  "nothing to it")
                             .c_str(),
                         std::logic_error);
    passes::ProgramInterface no_lights = passes::forward_interface();
    no_lights.uniform_blocks.clear();
    no_lights.uniform_blocks.push_back({"FacetMaterial", kMaterialUboBinding});
    CHECK_THROWS_WITH_AS(build(v, no_lights),
                         (label + ": uniform block 'LightBlock' is read by the shaders but the "
                                  "pass binds nothing to it")
                             .c_str(),
                         std::logic_error);
    passes::ProgramInterface no_buffer = passes::forward_interface();
    no_buffer.storage_blocks.clear();
    CHECK_THROWS_WITH_AS(build(v, no_buffer),
                         (label + ": storage block 'LightBuffer' is read by the shaders but the "
                                  "pass binds nothing to it")
                             .c_str(),
                         std::logic_error);
    // A name the variant compiled out is skipped: the same interface binds the plainest variant.
    CHECK_NOTHROW(build(passes::ForwardVariant{}));
}
