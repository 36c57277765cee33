# facet_bench: the benchmark code (`facet bench`, the bench/ executables and the stability tests
# use it). It builds on the host library and nothing in the host depends on it. Always built:
# the `facet` binary's bench command needs it even where FACET_BUILD_BENCH leaves the
# executables out.
file(GLOB FACET_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(facet_bench STATIC ${FACET_BENCH_SOURCES})
facet_target_defaults(facet_bench)
target_link_libraries(facet_bench PUBLIC facet_host)
