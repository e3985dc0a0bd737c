#!/usr/bin/env bash
# `gwsweep eval` end to end, two builds side by side on the same machine and the same file:
# wall time, user CPU time and peak memory for the issue's 3-D case (200,000 random tripods,
# 4 disturbances, projection space, --no-facet-count) and the almost-no-kernel case
# (frictionless, no disturbances), then the file reparsed to check both tables hold the same
# doubles.
#
#   bash bench/tools/eval_before_after.sh BEFORE_BINARY AFTER_BINARY [GRASPS]
#
# results/end-to-end.md has a run and the commands that built the two binaries.
set -euo pipefail
before="$1"
after="$2"
grasps="${3:-200000}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
here="$(cd "$(dirname "$0")" && pwd)"
python3 "$here/make_grasps_csv.py" --grasps "$grasps" --out "$work/tripods.csv"
echo "input: $grasps tripods, $(du -h "$work/tripods.csv" | cut -f1); CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
three_d=(--torque-scale 40 --space projection --no-facet-count
  --disturbance 0,0,-9.81,0,0,0 --disturbance 0,0,-9.81,100,0,0
  --disturbance 0,0,-9.81,0,100,0 --disturbance 0,0,-9.81,-100,-100,0)
no_kernel=(--torque-scale 40 --model frictionless)
measure() {  # LABEL BINARY ARGS...
  local label="$1" binary="$2"
  shift 2
  /usr/bin/time -f "%e %U %M" -o "$work/time" "$binary" eval "$work/tripods.csv" "$@" \
    --out "$work/$label.csv"
  read -r wall user kb < "$work/time"
  printf '%-34s wall %6.2f s  user %6.2f s  peak %5d MB\n' "$label" "$wall" "$user" $((kb / 1024))
}
for run in 1 2; do
  measure "before_3d_run$run" "$before" "${three_d[@]}"
  measure "after_3d_run$run" "$after" "${three_d[@]}"
  measure "after_3d_1thread_run$run" "$after" "${three_d[@]}" --threads 1
  measure "before_frictionless_run$run" "$before" "${no_kernel[@]}"
  measure "after_frictionless_run$run" "$after" "${no_kernel[@]}"
done
python3 - "$work/before_3d_run1.csv" "$work/after_3d_run1.csv" <<'PY'
import csv, sys
a = list(csv.reader(open(sys.argv[1])))
b = list(csv.reader(open(sys.argv[2])))
assert a[0] == b[0] and len(a) == len(b), "different shapes"
differ = sum(1 for r, s in zip(a[1:], b[1:]) for x, y in zip(r, s) if x != y and float(x) != float(y))
print(f"same doubles in both tables: {differ == 0} ({len(a) - 1} rows, {differ} values differ)")
PY
for case in 3d frictionless; do
  if cmp -s "$work/before_${case}_run1.csv" "$work/after_${case}_run1.csv"; then
    echo "$case: the two tables are byte-identical"
  else
    echo "$case: the two tables differ in their bytes"
  fi
done
ls -l "$work/before_3d_run1.csv" "$work/after_3d_run1.csv" | awk '{print $5, $9}' | sed "s#$work/##"
