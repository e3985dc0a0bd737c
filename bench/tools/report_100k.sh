#!/usr/bin/env bash
# The report of a 100,000-row study: the bundled tripod study with 6250 samples per grid point
# (16 x 6250 = 100,000 rows), run, reported, and the page opened 5 times in headless Chromium
# (bench/tools/report_open_time.mjs). Prints the run and report times and the page's open times.
# results/report.md records its numbers. Usage: bash bench/tools/report_100k.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build}"
out="${2:-$build/report-100k}"
mkdir -p "$out"
sed -e "s|^object = \"../objects/|object = \"$root/examples/objects/|" \
    -e 's|^samples_per_point = 500|samples_per_point = 6250|' \
    "$root/examples/studies/reference_tripod_study.toml" > "$out/tripod_100k.toml"
gwsweep="$build/cli/gwsweep"
echo "== $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores"
echo "== gwsweep run (100,000 rows)"
/usr/bin/time -f "%e s" "$gwsweep" run "$out/tripod_100k.toml" --out "$out/tripod_100k.parquet" --quiet
echo "== gwsweep report (default 10000 resamples)"
/usr/bin/time -f "%e s" "$gwsweep" report "$out/tripod_100k.parquet" --out "$out/tripod_100k.html" --quiet
ls -l "$out/tripod_100k.html" | awk '{print "page: " $5 " bytes"}'
echo "== open time"
node "$root/bench/tools/report_open_time.mjs" "$out/tripod_100k.html" --runs 5
