# facet_core: GL context and objects, images, scene. Knows nothing of graphs or passes.
file(GLOB_RECURSE FACET_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(facet_core STATIC ${FACET_CORE_SOURCES})
facet_target_defaults(facet_core)
target_include_directories(facet_core PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(facet_core PUBLIC FACET_SOURCE_ROOT="${FACET_SOURCE_ROOT}"
                                             GLM_FORCE_SILENT_WARNINGS)
target_link_libraries(facet_core PUBLIC facet_glad glm::glm glfw assimp::assimp
                      PkgConfig::STB tinyexr::tinyexr embree Threads::Threads)
