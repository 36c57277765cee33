# Benchmarks are separate targets, never timed tests; their code is the facet_bench library
# (bench/lib), each .cpp here is one executable.
file(GLOB _bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Benchmarks of plain-C++ parts link only what they measure (no window, no GL call): bench_compile
# takes the real pass declarations from facet_passes, which brings GL code along unused.
set(_compiler_only_benches bench_compile)
foreach(src ${_bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  facet_target_defaults(${name})
  if(name IN_LIST _compiler_only_benches)
    target_link_libraries(${name} PRIVATE facet_graph_compiler facet_passes)
  else()
    target_link_libraries(${name} PRIVATE facet_bench)
  endif()
endforeach()
