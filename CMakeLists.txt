# Canopy: painterly trees on a deterministic, pure-CPU, tile-based rasterizer.
cmake_minimum_required(VERSION 3.20)
# The one place the version is written: canopy/version.hpp (generated from
# cmake/version.hpp.in), `canopy --version`, CanopyConfigVersion.cmake and
# canopy.pc all take it from here.
project(canopy VERSION 0.1.0 LANGUAGES CXX)

# Built by itself, or inside another project (add_subdirectory or
# FetchContent)? PROJECT_IS_TOP_LEVEL needs CMake 3.21; this works on 3.20.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(CANOPY_TOP_LEVEL ON)
else()
  set(CANOPY_TOP_LEVEL OFF)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(CANOPY_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
endif()

# A parent project gets the libraries only: no tests, benchmarks, fuzzers,
# program or install rules unless it asks for them.
option(CANOPY_TESTS "Build the Catch2 test suite" ${CANOPY_TOP_LEVEL})
option(CANOPY_BENCH "Build the benchmarks in bench/" ${CANOPY_TOP_LEVEL})
option(CANOPY_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(CANOPY_SANITIZE "Build everything with ASan and UBSan" OFF)
option(CANOPY_CLI "Build the canopy program (cli/)" ${CANOPY_TOP_LEVEL})
option(CANOPY_INSTALL "Install rules: headers, libraries, CMake package, canopy.pc" ${CANOPY_TOP_LEVEL})
# Static libraries by default (one self-contained program, nothing to find at
# run time); ON, or BUILD_SHARED_LIBS=ON, builds shared ones.
option(CANOPY_SHARED "Build the libraries as shared libraries" ${BUILD_SHARED_LIBS})
if((CANOPY_TESTS OR CANOPY_FUZZ) AND NOT CANOPY_CLI)
  message(FATAL_ERROR "CANOPY_TESTS and CANOPY_FUZZ need CANOPY_CLI=ON (the golden runner and fuzz_render run cli/)")
endif()

include(GNUInstallDirs)
include(cmake/CanopyFlags.cmake)
include(cmake/CanopyDeps.cmake)

add_subdirectory(core)
add_subdirectory(raster)
add_subdirectory(plant)
add_subdirectory(npr)
add_subdirectory(io)
add_subdirectory(scene)
add_subdirectory(gallery)
if(CANOPY_CLI)
  add_subdirectory(cli)
endif()

# Canopy::canopy: every module, for `target_link_libraries(app PRIVATE Canopy::canopy)`
# here (add_subdirectory) and after find_package(Canopy CONFIG).
add_library(canopy_all INTERFACE)
target_link_libraries(canopy_all INTERFACE canopy_gallery canopy_scene canopy_io canopy_npr canopy_plant canopy_raster canopy_core)
set_target_properties(canopy_all PROPERTIES EXPORT_NAME canopy)
add_library(Canopy::canopy ALIAS canopy_all)

if(CANOPY_INSTALL)
  include(cmake/CanopyInstall.cmake)
endif()

if(CANOPY_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CANOPY_BENCH)
  add_subdirectory(bench)
endif()
if(CANOPY_FUZZ)
  add_subdirectory(fuzz)
endif()
