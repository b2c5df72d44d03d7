cmake_minimum_required(VERSION 3.18)
project(pcdd VERSION 0.1.0 LANGUAGES CXX)

# pcdd: CFD-DEM for fine cohesive particles, coupling stock LIGGGHTS 3.8 and
# stock OpenFOAM v1912 (see doc/design.md). core/ needs no library;
# each adapter is built only where its package is found.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Warnings for our own code only (targets add pcdd_warnings privately).
add_library(pcdd_warnings INTERFACE)
target_compile_options(pcdd_warnings INTERFACE -Wall -Wextra)

option(PCDD_BUILD_TESTS "Build the GoogleTest/ctest suite" ON)
option(PCDD_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ON)

find_package(LIGGGHTS)
find_package(OpenFOAM)
find_package(MPI COMPONENTS C CXX)

option(PCDD_BUILD_LIGGGHTS_PLUGIN "Build the LIGGGHTS plugin and launcher" ${LIGGGHTS_FOUND})
option(PCDD_BUILD_OPENFOAM_SOLVER "Build the OpenFOAM gas solver" ${OpenFOAM_FOUND})

if(PCDD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(core)
add_subdirectory(coupling)
add_subdirectory(apps)

set(_pcdd_summary "")
macro(pcdd_report part state why)
  string(APPEND _pcdd_summary "  ${part}: ${state} ${why}\n")
endmacro()
pcdd_report("core" "built" "(no library needed)")
pcdd_report("coupling" "built" "(message framing, socket and in-process transports, handshake)")

if(PCDD_BUILD_LIGGGHTS_PLUGIN AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/liggghts-plugin/CMakeLists.txt)
  if(NOT LIGGGHTS_FOUND)
    message(FATAL_ERROR "PCDD_BUILD_LIGGGHTS_PLUGIN=ON but LIGGGHTS was not found (install liggghts libliggghts-dev)")
  endif()
  add_subdirectory(liggghts-plugin)
  pcdd_report("liggghts-plugin" "built" "(LIGGGHTS ${LIGGGHTS_VERSION})")
  # The in-process DEM (LIGGGHTS inside the CFD program), loaded by it at run time.
  add_subdirectory(in-process)
  pcdd_report("in-process" "built" "(libpcdd_in_process: LIGGGHTS inside pcddFoam, particleSource type inProcess)")
elseif(NOT LIGGGHTS_FOUND)
  pcdd_report("liggghts-plugin" "LEFT OUT" "(LIGGGHTS headers/library not found: apt-get install liggghts libliggghts-dev)")
else()
  pcdd_report("liggghts-plugin" "LEFT OUT" "(PCDD_BUILD_LIGGGHTS_PLUGIN=OFF)")
endif()

if(PCDD_BUILD_OPENFOAM_SOLVER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/openfoam-solver/CMakeLists.txt)
  if(NOT OpenFOAM_FOUND)
    message(FATAL_ERROR "PCDD_BUILD_OPENFOAM_SOLVER=ON but OpenFOAM was not found (run tools/setup.sh)")
  endif()
  set(PCDD_WITH_OPENFOAM ON)
  add_subdirectory(openfoam-solver)
  pcdd_report("openfoam-solver" "built" "(OpenFOAM ${OpenFOAM_VERSION})")
else()
  # Its particle sources that need no OpenFOAM (file, socket, in-process) still build and test.
  set(PCDD_WITH_OPENFOAM OFF)
  add_subdirectory(openfoam-solver)
  if(NOT OpenFOAM_FOUND)
    pcdd_report("openfoam-solver" "LEFT OUT" "(${OpenFOAM_NOT_FOUND_REASON}; its particle sources without OpenFOAM built)")
  else()
    pcdd_report("openfoam-solver" "LEFT OUT" "(PCDD_BUILD_OPENFOAM_SOLVER=OFF; its particle sources without OpenFOAM built)")
  endif()
endif()

if(PCDD_BUILD_TESTS)
  add_subdirectory(tests)
  pcdd_report("tests" "built" "(GoogleTest ${GTest_VERSION})")
else()
  pcdd_report("tests" "LEFT OUT" "(PCDD_BUILD_TESTS=OFF)")
endif()

if(PCDD_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
    pcdd_report("bench" "built" "(Google Benchmark)")
  else()
    pcdd_report("bench" "LEFT OUT" "(Google Benchmark not found: apt-get install libbenchmark-dev)")
  endif()
endif()

message(STATUS "pcdd configuration summary:\n${_pcdd_summary}")
