#!/usr/bin/env bash
# Checks gwsweep as a CMake package (docs/cmake-package.md) from a built Release folder
# (argument 1, default ${GWSWEEP_BUILD_DIR:-build}; scripts/test.sh runs it after the suite):
#  1. `cmake --install` into a fresh prefix: the config files, headers and program are there, and
#     the recorded source commit is this checkout's;
#  2. examples/cmake-consumer configured with find_package against that prefix, built and run
#     (its programs check Q_eps of a known grasp and the version);
#  3. a file compiled with another instruction set than the installed kernels is refused by
#     kernels/simd_abi_check.hpp, and the same file with the right one compiles;
#  4. the consumer with gwsweep through add_subdirectory: no tests, benchmarks or pictures come
#     with it (its gwsweep's `report` says it was built without them);
#  5. a copy of the source that is no git checkout (alone, or inside another repository), without
#     web/node_modules and with GWSWEEP_BUILD_VIZ=OFF, configures and reports the commit
#     "unknown" in gwsweep/version.hpp;
#  6. `cpack -G DEB`: the package lists the config file and the program, and the consumer builds
#     and runs against its unpacked contents.
# Work folders are under <build>/test-install/ (replaced on each run).
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$(pwd)
build_dir=$(realpath "${1:-${GWSWEEP_BUILD_DIR:-build}}")
work="$build_dir/test-install"
rm -rf "$work"
mkdir -p "$work"
jobs=$(nproc)

fail() {
  echo "test-install: FAILED: $*" >&2
  exit 1
}
step() { echo "== test-install: $*"; }

version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build_dir/CMakeCache.txt")
[ -n "$version" ] || fail "no CMAKE_PROJECT_VERSION in $build_dir/CMakeCache.txt"
libdir=$(sed -n 's/^CMAKE_INSTALL_LIBDIR:[A-Z]*=//p' "$build_dir/CMakeCache.txt")
# The consumer builds use the main build's compiler launcher (ccache), if it has one.
launcher=$(sed -n 's/^CMAKE_CXX_COMPILER_LAUNCHER:[A-Z]*=//p' "$build_dir/CMakeCache.txt")
consumer_args=(-G Ninja -DCMAKE_BUILD_TYPE=Release)
[ -z "$launcher" ] || consumer_args+=("-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher")

# Configures, builds and runs examples/cmake-consumer in $1 with the further cmake arguments.
build_and_run_consumer() {
  local dir=$1
  shift
  cmake -S examples/cmake-consumer -B "$dir" "${consumer_args[@]}" "$@" >"$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log"; fail "configuring the consumer in $dir"; }
  cmake --build "$dir" -j "$jobs" >"$dir.build.log" 2>&1 ||
    { cat "$dir.build.log"; fail "building the consumer in $dir"; }
  "$dir/tripod_q_eps" || fail "$dir/tripod_q_eps"
  "$dir/version_check" || fail "$dir/version_check"
}

step "1. install into $work/prefix"
prefix="$work/prefix"
cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log"
for f in "$libdir"/cmake/gwsweep/gwsweepConfig.cmake "$libdir"/cmake/gwsweep/gwsweepConfigVersion.cmake \
  "$libdir"/cmake/gwsweep/gwsweepTargets.cmake include/gwsweep/gwsweep/version.hpp \
  include/gwsweep/gwsweep/kernels_abi.hpp include/gwsweep/kernels/grasp_quality.hpp \
  include/gwsweep/kernels/hull/planes.hpp include/gwsweep/engine/evaluation/grasp_evaluation.hpp \
  "$libdir"/libgwsweep_kernels.a "$libdir"/libgwsweep_engine.a bin/gwsweep; do
  [ -e "$prefix/$f" ] || fail "$prefix/$f is not installed"
done
[ "$("$prefix/bin/gwsweep" --version)" = "gwsweep $version" ] || fail "installed gwsweep --version"
# The commit recorded at configure time: this checkout's HEAD, or an ancestor of it when commits
# were made since.
commit=$(sed -n 's/^#define GWSWEEP_SOURCE_COMMIT "\(.*\)"$/\1/p' "$prefix/include/gwsweep/gwsweep/version.hpp")
git merge-base --is-ancestor "${commit%-dirty}" HEAD 2>/dev/null ||
  fail "GWSWEEP_SOURCE_COMMIT '$commit' is not a commit of this checkout's history"

step "2. the consumer against the installed package"
build_and_run_consumer "$work/consumer" "-DCMAKE_PREFIX_PATH=$prefix"

