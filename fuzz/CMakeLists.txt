# libFuzzer targets, one per input parser (-DFACET_FUZZ=ON with clang; scripts/fuzz.sh drives
# them). cmake/FacetWarnings.cmake instruments every Facet target with
# -fsanitize=fuzzer-no-link,address,undefined; only these executables link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FACET_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

# facet_fuzz_target(name sources... LIBS libs...)
function(facet_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  facet_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# JSON text → parse_pipeline → compile against the built-in pass declarations → plan exports.
# Linking facet_passes brings GL code along, but declaring pass types makes no GL call.
facet_fuzz_target(fuzz_pipeline SOURCES fuzz_pipeline.cpp LIBS facet_passes)

# glTF / GLB / OBJ bytes → import_scene_from_memory. Assimp is Debian's uninstrumented build:
# the fuzzer is guided by Facet's side (glTF JSON reader, conversion, textures), and ASan still
# catches wild accesses through its interceptors and SEGVs.
facet_fuzz_target(fuzz_scene SOURCES fuzz_scene.cpp LIBS facet_core)

# Texture / .hdr bytes → decode_image. stb_image is part of facet_core (the patched copy in
# third_party/stb, core/image/stb_image_impl.cpp), so it is instrumented like our own code.
facet_fuzz_target(fuzz_image SOURCES fuzz_image.cpp LIBS facet_core)
