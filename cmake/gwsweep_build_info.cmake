# gwsweep_build_info: an interface target holding two headers that CMake writes at configure
# time, installed with the others (docs/cmake-package.md):
#   gwsweep/version.hpp      GWSWEEP_VERSION_MAJOR/MINOR/PATCH, GWSWEEP_VERSION, GWSWEEP_SOURCE_COMMIT
#   gwsweep/kernels_abi.hpp  the instruction set and Eigen alignment the kernels were built with
# They live in build/include/gwsweep/gwsweep/, so that `#include "gwsweep/version.hpp"` works
# alike in the build tree and under an installed include/gwsweep/.

# The commit checked out at configure time (with "-dirty" when tracked files differ from it), or
# "unknown". Only when the source folder is the top
# of its own git checkout: a gwsweep tarball unpacked inside another project's repository must
# not report that project's commit.
function(gwsweep_source_commit out)
  set(commit unknown)
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --show-toplevel HEAD
      OUTPUT_VARIABLE lines RESULT_VARIABLE rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(rc EQUAL 0)
      string(REPLACE "\n" ";" lines "${lines}")
      list(GET lines 0 toplevel)
      list(GET lines 1 head)
      file(REAL_PATH ${toplevel} toplevel)
      file(REAL_PATH ${PROJECT_SOURCE_DIR} source_dir)
      if(toplevel STREQUAL source_dir AND head MATCHES "^[0-9a-f]+$")
        set(commit ${head})
        # "-dirty" when tracked files differ from that commit: the build is not exactly it.
        execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} status --porcelain
          --untracked-files=no OUTPUT_VARIABLE changes RESULT_VARIABLE rc ERROR_QUIET)
        if(NOT rc EQUAL 0 OR changes)
          string(APPEND commit "-dirty")
        endif()
      endif()
    endif()
  endif()
  set(${out} ${commit} PARENT_SCOPE)
endfunction()

# What the compiler does with the kernels' flags: whether __AVX2__ is defined and Eigen's two
# alignments (which decide the layout of every struct with a fixed-size Eigen member, and whether
# Eigen's heap blocks come from malloc or its own aligned allocator). Asked of the compiler rather
# than assumed from GWSWEEP_SIMD, so that flags in CMAKE_CXX_FLAGS (-march=native, AVX-512) are
# recorded as they are. The probe is compiled, not run (it works when cross-compiling): its object
# file holds the three numbers as text, which file(STRINGS) reads back.
function(gwsweep_kernels_abi simd_flags out_avx2 out_align out_static_align)
  get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" config)
  set(key "${CMAKE_CXX_COMPILER};${CMAKE_CXX_FLAGS};${CMAKE_CXX_FLAGS_${config}};${simd_flags};${eigen_include}")
  if(NOT GWSWEEP_KERNELS_ABI_KEY STREQUAL key)
    set(dir ${PROJECT_BINARY_DIR}/CMakeFiles/gwsweep_kernels_abi)
    file(WRITE ${dir}/probe.cpp [=[
#include <Eigen/Core>
#if defined(__AVX2__)
#define GWSWEEP_PROBE_AVX2 1
#else
#define GWSWEEP_PROBE_AVX2 0
#endif
#define GWSWEEP_PROBE_DIGITS(n) \
  char('0' + ((n) / 100) % 10), char('0' + ((n) / 10) % 10), char('0' + (n) % 10)
extern const char gwsweep_kernels_abi_probe[] = {
    'G', 'W', 'S', 'W', 'E', 'E', 'P', '_', 'A', 'B', 'I', '[', char('0' + GWSWEEP_PROBE_AVX2), ',',
    GWSWEEP_PROBE_DIGITS(EIGEN_MAX_ALIGN_BYTES), ',',
    GWSWEEP_PROBE_DIGITS(EIGEN_MAX_STATIC_ALIGN_BYTES), ']', '\0'};
]=])
    set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
    set(CMAKE_TRY_COMPILE_CONFIGURATION ${CMAKE_BUILD_TYPE})
    try_compile(compiled ${dir}/build SOURCES ${dir}/probe.cpp
      COMPILE_DEFINITIONS ${simd_flags}
      CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${eigen_include}"
      COPY_FILE ${dir}/probe.a OUTPUT_VARIABLE log NO_CACHE)
    if(NOT compiled)
      message(FATAL_ERROR "gwsweep: the kernels' instruction-set probe did not compile:\n${log}")
    endif()
    file(STRINGS ${dir}/probe.a found REGEX "GWSWEEP_ABI\\[[01],[0-9][0-9][0-9],[0-9][0-9][0-9]\\]")
    if(NOT found MATCHES "GWSWEEP_ABI\\[([01]),([0-9]+),([0-9]+)\\]")
      message(FATAL_ERROR "gwsweep: no instruction-set record in ${dir}/probe.a")
    endif()
    math(EXPR align "${CMAKE_MATCH_2}")  # "032" -> 32
    math(EXPR static_align "${CMAKE_MATCH_3}")
    set(GWSWEEP_KERNELS_ABI "${CMAKE_MATCH_1};${align};${static_align}" CACHE INTERNAL
      "AVX2, EIGEN_MAX_ALIGN_BYTES, EIGEN_MAX_STATIC_ALIGN_BYTES of the kernels")
    set(GWSWEEP_KERNELS_ABI_KEY "${key}" CACHE INTERNAL "what GWSWEEP_KERNELS_ABI was probed for")
  endif()
  list(GET GWSWEEP_KERNELS_ABI 0 avx2)
  list(GET GWSWEEP_KERNELS_ABI 1 align)
  list(GET GWSWEEP_KERNELS_ABI 2 static_align)
  set(${out_avx2} ${avx2} PARENT_SCOPE)
  set(${out_align} ${align} PARENT_SCOPE)
  set(${out_static_align} ${static_align} PARENT_SCOPE)
endfunction()

gwsweep_source_commit(gwsweep_source_commit)
set(gwsweep_simd_flags "")
if(gwsweep_use_avx2)
  set(gwsweep_simd_flags -mavx2)
endif()
gwsweep_kernels_abi("${gwsweep_simd_flags}" gwsweep_abi_avx2 gwsweep_abi_align
  gwsweep_abi_static_align)
message(STATUS "gwsweep: version ${PROJECT_VERSION}, commit ${gwsweep_source_commit}; kernels: "
  "AVX2 ${gwsweep_abi_avx2}, Eigen alignment ${gwsweep_abi_align}/${gwsweep_abi_static_align}")

set(gwsweep_generated_include ${PROJECT_BINARY_DIR}/include/gwsweep)
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in
  ${gwsweep_generated_include}/gwsweep/version.hpp @ONLY)
configure_file(${CMAKE_CURRENT_LIST_DIR}/kernels_abi.hpp.in
  ${gwsweep_generated_include}/gwsweep/kernels_abi.hpp @ONLY)
add_library(gwsweep_build_info INTERFACE)
target_include_directories(gwsweep_build_info INTERFACE
  $<BUILD_INTERFACE:${gwsweep_generated_include}> $<INSTALL_INTERFACE:${GWSWEEP_INSTALL_INCLUDEDIR}>)
