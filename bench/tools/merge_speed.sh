#!/usr/bin/env bash
# The cost of `gwsweep merge` per GB against copying the same bytes with cat, in one run: makes
# SHARDS synthetic shard files of SAMPLES rows (bench/tools/make_merge_shards.cpp, 41 columns,
# ~330 bytes a row uncompressed), then times `cat SHARDS > FILE` and `gwsweep merge SHARDS --out
# FILE` (best of REPEATS each, files in TMPDIR, page cache as it is), and checks the merge reads
# back with the right number of rows.
#
#   bash bench/tools/merge_speed.sh [SAMPLES] [SHARDS] [ROW_GROUP_ROWS]   # default 3000000 8 16384
# GWSWEEP and MAKE_MERGE_SHARDS name the programs (default build/cli/gwsweep,
# build/bench/make_merge_shards). REPEATS (default 3).
set -euo pipefail
cd "$(dirname "$0")/../.."
gwsweep="$(realpath "${GWSWEEP:-build/cli/gwsweep}")"
make_shards="$(realpath "${MAKE_MERGE_SHARDS:-build/bench/make_merge_shards}")"
samples="${1:-3000000}"
shards="${2:-8}"
rows="${3:-16384}"
repeats="${REPEATS:-3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

"$make_shards" "$work/s" "$samples" "$shards" "$rows"
files=()
for k in $(seq "$shards"); do files+=("$work/s$k.parquet"); done
bytes=$(cat "${files[@]}" | wc -c)

best_of() {  # command...: the best wall time (s) of $repeats runs
  local best=""
  for _ in $(seq "$repeats"); do
    local start end
    start=$(date +%s.%N)
    "$@"
    end=$(date +%s.%N)
    best=$(python3 -c "t=$end-$start; b='$best'; print(t if b=='' else min(t, float(b)))")
  done
  echo "$best"
}
copy() { cat "${files[@]}" >"$work/copy.bin"; sync "$work/copy.bin"; }
merge() { "$gwsweep" merge "${files[@]}" --out "$work/merged.parquet" --quiet; }
t_copy=$(best_of copy)
t_merge=$(best_of merge)
rows_read=$("$gwsweep" summarize "$work/merged.parquet" --metrics value_0 --resamples 100 | head -1 |
  sed -E 's/.*: ([0-9]+) rows.*/\1/')
[ "$rows_read" = "$samples" ] || { echo "FAIL: merged file has $rows_read rows, not $samples" >&2; exit 1; }
gb=$(python3 -c "print($bytes/1e9)")
echo "$shards shards, $samples rows, $(python3 -c "print(f'{$bytes/1e6:.0f}')") MB; $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "| step | best of $repeats, s | s per GB | MB/s |"
echo "|---|---:|---:|---:|"
for pair in "cat SHARDS > FILE; sync:$t_copy" "gwsweep merge SHARDS --out FILE:$t_merge"; do
  label="${pair%:*}"; t="${pair##*:}"
  echo "| $label | $(printf %.3f "$t") | $(python3 -c "print(f'{$t/$gb:.2f}')") | $(python3 -c "print(f'{$bytes/1e6/$t:.0f}')") |"
done
echo "merge / cat: $(python3 -c "print(f'{$t_merge/$t_copy:.2f}')")"
