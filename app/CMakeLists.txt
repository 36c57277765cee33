# Two libraries, so that dependencies point one way (facet_host <- facet_bench <- facet_app):
# facet_host: what every front end needs (scene loading, environment setup, pipeline load, the
#   render batch, the viewer's host and panel, command-option parsing);
# facet_app: the `facet` command line (the command table in cli.cpp and the cmd_*.cpp commands),
#   which links the bench library (bench/lib) for `facet bench`.
# The host must not link bench code: the test style/bench-layout checks that.
file(GLOB FACET_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER FACET_HOST_SOURCES EXCLUDE REGEX ".*/(main|cli|cmd_[a-z_]+)\\.cpp$")
add_library(facet_host STATIC ${FACET_HOST_SOURCES})
facet_target_defaults(facet_host)
target_link_libraries(facet_host PUBLIC facet_passes PkgConfig::IMGUI)

file(GLOB FACET_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_library(facet_app STATIC ${FACET_APP_SOURCES})
facet_target_defaults(facet_app)
target_compile_definitions(facet_app PRIVATE FACET_VERSION="${PROJECT_VERSION}")
target_link_libraries(facet_app PUBLIC facet_host facet_bench)

add_executable(facet main.cpp)
facet_target_defaults(facet)
target_link_libraries(facet PRIVATE facet_app)
