cmake_minimum_required(VERSION 3.22)
# C is enabled because Debian's VTK 9 config (pulled in by PCL) references MPI::MPI_C.
project(ringcal VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "Lidar-camera extrinsic calibration workbench with a ring-and-hole target")

option(RINGCAL_BUILD_GUI "Build the Qt5/VTK workbench (ringcal-gui) and its tests" ON)
option(RINGCAL_BUILD_TESTS "Build the test suite" ON)
option(RINGCAL_BUILD_BENCHMARKS "Build the accuracy and speed benchmarks (bench/)" ON)
option(RINGCAL_BUILD_FUZZ "Build the libFuzzer targets (tests/fuzz; clang only: tests/fuzz/run.sh)" OFF)
option(RINGCAL_WERROR "Treat compiler warnings in ringcal's own code as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RingcalWarnings)

add_subdirectory(core)
add_subdirectory(app)
if(RINGCAL_BUILD_GUI)
  add_subdirectory(ui)
endif()

if(RINGCAL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(RingcalPackage)

if(RINGCAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RINGCAL_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
