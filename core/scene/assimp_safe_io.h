#pragma once
// Inputs that crash Debian's Assimp 5.2.5, made harmless before Assimp sees them (found by
// fuzz/fuzz_scene; regression tests in tests/stability/fuzz_regression_scene_test.cpp).
//
// The bug: Assimp's MTL reader writes through a null "current material" when a statement such
// as `map_Ps x` comes before the first `newmtl` (SEGV). It is reached from an .obj's `mtllib`,
// and from memory even without a .mtl: when the named library cannot be opened, Assimp falls
// back to "<the obj's name>.mtl", which for an in-memory import is the in-memory .obj itself.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace Assimp {
class IOSystem;
}

namespace facet::assimp_safe {

// In place: every statement line of an .mtl before its first `newmtl` becomes a comment (such
// statements belong to no material, so dropping them loses nothing). Line count is kept.
void comment_out_orphan_mtl_statements(std::vector<std::uint8_t>& mtl);

// In place: every `mtllib` line of an .obj becomes a comment. For an in-memory import only:
// there is no folder to find a library in, and the fallback would parse the .obj as an .mtl.
void comment_out_mtllib(std::vector<std::uint8_t>& obj);

// The leak: Assimp's OBJ importer allocates each output mesh and then throws "OBJ: vertex index
// out of range" from inside it on a face that names a vertex the file does not define, leaving
// the mesh allocated (fuzz_scene's leak-f3aafc3b…). Faces are checked first instead, with the
// same index rules (1-based; negative = relative to the vertices defined so far). Returns ""
// if every `f` line's vertex indices are in range, else "line L: ..." for the first that is not.
// Conservative: a line it cannot read is left to Assimp, so no file Assimp accepts is refused.
std::string obj_face_index_error(std::span<const std::uint8_t> obj);

// A file system for Assimp (the importer owns it): like the default one, but every .mtl is
// read whole and passed through comment_out_orphan_mtl_statements(), and the file named
// `replaced` (if not empty) reads as `replacement` (the glTF copy of gltf_assimp_input.h).
Assimp::IOSystem* new_io_system(const std::string& replaced = {},
                                std::vector<std::uint8_t> replacement = {});

}  // namespace facet::assimp_safe
