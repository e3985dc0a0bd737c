#!/usr/bin/env bash
# Installs every Debian 12 package that gwsweep's build, tests and benchmarks need.
# Idempotent: skips apt entirely when everything is already present.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libembree-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev librandom123-dev libzstd-dev zlib1g-dev libsnappy-dev libtinyobjloader-dev
  libqhull-dev libglpk-dev
  libssl-dev  # SHA-256 of the inputs a result file records (io/sha256.hpp)
  openmpi-bin libopenmpi-dev  # `gwsweep run` under mpirun (-DGWSWEEP_MPI=ON, mpi/)
  # the Python module (python/) and its tests; pandas is optional (read_results(as_frame=True))
  pybind11-dev python3-dev python3-numpy python3-pytest
  # scripts/fuzz.sh: clang with libFuzzer and the sanitizer runtimes, clang's OpenMP, and
  # llvm-symbolizer for readable stacks
  clang-14 libclang-rt-14-dev libomp-14-dev llvm-14
  # scripts/test-slurm.sh: a single-node Slurm cluster (controller, node daemon, client commands)
  # and the munge authentication daemon it needs
  slurm-wlm munge
  chromium  # the browser tests of the HTML pages (tests/support/browser, docs/visualisation.md)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
