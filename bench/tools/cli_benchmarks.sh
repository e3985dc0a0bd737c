#!/usr/bin/env bash
# Every main command of the program timed end to end on generated or bundled inputs, the way a
# user runs it: wall time, user CPU time and peak memory per command (GNU time), REPEATS runs
# each, printed as one table with the CPU model and the load average before and after (the load
# says whether other work shared the cores: compare CPU times when it is above ~0.5). Given
# several programs (two builds, say), each command runs on each in turn, interleaved, on the same
# inputs (made by the first program), so a before/after comparison shares the machine's state.
#
#   bash bench/tools/cli_benchmarks.sh [GWSWEEP...]       # default build/cli/gwsweep
#
# Inputs (in a temporary directory, removed at the end):
# - eval: 200,000 random tripods on a sphere (bench/tools/make_grasps_csv.py, 600,000 CSV rows),
#   projection space, 4 disturbances, --no-facet-count (issue 19's 3-D case);
# - run: the bundled study of trials in projection space
#   (examples/studies/reference_trials_projection.toml, 153,600 samples), and the bundled 6-D
#   tripod study (examples/studies/reference_tripod_study.toml, 8000 samples);
# - summarize: 10,000 resamples of 1 group of 100,000 values and of 200 groups of 200 values
#   (build/bench/make_summarize_input), mean and median intervals;
# - analyze: the projection run's file with the paper's 7 analyses
#   (examples/studies/reference_trials_study.toml's [analysis]);
# - merge: that study as 4 shards (run --shard K/4, not timed), merged.
# Environment: REPEATS (default 3), THREADS (default: all cores), MAKE_SUMMARIZE_INPUT (default
# build/bench/make_summarize_input). results/cli-benchmarks.md has a run.
set -euo pipefail
cd "$(dirname "$0")/../.."
programs=()
for p in "${@:-build/cli/gwsweep}"; do programs+=("$(realpath "$p")"); done
gwsweep="${programs[0]}"
make_input="$(realpath "${MAKE_SUMMARIZE_INPUT:-build/bench/make_summarize_input}")"
repeats="${REPEATS:-3}"
threads=()
[[ -n "${THREADS:-}" ]] && threads=(--threads "$THREADS")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

python3 bench/tools/make_grasps_csv.py --grasps 200000 --out "$work/tripods.csv"
"$make_input" 1 100000 "$work/large.parquet"
"$make_input" 200 200 "$work/small.parquet"
trials=examples/studies/reference_trials_projection.toml
"$gwsweep" run "$trials" --out "$work/trials.parquet" --quiet "${threads[@]}"
shards=()
for k in 1 2 3 4; do
  "$gwsweep" run "$trials" --shard "$k/4" --out "$work/shard$k.parquet" --quiet "${threads[@]}"
  shards+=("$work/shard$k.parquet")
done

for k in "${!programs[@]}"; do echo "program $((k + 1)): ${programs[$k]}"; done
echo "checkout: $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; threads: ${THREADS:-all}"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-44s %7s %8s %8s %8s %8s\n' "command (run k of $repeats)" program "wall s" "user s" "sys s" \
  "peak MB"

measure() {  # LABEL ARGS... (the gwsweep arguments)
  local label="$1"
  shift
  for run in $(seq "$repeats"); do
    for k in "${!programs[@]}"; do
      /usr/bin/time -f "%e %U %S %M" -o "$work/time" "${programs[$k]}" "$@" > /dev/null
      read -r wall user sys kb < "$work/time"
      printf '%-44s %7d %8.2f %8.2f %8.2f %8d\n' "$label ($run)" $((k + 1)) "$wall" "$user" "$sys" \
        $((kb / 1024))
    done
  done
}
measure "eval 200k tripods, 3-D, 4 disturbances" eval "$work/tripods.csv" --torque-scale 40 \
  --space projection --no-facet-count --disturbance 0,0,-9.81,0,0,0 \
  --disturbance 0,0,-9.81,100,0,0 --disturbance 0,0,-9.81,0,100,0 \
  --disturbance 0,0,-9.81,-100,-100,0 --out "$work/eval.csv" "${threads[@]}"
measure "run trials, projection (153,600 samples)" run "$trials" --out "$work/run.parquet" \
  --quiet "${threads[@]}"
measure "run tripod, 6-D (8000 samples)" run examples/studies/reference_tripod_study.toml \
  --out "$work/tripod.parquet" --quiet "${threads[@]}"
measure "summarize 1 x 100,000 values, B = 10^4" summarize "$work/large.parquet" \
  --by grid_point --metrics q_eps --resamples 10000 --out "$work/large.csv" "${threads[@]}"
measure "summarize 200 x 200 values, B = 10^4" summarize "$work/small.parquet" \
  --by grid_point --metrics q_eps --resamples 10000 --out "$work/small.csv" "${threads[@]}"
measure "analyze trials (7 analyses)" analyze "$work/trials.parquet" \
  --analyses examples/studies/reference_trials_study.toml "${threads[@]}"
measure "merge 4 shards (153,600 rows)" merge "${shards[@]}" --out "$work/merged.parquet" --quiet
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
cmp -s "$work/merged.parquet" "$work/trials.parquet" && echo "merged file = single run's file: yes" \
  || { echo "merged file differs from the single run's file" >&2; exit 1; }
