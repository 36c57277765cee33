#pragma once
// A linked program whose samplers and buffer blocks are bound by the names its shaders declare
// (program introspection, once after link), and whose uniform locations are looked up once: the
// scene passes' counterpart of FullscreenProgram, so no unit, binding point or uniform location
// is a number mirrored between C++ and GLSL. The units and binding points themselves stay C++
// constants (GpuScene's material units, LightBlock's, the IBL ones): the program is told them.
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/gl/objects.h"
#include "core/gl/shader.h"

namespace facet::passes {

struct NamedUnit {
    std::string_view name;  // the GLSL name: "u_base_color_map", "LightBlock"
    GLuint unit = 0;        // texture unit, or uniform / storage buffer binding point
};

// What a pass feeds its programs, by name. A name the program lacks is skipped on purpose: the
// variant compiled that feature out (a forward program without IBL has no u_ibl_irradiance).
// The other way round is a bug: an active sampler or block no entry names would read unit 0 /
// binding 0, so binding refuses it.
struct ProgramInterface {
    std::vector<NamedUnit> samplers;        // sampler uniform → texture unit
    std::vector<NamedUnit> uniform_blocks;  // uniform block → GL_UNIFORM_BUFFER binding
    std::vector<NamedUnit> storage_blocks;  // storage block → GL_SHADER_STORAGE_BUFFER binding

    ProgramInterface& operator+=(const ProgramInterface& other);
};

// Points every active sampler and block of `program` at the unit / binding `iface` names for it.
// Throws std::logic_error "<label>: sampler 'u_x' is read by the shaders but the pass binds
// nothing to it" (or "uniform block" / "storage block") before changing anything.
void bind_program_interface(GLuint program, const std::string& label,
                            const ProgramInterface& iface);

class BoundProgram {
public:
    BoundProgram() = default;
    // Binds `program` by `iface` (bind_program_interface) and reads its uniform locations.
    BoundProgram(gl::Program program, const std::string& label, const ProgramInterface& iface);

    GLuint id() const { return program_.id(); }
    explicit operator bool() const { return bool(program_); }

    // The location of the active (default-block) uniform `name`, -1 when the program has none
    // of that name: an optional feature compiled out of this variant, and glProgramUniform*
    // ignores location -1 by the GL spec. Linear search of the cached names: no GL call.
    GLint uniform(std::string_view name) const;

    // common/scene.vert's per-draw uniforms, looked up once so a draw costs no lookup.
    GLint view_proj() const { return view_proj_; }
    GLint model() const { return model_; }
    GLint normal_matrix() const { return normal_matrix_; }

private:
    gl::Program program_;
    std::vector<std::pair<std::string, GLint>> uniforms_;
    GLint view_proj_ = -1, model_ = -1, normal_matrix_ = -1;
};

// build_named_program, then bound by `iface` (both errors name `where`).
BoundProgram build_bound_program(const std::string& where, const gl::ProgramDesc& desc,
                                 const ProgramInterface& iface,
                                 std::vector<std::filesystem::path>& watched);

}  // namespace facet::passes
