# One doctest binary per folder; each test case is its own ctest entry (doctest_discover_tests).
find_package(doctest REQUIRED)
include(doctest)

add_library(facet_test_support STATIC support/test_main.cpp support/gl_fixture.cpp)
facet_target_defaults(facet_test_support)
target_link_libraries(facet_test_support PUBLIC doctest::doctest facet_core)
target_compile_definitions(facet_test_support PUBLIC
  FACET_ASSETS_DIR="${CMAKE_SOURCE_DIR}/../shared/assets"
  FACET_TEST_BIN_DIR="${CMAKE_BINARY_DIR}/bin")

# facet_add_test_folder(folder libs...): tests/<folder>/*.cpp → test_<folder>
function(facet_add_test_folder folder)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT _srcs)
    return()
  endif()
  add_executable(test_${folder} ${_srcs})
  facet_target_defaults(test_${folder})
  target_link_libraries(test_${folder} PRIVATE facet_test_support ${ARGN})
  doctest_discover_tests(test_${folder} TEST_PREFIX "${folder}/"
                         PROPERTIES TIMEOUT 300 LABELS ${folder} SKIP_RETURN_CODE 77)
endfunction()

facet_add_test_folder(graph facet_graph_compiler)
facet_add_test_folder(core facet_core)
facet_add_test_folder(runtime facet_graph facet_passes)
facet_add_test_folder(passes facet_passes)
facet_add_test_folder(app facet_app)
facet_add_test_folder(stability facet_app)

# The fuzz tables of README.md and docs/hardening.md are generated from docs/fuzz-runs.csv.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs/fuzz_table_fresh
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/fuzz_table.py --check)
  set_tests_properties(docs/fuzz_table_fresh PROPERTIES LABELS app TIMEOUT 60)
endif()
