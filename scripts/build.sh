#!/usr/bin/env bash
# Installs the Debian packages and the Node.js packages gwsweep needs, then configures and builds
# it (Release) in ${GWSWEEP_BUILD_DIR:-build}. Extra arguments go to cmake's configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/install-node-deps.sh  # the web libraries the program embeds (web/, viz/)
build_dir="${GWSWEEP_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build_dir" -j "$(nproc)"
