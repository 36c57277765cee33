# facet_app: the host's commands as a library (so tests can call them), and the `facet` binary.
file(GLOB FACET_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER FACET_APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(facet_app STATIC ${FACET_APP_SOURCES})
facet_target_defaults(facet_app)
target_compile_definitions(facet_app PRIVATE FACET_VERSION="${PROJECT_VERSION}")
target_link_libraries(facet_app PUBLIC facet_passes PkgConfig::IMGUI)

add_executable(facet main.cpp)
facet_target_defaults(facet)
target_link_libraries(facet PRIVATE facet_app)
