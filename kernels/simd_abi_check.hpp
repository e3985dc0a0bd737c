#pragma once
// Stops the compilation of a file whose instruction set or Eigen alignment differs from the one
// the kernels were built with (gwsweep/kernels_abi.hpp, written by CMake). Every kernels header
// that includes Eigen includes this one.
//
// Why: Eigen aligns a fixed-size member to EIGEN_MAX_STATIC_ALIGN_BYTES, 16 with SSE2 and 32 with
// AVX, so a struct such as a hull's workspace has another size and other offsets in a file
// compiled without -mavx2; and with EIGEN_MAX_ALIGN_BYTES above malloc's 16 Eigen allocates its
// heap blocks itself, so a block freed by a file of the other kind is freed wrongly. Both would
// link silently and corrupt memory at run time. Linking gwsweep::kernels (or any gwsweep target)
// brings the right flag; this check catches a project that uses the headers without it
// (docs/cmake-package.md).

#include <Eigen/Core>

#include "gwsweep/kernels_abi.hpp"

#if GWSWEEP_KERNELS_AVX2 && !defined(__AVX2__)
#error \
    "gwsweep's kernels were built with AVX2 but this file is compiled without it: link the gwsweep::kernels target (it adds -mavx2) or compile with -mavx2"
#endif
#if !GWSWEEP_KERNELS_AVX2 && defined(__AVX2__)
#error \
    "gwsweep's kernels were built without AVX2 (SSE2) but this file is compiled with it: compile without -mavx2/-march, or use a gwsweep built with GWSWEEP_SIMD=avx2"
#endif
#if EIGEN_MAX_ALIGN_BYTES != GWSWEEP_KERNELS_EIGEN_MAX_ALIGN_BYTES || \
    EIGEN_MAX_STATIC_ALIGN_BYTES != GWSWEEP_KERNELS_EIGEN_MAX_STATIC_ALIGN_BYTES
#error \
    "Eigen's alignment in this file (EIGEN_MAX_ALIGN_BYTES, EIGEN_MAX_STATIC_ALIGN_BYTES) differs from the one gwsweep's kernels were built with (gwsweep/kernels_abi.hpp): use the same instruction-set flags (e.g. no -mavx512f) and Eigen settings"
#endif
