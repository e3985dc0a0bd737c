#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (gcc, the
# compiler of the release build; docs/testing.md says why) in build-asan/, then ctest. Any report
# fails its test: undefined behaviour aborts (-fno-sanitize-recover), ASan and LeakSanitizer exit
# non-zero, in the test programs and in the gwsweep program the cli and jobs tests run.
#   GWSWEEP_ASAN_BUILD_DIR=...   default build-asan
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${GWSWEEP_ASAN_BUILD_DIR:-build-asan}"
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# -O1 -g1 without NDEBUG: assertions stay on, stacks keep file and line (-g1: line tables only),
# and the build takes about a quarter less than at -O2 -g (it is the longest step of CI). No
# benchmarks (timing only), no Python module (an instrumented extension needs the sanitizer
# runtime preloaded into python3, so the bindings are not run under the sanitizers).
cmake -S . -B "$dir" -G Ninja -DCMAKE_CXX_COMPILER=g++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DGWSWEEP_SANITIZE=address,undefined \
  -DGWSWEEP_BUILD_BENCH=OFF -DGWSWEEP_BUILD_PYTHON=OFF "${launcher[@]}" >/dev/null
cmake --build "$dir" -j "$(nproc)"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
ctest --test-dir "$dir" -j "$(nproc)" --output-on-failure
