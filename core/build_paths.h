#pragma once
// Where the tree this binary was built from lives (shaders/, pipelines/ and docs/ are read from
// it at run time unless FACET_ROOT says otherwise). The path is compiled into one generated
// source file (<build>/generated/build_paths.cpp, core/CMakeLists.txt), not passed as a -D flag to
// every compile: a flag naming the source folder made every object file depend on where the
// checkout sits, so ccache could share nothing between two checkouts (a CI clone, a worktree).
namespace facet {
const char* build_source_root();
}  // namespace facet

#define FACET_SOURCE_ROOT (::facet::build_source_root())
