#!/usr/bin/env bash
# Installs the Node.js packages the tests use: DuckDB (@duckdb/node-api), an independent Parquet
# reader that tests/ check our writer against. Versions are pinned by package-lock.json.
# Idempotent: does nothing when node_modules already matches the lock file.
set -euo pipefail
dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/support/duckdb_reader"
stamp="$dir/node_modules/.package-lock.json"
if ! command -v npm >/dev/null; then
  echo "install-node-deps: npm not found; installing Debian's nodejs and npm"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends nodejs npm
fi
# npm writes node_modules/.package-lock.json on install; if it is newer than the lock file and the
# native binding loads, the installed tree is current.
if [ -f "$stamp" ] && [ "$stamp" -nt "$dir/package-lock.json" ] &&
   (cd "$dir" && node -e "import('@duckdb/node-api')" >/dev/null 2>&1); then
  echo "install-node-deps: up to date in $dir"
  exit 0
fi
echo "install-node-deps: npm ci in $dir"
(cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
