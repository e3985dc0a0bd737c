#!/usr/bin/env bash
# The README's second command (and what CI runs): install everything, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/install-node-deps.sh
# The MPI build (mpi/: `gwsweep run` under mpirun) is a superset of the default one: the same
# tests, plus the mpirun test.
bash scripts/build.sh -DGWSWEEP_MPI=ON
ctest --test-dir "${GWSWEEP_BUILD_DIR:-build}" -j "$(nproc)" --output-on-failure
# examples/slurm on a real one-node Slurm (munged, slurmctld, slurmd started and stopped by the
# script; needs root, about 40 s): docs/slurm.md.
GWSWEEP="${GWSWEEP_BUILD_DIR:-build}/cli/gwsweep" bash scripts/test-slurm.sh
# gwsweep as a CMake package: installed, then used by examples/cmake-consumer (docs/cmake-package.md).
bash scripts/test-install.sh "${GWSWEEP_BUILD_DIR:-build}"
# The kernels again without AVX2 (GWSWEEP_SIMD=sse2; the build above uses it where the machine
# runs it): their SSE2 code paths must pass the same tests. (No benchmarks in this build.)
sse2_dir="${GWSWEEP_SSE2_BUILD_DIR:-build-sse2}"
cmake -S . -B "$sse2_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGWSWEEP_SIMD=sse2 -DGWSWEEP_BUILD_BENCH=OFF
cmake --build "$sse2_dir" --target gwsweep_tests_kernels -j "$(nproc)"
ctest --test-dir "$sse2_dir" -L kernels -j "$(nproc)" --output-on-failure
# The whole suite again with AddressSanitizer + UBSan (build-asan/), then every input reader under
# libFuzzer for GWSWEEP_FUZZ_SECONDS each (build-fuzz/); docs/testing.md.
bash scripts/test-sanitizers.sh
bash scripts/fuzz.sh
