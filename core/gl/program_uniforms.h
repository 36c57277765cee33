#pragma once
// A linked program's plain uniforms and its sampler and image units by the names its shaders
// declare, read once after link (program interface queries): passes set them by name, with no
// location or binding number mirrored between C++ and GLSL and no glGet* per frame.
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace facet::gl {

struct ActiveUniform {
    std::string name;  // "u_light_dir" for an array (GL's "u_light_dir[0]" without the index)
    int location = -1;
    unsigned type = 0;  // GL_FLOAT_VEC3, GL_SAMPLER_2D, GL_IMAGE_2D_ARRAY, …
};

// The program's active default-block uniforms (those the linker kept), in GL's order.
std::vector<ActiveUniform> program_uniforms(unsigned program);

// True for GLSL image types (image2D, image2DArray, iimage…, uimage…).
bool is_image_type(unsigned type);

// One sampler or image uniform and the unit the pass binds its texture (image) to.
struct UnitBinding {
    const char* name = "";  // "u_env"
    unsigned unit = 0;
};

class ProgramUniforms {
public:
    ProgramUniforms() = default;
    // Reads `program`'s active uniforms (call again after each link). `label` names the program
    // in errors ("Bloom/composite").
    ProgramUniforms(unsigned program, std::string label);

    unsigned program() const { return program_; }
    const std::string& label() const { return label_; }

    // The location of the active plain (not sampler or image) uniform `name`; an array's first
    // element. Throws std::logic_error for a name the shaders have no such uniform of: a
    // misspelt name is a bug in the pass, not a silently ignored glProgramUniform.
    int location(std::string_view name) const;
    // The same, or -1 (which glProgramUniform* ignores) where the linker removed the uniform: for
    // one that only some variants of the program read.
    int optional_location(std::string_view name) const;

    // Sets every sampler and image uniform to its unit (glProgramUniform1i), once after link.
    // Throws std::logic_error, before it sets any, for a name that is no active sampler or image
    // uniform and for an active one the list leaves out (the pass would sample unit 0).
    void bind_units(std::initializer_list<UnitBinding> units) const;

private:
    unsigned program_ = 0;
    std::string label_;
    std::vector<ActiveUniform> uniforms_;
};

}  // namespace facet::gl
