# Benchmarks are separate targets, never timed tests.
file(GLOB _bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${_bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  facet_target_defaults(${name})
  target_link_libraries(${name} PRIVATE facet_app)
endforeach()
