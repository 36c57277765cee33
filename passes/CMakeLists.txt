# facet_passes: one source file per pass type; passes/registry.cpp lists them (one line each).
file(GLOB FACET_PASS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(facet_passes STATIC ${FACET_PASS_SOURCES})
facet_target_defaults(facet_passes)
target_link_libraries(facet_passes PUBLIC facet_graph)
