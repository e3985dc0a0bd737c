#!/usr/bin/env bash
# `gwsweep summarize` end to end, two builds side by side on the same machine and the same files:
# wall and user CPU time for issue 19's cases, 10,000 resamples of one group of 100,000 values and
# of 200 groups of 200 values (one metric, mean and median intervals, --threads 2 and 1), each
# case run twice, before and after interleaved. The files come from bench/tools/make_summarize_input.
#
#   bash bench/tools/summarize_before_after.sh BEFORE_BINARY AFTER_BINARY [MAKE_INPUT_BINARY]
#
# results/summarize-benchmarks.md has a run and the commands that built the two binaries.
set -euo pipefail
before="$1"
after="$2"
make_input="${3:-build/bench/make_summarize_input}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$make_input" 1 100000 "$work/large.parquet"
"$make_input" 200 200 "$work/small.parquet"
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"
measure() {  # LABEL BINARY FILE THREADS
  local label="$1" binary="$2" file="$3" threads="$4"
  /usr/bin/time -f "%e %U" -o "$work/time" "$binary" summarize "$work/$file.parquet" \
    --by grid_point --metrics q_eps --resamples 10000 --threads "$threads" \
    --out "$work/$label.csv" > /dev/null
  read -r wall user < "$work/time"
  printf '%-32s wall %6.2f s  user %6.2f s\n' "$label" "$wall" "$user"
}
for run in 1 2; do
  for file in large small; do
    for threads in 2 1; do
      measure "before_${file}_${threads}t_run$run" "$before" "$file" "$threads"
      measure "after_${file}_${threads}t_run$run" "$after" "$file" "$threads"
    done
  done
done
# Same estimates before and after (the intervals come from other random streams and differ).
python3 - "$work" <<'PY'
import csv, sys
work = sys.argv[1]
for case in ("large", "small"):
    rows = []
    for side in ("before", "after"):
        with open(f"{work}/{side}_{case}_2t_run1.csv") as f:
            rows.append([r for r in csv.DictReader(line for line in f if not line.startswith("#"))])
    same = all(a[k] == b[k] for a, b in zip(*rows) for k in ("n", "mean", "sd", "median"))
    print(f"{case}: {len(rows[1])} groups, same n, mean, sd and median before and after: {same}")
    for side in (0, 1):
        r = rows[side][0]
        print(f"  {('before', 'after')[side]:6} group {r['grid_point']}: mean {r['mean']} "
              f"[{r['mean_pct_lo']}, {r['mean_pct_hi']}], median {r['median']} "
              f"[{r['median_pct_lo']}, {r['median_pct_hi']}]")
PY
