# One place for warning and sanitizer flags; every Facet target calls facet_target_defaults().
function(facet_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
  # FACET_UNITY: a from-scratch build (CI's clean clone) compiles the libraries' sources in
  # batches of 8 per translation unit, parsing the shared headers (nlohmann/json, glm, the STL)
  # once per batch. Passes and tests keep one TU per file: their file-local names (uniform
  # locations, kSize, test helpers) repeat by design. In a batch, GCC's -Wsubobject-linkage sees
  # a file's own Impl holding a type of its anonymous namespace as if it came from a header.
  if(FACET_UNITY AND target MATCHES "^facet_(core|graph_compiler|graph|host|bench|app)$")
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
    endif()
  endif()
  if(FACET_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(FACET_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's -Wmaybe-uninitialized misfires on instrumented code (libstdc++'s <regex> and
    # std::function); the normal build keeps the warning, and ASan/UBSan check for real.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# Sanitizers apply to everything built here (glad, libraries, tests, the app); Debian's libraries
# (Mesa, Assimp, GLFW, Embree) are not instrumented. scripts/test-sanitize.sh builds build-asan
# this way and runs the suite with the options and suppressions of scripts/sanitizers/.
# -fno-sanitize-recover: a UBSan report aborts the test instead of scrolling by.
set(_facet_sanitize_flags -fsanitize=address,undefined -fno-omit-frame-pointer
                          -fno-sanitize-recover=undefined)

if(FACET_SANITIZE AND FACET_FUZZ)
  message(FATAL_ERROR "FACET_FUZZ already builds with ASan + UBSan: leave FACET_SANITIZE off")
endif()

if(FACET_SANITIZE)
  add_compile_options(${_facet_sanitize_flags})
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer (clang only): every target gets coverage instrumentation (fuzzer-no-link) plus ASan
# and UBSan; fuzz/ links the fuzzer executables with -fsanitize=fuzzer (libFuzzer's main).
if(FACET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FACET_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link ${_facet_sanitize_flags} -g)
  add_link_options(-fsanitize=address,undefined)
endif()
