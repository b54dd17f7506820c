# CoArt Studio — co-articulation region analysis for control of 2D characters.
cmake_minimum_required(VERSION 3.25)
project(CoArtStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COART_WERROR "Treat warnings in project code as errors (CI)" OFF)
option(COART_BUILD_TESTS "Build the QtTest executables" ON)
option(COART_BUILD_BENCH "Build coart-bench (Google Benchmark)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Every executable lands in build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
# The media plugin's folder under the prefix, the build tree's too (core/io/MediaPlugin.h): a private library
# folder, multiarch on Debian (lib/x86_64-linux-gnu/coart-studio) — not under lib/ itself, where CPack would add
# ldconfig calls to the package's scripts for a plugin no one links.
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(COART_PLUGIN_DIR "lib/${CMAKE_LIBRARY_ARCHITECTURE}/coart-studio")
else()
  set(COART_PLUGIN_DIR "lib/coart-studio")
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(CoartDependencies)
include(CoartWarnings)
include(CoartSanitizers)
include(CoartVersion)

enable_testing()

add_subdirectory(core)
add_subdirectory(db)
add_subdirectory(ui)
add_subdirectory(app)
# The readers of untrusted input as fuzz targets (COART_FUZZ) and for the regression test of what they found.
add_subdirectory(fuzz)
# Install rules and the build tree's data folder (core/io/DataPaths.h).
include(CoartInstall)
include(CoartDesktop)
include(CoartPackage)
if(COART_BUILD_TESTS)
  add_subdirectory(tests)
endif()
