#pragma once
// Shader loading: GLSL files under shaders/ with `#include "common/brdf.glsl"` (resolved relative
// to the including file, then to the shader root), `#define`s injected after #version, and
// compile/link errors that name the real file and line (via #line with per-file source numbers).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/gl/objects.h"

namespace facet::gl {

struct ShaderError : std::runtime_error {
    using std::runtime_error::runtime_error;  // "shaders/pbr/forward.frag:42: error: ..."
};

// The shader root: $FACET_ROOT/shaders if set, else the source tree's shaders/ (compiled in).
std::filesystem::path shader_root();

struct ShaderStageSource {
    GLenum stage;  // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_GEOMETRY_SHADER, GL_COMPUTE_SHADER
    std::filesystem::path path;  // relative to shader_root()
};

struct ProgramDesc {
    std::string label;  // object label, e.g. "PBRForward/forward"
    std::vector<ShaderStageSource> stages;
    std::vector<std::string> defines;  // "NAME" or "NAME VALUE"
};

// The preprocessed source (includes expanded) and every file it read (for hot reload).
struct PreprocessedSource {
    std::string text;
    std::vector<std::filesystem::path> files;  // files[i] has #line source number i
};
PreprocessedSource preprocess_shader(const std::filesystem::path& path,
                                     const std::vector<std::string>& defines);

// Compiles and links; throws ShaderError naming file:line. `files_read` (if given) receives
// every file that went into the program.
Program build_program(const ProgramDesc& desc,
                      std::vector<std::filesystem::path>* files_read = nullptr);

}  // namespace facet::gl
