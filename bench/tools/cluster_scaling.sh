#!/usr/bin/env bash
# Samples per second of one study run four ways on this machine: one process with 1 and with 2
# OpenMP threads, and mpirun with 1 rank x 2 threads and 2 ranks x 1 thread (an MPI build), each
# checked to give the single run's file byte for byte; then the merge's speed (MB/s of row groups
# copied) on the shards of the study. Best of REPEATS (default 3) per configuration.
#
#   bash bench/tools/cluster_scaling.sh [STUDY.toml] [REPEATS]
# with GWSWEEP=build/cli/gwsweep (built with -DGWSWEEP_MPI=ON). Prints a Markdown table.
set -euo pipefail
cd "$(dirname "$0")/../.."
gwsweep="$(realpath "${GWSWEEP:-build/cli/gwsweep}")"
study="$(realpath "${1:-examples/studies/reference_trials_study.toml}")"
repeats="${2:-3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mpirun_args=(--oversubscribe --bind-to none)
[ "$(id -u)" -ne 0 ] || mpirun_args+=(--allow-run-as-root)

best_of() {  # command...: the best wall time in seconds over $repeats runs
  local best=""
  for _ in $(seq "$repeats"); do
    local start end
    start=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    end=$(date +%s.%N)
    best=$(python3 -c "t=$end-$start; b='$best'; print(t if b=='' else min(t, float(b)))")
  done
  echo "$best"
}

"$gwsweep" run "$study" --out "$work/reference.parquet" --quiet --threads 2
# The row count, from summarize's first line ("FILE: N rows, ...").
samples=$("$gwsweep" summarize "$work/reference.parquet" --resamples 100 | head -1 |
  sed -E 's/.*: ([0-9]+) rows.*/\1/')
echo "study: $study ($samples samples), $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo
echo "| configuration | wall s (best of $repeats) | samples/s | vs 1 thread |"
echo "|---|---:|---:|---:|"
base=""
row() {  # label seconds out
  cmp -s "$work/reference.parquet" "$3" || { echo "FAIL: $1 differs from the single run" >&2; exit 1; }
  local rate
  rate=$(python3 -c "print(round($samples/$2))")
  [ -n "$base" ] || base=$2
  echo "| $1 | $(printf %.2f "$2") | $rate | $(python3 -c "print(f'{$base/$2:.2f}x')") |"
}
t=$(best_of "$gwsweep" run "$study" --out "$work/t1.parquet" --quiet --threads 1)
row "1 process x 1 thread" "$t" "$work/t1.parquet"
t=$(best_of "$gwsweep" run "$study" --out "$work/t2.parquet" --quiet --threads 2)
row "1 process x 2 threads" "$t" "$work/t2.parquet"
t=$(best_of mpirun "${mpirun_args[@]}" -np 1 "$gwsweep" run "$study" --out "$work/m1.parquet" --quiet --threads 2)
row "mpirun: 1 rank x 2 threads" "$t" "$work/m1.parquet"
t=$(best_of mpirun "${mpirun_args[@]}" -np 2 "$gwsweep" run "$study" --out "$work/m2.parquet" --quiet --threads 1)
row "mpirun: 2 ranks x 1 thread" "$t" "$work/m2.parquet"

# The merge alone: 8 shards of the study, merged REPEATS times (page cache warm).
shards=()
for k in $(seq 8); do
  "$gwsweep" run "$study" --shard "$k/8" --out "$work/s$k.parquet" --quiet --threads 2
  shards+=("$work/s$k.parquet")
done
t=$(best_of "$gwsweep" merge "${shards[@]}" --out "$work/merged.parquet" --quiet)
cmp -s "$work/reference.parquet" "$work/merged.parquet" || { echo "FAIL: merge differs" >&2; exit 1; }
bytes=$(stat -c %s "$work/merged.parquet")
echo
echo "merge of 8 shards into $(python3 -c "print(f'{$bytes/1e6:.1f}')") MB: $(printf %.3f "$t") s," \
  "$(python3 -c "print(f'{$bytes/1e6/$t:.0f}')") MB/s ($(python3 -c "print(f'{$t/($bytes/1e9):.2f}')") s per GB; page cache warm)"
