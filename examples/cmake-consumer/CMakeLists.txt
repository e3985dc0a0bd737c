# A project that uses gwsweep as a library (docs/cmake-package.md); scripts/test-install.sh builds
# and runs it against an installed gwsweep in CI.
#   package mode (default):  cmake -S . -B build -DCMAKE_PREFIX_PATH=<gwsweep's install prefix>
#   subdirectory mode:       cmake -S . -B build -DGWSWEEP_CONSUMER_MODE=subdirectory
#                                  -DGWSWEEP_SOURCE_DIR=<gwsweep's source folder>
cmake_minimum_required(VERSION 3.25)
project(gwsweep_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(GWSWEEP_CONSUMER_MODE package CACHE STRING "How to get gwsweep: package or subdirectory")
if(GWSWEEP_CONSUMER_MODE STREQUAL "package")
  find_package(gwsweep 0.1 CONFIG REQUIRED)
  set(expected_version ${gwsweep_VERSION})
elseif(GWSWEEP_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory(${GWSWEEP_SOURCE_DIR} gwsweep EXCLUDE_FROM_ALL)
  get_directory_property(expected_version DIRECTORY ${GWSWEEP_SOURCE_DIR} DEFINITION gwsweep_VERSION)
  # gwsweep included by another project builds no tests and no benchmarks.
  if(TARGET gwsweep_test_support OR TARGET gwsweep_oracles OR TARGET gwsweep_bench_support)
    message(FATAL_ERROR "gwsweep added its tests or benchmarks to a project that includes it")
  endif()
else()
  message(FATAL_ERROR "GWSWEEP_CONSUMER_MODE must be package or subdirectory")
endif()

# Evaluates a hand-built tripod through the engine and checks Q_eps and Q_w.
add_executable(tripod_q_eps main.cpp)
target_link_libraries(tripod_q_eps PRIVATE gwsweep::engine)

# Links the Parquet writer (zstd, zlib, snappy come with it) and checks that the version compiled
# into the library is the version of the headers and of the package CMake found.
add_executable(version_check version_check.cpp)
target_link_libraries(version_check PRIVATE gwsweep::parquet gwsweep::build_info)
target_compile_definitions(version_check PRIVATE EXPECTED_VERSION="${expected_version}")

# Only for scripts/test-install.sh: a file that includes the kernels' headers with the include
# path alone (not linking gwsweep::kernels, so without its instruction-set flag) and with
# GWSWEEP_CONSUMER_PROBE_FLAGS instead. It must fail to compile when those flags give another
# instruction set or Eigen alignment than the installed kernels have.
set(GWSWEEP_CONSUMER_PROBE_FLAGS "" CACHE STRING "Compiler flags of simd_mismatch_probe")
if(GWSWEEP_CONSUMER_PROBE_FLAGS)
  add_library(simd_mismatch_probe OBJECT EXCLUDE_FROM_ALL simd_mismatch_probe.cpp)
  target_include_directories(simd_mismatch_probe PRIVATE
    $<TARGET_PROPERTY:gwsweep::kernels,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(simd_mismatch_probe PRIVATE Eigen3::Eigen)
  separate_arguments(probe_flags UNIX_COMMAND "${GWSWEEP_CONSUMER_PROBE_FLAGS}")
  target_compile_options(simd_mismatch_probe PRIVATE ${probe_flags})
endif()
