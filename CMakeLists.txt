cmake_minimum_required(VERSION 3.25)
project(gwsweep VERSION 0.1.0 DESCRIPTION "Monte Carlo sensitivity studies of grasp quality" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tests and benchmarks are built when gwsweep is the project being built, not when another
# project includes it with add_subdirectory or FetchContent (docs/cmake-package.md).
option(GWSWEEP_BUILD_TESTS "Build the test suite (needs GTest, Qhull, GLPK)" ${PROJECT_IS_TOP_LEVEL})
option(GWSWEEP_BUILD_BENCH "Build the benchmarks (needs Google Benchmark, Qhull, GLPK)"
  ${PROJECT_IS_TOP_LEVEL})
option(GWSWEEP_INSTALL "Add the install rules and the CMake package" ${PROJECT_IS_TOP_LEVEL})
option(GWSWEEP_WERROR "Treat warnings as errors" OFF)
option(GWSWEEP_MPI "Let `gwsweep run` split a study over mpirun's ranks (OpenMPI: libopenmpi-dev)" OFF)
option(GWSWEEP_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only; scripts/fuzz.sh)" OFF)
# viz/ embeds pinned JavaScript libraries from web/node_modules (scripts/install-node-deps.sh), so
# a project that includes gwsweep does not need Node unless it asks for the pictures.
option(GWSWEEP_BUILD_VIZ "Build the pictures (gwsweep plot, gwsweep report; needs web/node_modules)"
  ${PROJECT_IS_TOP_LEVEL})
option(GWSWEEP_BUILD_PYTHON "Build the Python module (python/; needs pybind11-dev, python3-dev, python3-numpy)" ${PROJECT_IS_TOP_LEVEL})
set(GWSWEEP_SANITIZE "" CACHE STRING
  "Sanitizers for every target, e.g. address,undefined (scripts/test-sanitizers.sh); empty: none")

# Reproducible floating point: no fused multiply-add contraction, so results do not depend on
# which instruction set the compiler happens to target.
add_compile_options(-ffp-contract=off -Wall -Wextra)

# The kernels' passes over points and facets have AVX2 variants (four doubles per instruction,
# the same operations lane by lane as the SSE2 ones, so results are bit-identical). "auto" uses
# AVX2 when the machine that configures the build runs it; the binaries then need an AVX2 CPU.
# "sse2" builds for any x86-64 (and is what other architectures get). The flag is project-wide:
# Eigen's fixed-size types must be laid out alike in every translation unit; for the same reason
# it is a usage requirement of gwsweep_kernels for other projects (kernels/CMakeLists.txt).
set(GWSWEEP_SIMD "auto" CACHE STRING "Kernel instruction set: auto, avx2 or sse2")
set_property(CACHE GWSWEEP_SIMD PROPERTY STRINGS auto avx2 sse2)
set(gwsweep_use_avx2 OFF)
if(GWSWEEP_SIMD STREQUAL "avx2")
  set(gwsweep_use_avx2 ON)
elseif(GWSWEEP_SIMD STREQUAL "auto" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -mavx2)
  check_cxx_source_runs("
    #include <immintrin.h>
    int main() {
      if (!__builtin_cpu_supports(\"avx2\")) return 1;
      volatile double x = 2.0;
      __m256d v = _mm256_mul_pd(_mm256_set1_pd(x), _mm256_set1_pd(x));
      return _mm256_cvtsd_f64(v) == 4.0 ? 0 : 1;
    }" GWSWEEP_HOST_RUNS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
  set(gwsweep_use_avx2 ${GWSWEEP_HOST_RUNS_AVX2})
elseif(NOT GWSWEEP_SIMD STREQUAL "sse2" AND NOT GWSWEEP_SIMD STREQUAL "auto")
  message(FATAL_ERROR "GWSWEEP_SIMD must be auto, avx2 or sse2 (got '${GWSWEEP_SIMD}')")
endif()
if(gwsweep_use_avx2)
  add_compile_options(-mavx2)
  message(STATUS "gwsweep: kernels built with AVX2")
else()
  message(STATUS "gwsweep: kernels built with SSE2 only")
endif()
if(GWSWEEP_WERROR)
  add_compile_options(-Werror)
endif()
# Sanitizer and fuzzing builds instrument every module, so that a bad read deep in a parser is
# caught where it happens. Undefined behaviour stops the program (no recovery): a report must fail
# the test or the fuzzer, not scroll past.
if(GWSWEEP_SANITIZE)
  add_compile_options(-fsanitize=${GWSWEEP_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${GWSWEEP_SANITIZE})
endif()
if(GWSWEEP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GWSWEEP_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer; fuzz/ adds its main
endif()

# Each module (a top-level folder) exposes only its own headers: its target's include directory
# is a folder in the build tree holding one link, <module> -> the module's source folder, so
# `#include "parquet/parquet_writer.hpp"` compiles only in targets that link gwsweep_parquet, and
# an include against the layering (kernels/ including engine/, say) fails the build. Installed,
# every module's headers sit side by side under include/gwsweep/ (cmake/gwsweep_package.cmake).
include(GNUInstallDirs)
set(GWSWEEP_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/gwsweep)
function(gwsweep_expose_headers target module)
  set(dir ${PROJECT_BINARY_DIR}/include/${module})
  file(MAKE_DIRECTORY ${dir})
  if(NOT EXISTS ${dir}/${module})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${module} ${dir}/${module} SYMBOLIC)
  endif()
  get_target_property(type ${target} TYPE)
  set(dirs $<BUILD_INTERFACE:${dir}> $<INSTALL_INTERFACE:${GWSWEEP_INSTALL_INCLUDEDIR}>)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE ${dirs})
  elseif(type STREQUAL "EXECUTABLE")
    target_include_directories(${target} PRIVATE ${dirs})
  else()
    target_include_directories(${target} PUBLIC ${dirs})
  endif()
endfunction()

# The Python module is a shared library that links the static modules, so their code must be
# position-independent.
if(GWSWEEP_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(CLI11 REQUIRED)
# gwsweep_build_info: gwsweep/version.hpp and gwsweep/kernels_abi.hpp, written at configure time.
include(${PROJECT_SOURCE_DIR}/cmake/gwsweep_build_info.cmake)

# The layers, bottom up (docs/architecture.md): each links only what is listed before it.
add_subdirectory(io)        # durable output files
add_subdirectory(parallel)  # what the OpenMP loops share (errors out of parallel regions)
add_subdirectory(kernels)   # hulls and metrics: no I/O
add_subdirectory(engine)    # objects, markers, grasp evaluation, input formats
add_subdirectory(table)     # in-memory column tables and their schema
add_subdirectory(parquet)   # the Parquet file format
add_subdirectory(stats)     # bootstrap and summaries
add_subdirectory(jobs)      # studies and the parallel runner
if(GWSWEEP_BUILD_VIZ)
  add_subdirectory(viz)     # pictures: self-contained HTML pages (web/) and SVG
elseif(GWSWEEP_BUILD_TESTS)
  message(FATAL_ERROR "GWSWEEP_BUILD_TESTS needs GWSWEEP_BUILD_VIZ: the suite tests the pictures too")
endif()
if(GWSWEEP_MPI)
  add_subdirectory(mpi)     # `gwsweep run` under mpirun: a shard per rank, merged by rank 0
endif()
add_subdirectory(cli)       # the gwsweep program
if(GWSWEEP_BUILD_PYTHON)
  add_subdirectory(python)  # the gwsweep Python module (docs/python.md)
endif()

if(GWSWEEP_BUILD_TESTS OR GWSWEEP_BUILD_BENCH)
  find_package(Qhull REQUIRED)
  find_library(GLPK_LIBRARY glpk REQUIRED)
  find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
  add_subdirectory(testing)
endif()
if(GWSWEEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(GWSWEEP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(GWSWEEP_FUZZ)
  add_subdirectory(fuzz)
endif()
# The gwsweep::<module> names, the install rules and the package (docs/cmake-package.md).
include(${PROJECT_SOURCE_DIR}/cmake/gwsweep_package.cmake)