step "3. a file with another instruction set than the installed kernels"
# Runs the probe with flags $1; expects it to compile (when $2 is empty) or to fail with message $2.
probe() {
  local flags=$1 expected=$2 dir
  dir="$work/probe-$(echo "$flags" | tr -c 'a-z0-9' '_')"
  cmake -S examples/cmake-consumer -B "$dir" "${consumer_args[@]}" "-DCMAKE_PREFIX_PATH=$prefix" \
    "-DGWSWEEP_CONSUMER_PROBE_FLAGS=$flags" >"$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log"; fail "configuring the probe ($flags)"; }
  if cmake --build "$dir" --target simd_mismatch_probe >"$dir.build.log" 2>&1; then
    [ -z "$expected" ] || fail "the probe compiled with '$flags' (expected: $expected)"
  else
    [ -n "$expected" ] || { cat "$dir.build.log"; fail "the probe did not compile with '$flags'"; }
    grep -qF "$expected" "$dir.build.log" ||
      { cat "$dir.build.log"; fail "the probe with '$flags' failed without '$expected'"; }
  fi
  echo "probe '$flags': ${expected:-compiles}"
}
if grep -q '^#define GWSWEEP_KERNELS_AVX2 1' "$prefix/include/gwsweep/gwsweep/kernels_abi.hpp"; then
  probe "-mavx2" ""
  probe "-mno-avx2" "gwsweep's kernels were built with AVX2 but this file is compiled without it"
  # AVX2 as installed, but AVX-512 raises Eigen's alignment to 64 bytes (Eigen wants -mfma with it).
  probe "-mavx2 -mfma -mavx512f" "Eigen's alignment in this file"
else
  probe "-mno-avx2" ""
  probe "-mavx2" "gwsweep's kernels were built without AVX2 (SSE2) but this file is compiled with it"
fi

step "4. the consumer with gwsweep through add_subdirectory"
build_and_run_consumer "$work/subdirectory" -DGWSWEEP_CONSUMER_MODE=subdirectory \
  "-DGWSWEEP_SOURCE_DIR=$source_dir"
# The consumer's CMakeLists.txt already stops on a test or benchmark target; the options too:
grep -q '^GWSWEEP_BUILD_TESTS:BOOL=OFF' "$work/subdirectory/CMakeCache.txt" || fail "tests on"
grep -q '^GWSWEEP_BUILD_BENCH:BOOL=OFF' "$work/subdirectory/CMakeCache.txt" || fail "bench on"
# ...and no pictures (they need Node's web/node_modules): plot and report say how to get them.
grep -q '^GWSWEEP_BUILD_VIZ:BOOL=OFF' "$work/subdirectory/CMakeCache.txt" || fail "viz on"
cmake --build "$work/subdirectory" --target gwsweep >"$work/subdirectory.gwsweep.log" 2>&1 ||
  { cat "$work/subdirectory.gwsweep.log"; fail "building gwsweep without viz"; }
status=0
"$work/subdirectory/gwsweep/cli/gwsweep" report results.parquet --out r.html 2>"$work/no-viz.txt" ||
  status=$?
[ "$status" = 2 ] && grep -qF "built without pictures (GWSWEEP_BUILD_VIZ=OFF)" "$work/no-viz.txt" ||
  { cat "$work/no-viz.txt"; fail "gwsweep report without viz: exit $status"; }
echo "without viz: $(cat "$work/no-viz.txt")"

step "5. the source commit of a copy that is no git checkout"
# Outside the build folder, which is inside gwsweep's own checkout.
copy_root=$(mktemp -d "${TMPDIR:-/tmp}/gwsweep-test-install.XXXXXX")
trap 'rm -rf "$copy_root"' EXIT
copy="$copy_root/gwsweep-src"
mkdir -p "$copy"
git ls-files -z --cached --others --exclude-standard | xargs -0 cp --parents -t "$copy"
# The copy has no web/node_modules (ignored by git), so it is configured without the pictures:
# that also checks that a build without Node's libraries configures.
! git -C "$copy" rev-parse 2>/dev/null || fail "$copy is inside a git checkout"
configure_copy() {
  rm -rf "$work/copy-build"
  cmake -S "$copy" -B "$work/copy-build" -G Ninja -DGWSWEEP_BUILD_TESTS=OFF \
    -DGWSWEEP_BUILD_BENCH=OFF -DGWSWEEP_BUILD_VIZ=OFF >"$work/copy-configure.log" 2>&1 ||
    { cat "$work/copy-configure.log"; fail "configuring the copy"; }
  grep -q '^#define GWSWEEP_SOURCE_COMMIT "unknown"$' "$work/copy-build/include/gwsweep/gwsweep/version.hpp" ||
    fail "the copy $1 does not report the commit as unknown"
  echo "copy $1: commit unknown"
}
configure_copy "alone"
git -C "$copy_root" init -q
git -C "$copy_root" -c user.name=t -c user.email=t@t commit -q --allow-empty -m outer
configure_copy "inside another repository"

step "6. the Debian package"
if command -v dpkg-deb >/dev/null; then
  (cd "$build_dir" && cpack -G DEB -B "$work/deb" >"$work/cpack.log" 2>&1) ||
    { cat "$work/cpack.log"; fail "cpack -G DEB"; }
  deb=$(ls "$work"/deb/gwsweep_*.deb)
  dpkg-deb -c "$deb" >"$work/deb-contents.txt"
  for f in "./usr/$libdir/cmake/gwsweep/gwsweepConfig.cmake" ./usr/bin/gwsweep \
    ./usr/include/gwsweep/kernels/simd_abi_check.hpp; do
    grep -q " $f\$" "$work/deb-contents.txt" || fail "$deb does not hold $f"
  done
  dpkg-deb -x "$deb" "$work/deb-root"
  build_and_run_consumer "$work/deb-consumer" "-DCMAKE_PREFIX_PATH=$work/deb-root/usr"
  echo "$deb: $(wc -l <"$work/deb-contents.txt") entries"
else
  echo "no dpkg-deb: the Debian package is not checked"
fi
echo "test-install: all checks passed"
