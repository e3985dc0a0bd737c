#!/usr/bin/env bash
# Installs the Node.js packages gwsweep uses, each folder pinned by its package-lock.json:
# - tests/support/duckdb_reader: DuckDB (@duckdb/node-api), an independent Parquet reader that
#   tests/ check our writer against;
# - web: three.js and Vega / Vega-Lite / vega-embed, which the build embeds into the program for
#   its HTML pages (viz/, docs/visualisation.md), and esbuild (a devDependency), with which the
#   build bundles the GWS panel and the parts of three.js it uses into one minified module;
# - tests/support/browser: puppeteer-core, which drives headless Chromium in the browser tests.
# Idempotent: does nothing for a folder whose node_modules already matches its lock file.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if ! command -v npm >/dev/null; then
  echo "install-node-deps: npm not found; installing Debian's nodejs and npm"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends nodejs npm
fi
# install DIR CHECK: npm writes node_modules/.package-lock.json on install; if it is newer than
# the lock file and CHECK (a node expression) runs, the installed tree is current.
install() {
  local dir="$root/$1" check="$2"
  local stamp="$dir/node_modules/.package-lock.json"
  if [ -f "$stamp" ] && [ "$stamp" -nt "$dir/package-lock.json" ] &&
     (cd "$dir" && node -e "$check" >/dev/null 2>&1); then
    echo "install-node-deps: up to date in $dir"
    return
  fi
  echo "install-node-deps: npm ci in $dir"
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
}
install tests/support/duckdb_reader "import('@duckdb/node-api')"
# (the files viz/CMakeLists.txt embeds; the packages export no package.json to resolve)
install web "for (const f of ['three/build/three.module.js', 'vega/build/vega.min.js',
  'vega-lite/build/vega-lite.min.js', 'vega-embed/build/vega-embed.min.js'])
  require('fs').accessSync('node_modules/' + f);
  require('child_process').execFileSync('node_modules/esbuild/bin/esbuild', ['--version'])"
install tests/support/browser "import('puppeteer-core')"
