cmake_minimum_required(VERSION 3.25)
project(Facet VERSION 0.1.0 LANGUAGES C CXX)

# Facet: a JSON-driven render graph for physically based OpenGL 4.5 rendering.
# Dependencies point one way: core <- graph <- passes <- app.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FACET_WERROR "Treat warnings as errors" OFF)
option(FACET_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FACET_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(FACET_BUILD_TESTS "Build the doctest suites" ON)
option(FACET_UNITY "Unity-build the libraries core, graph, host, bench and app (faster from-scratch builds: CI)" OFF)
option(FACET_BUILD_BENCH "Build the bench/ executables (the sanitizer build leaves them out)" ON)

# ccache (when installed) makes rebuilds in a second tree or after a clean nearly free.
find_program(FACET_CCACHE_PROGRAM ccache)
if(FACET_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${FACET_CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${FACET_CCACHE_PROGRAM})
endif()

include(cmake/FacetWarnings.cmake)
include(cmake/FacetGlad.cmake)

find_package(glm REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(assimp REQUIRED)
# KHR_draco_mesh_compression (core/scene/gltf_draco.cpp); Debian's libassimp-dev depends on it already.
find_package(draco REQUIRED)
# EXT_meshopt_compression (core/scene/gltf_meshopt.cpp).
find_package(meshoptimizer REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tinyexr REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Where the running binary finds shaders/ and pipelines/ (overridable with FACET_ROOT).
set(FACET_SOURCE_ROOT "${CMAKE_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(graph)
add_subdirectory(passes)
add_subdirectory(app)
add_subdirectory(bench/lib)
if(FACET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FACET_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FACET_FUZZ)
  add_subdirectory(fuzz)
endif()
