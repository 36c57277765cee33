# facet_graph_compiler: pipeline JSON → compiled plan. Plain C++ (no GL), so its tests and
# fuzzer need no context.
file(GLOB FACET_GRAPH_COMPILER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(facet_graph_compiler STATIC ${FACET_GRAPH_COMPILER_SOURCES})
facet_target_defaults(facet_graph_compiler)
target_include_directories(facet_graph_compiler PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(facet_graph_compiler PUBLIC GLM_FORCE_SILENT_WARNINGS)
target_link_libraries(facet_graph_compiler PUBLIC glm::glm nlohmann_json::nlohmann_json)

# facet_graph: the executor that realizes and runs a plan on GL.
file(GLOB FACET_GRAPH_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/*.cpp)
add_library(facet_graph STATIC ${FACET_GRAPH_RUNTIME_SOURCES})
facet_target_defaults(facet_graph)
target_link_libraries(facet_graph PUBLIC facet_graph_compiler facet_core)
