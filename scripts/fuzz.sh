#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, one per input format) with clang-14, AddressSanitizer and
# UndefinedBehaviorSanitizer in build-fuzz/, then runs each for GWSWEEP_FUZZ_SECONDS (default 60).
# Fails when any harness crashes, hangs, leaks, runs out of memory or gets a sanitizer report; the
# input that did it is left in build-fuzz/artifacts/<harness>/ (docs/testing.md says what next).
#
#   GWSWEEP_FUZZ_SECONDS=600 bash scripts/fuzz.sh              # longer
#   GWSWEEP_FUZZ_ONLY="parquet_results study_toml" bash scripts/fuzz.sh
#   GWSWEEP_FUZZ_JOBS=1 ...                                    # harnesses at once (default nproc)
#   GWSWEEP_FUZZ_BUILD_DIR=...                                 # default build-fuzz
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${GWSWEEP_FUZZ_SECONDS:-60}"
dir="${GWSWEEP_FUZZ_BUILD_DIR:-build-fuzz}"
jobs="${GWSWEEP_FUZZ_JOBS:-$(nproc)}"
harnesses=(grasps_csv markers_csv trials_csv object_toml obj_mesh study_toml trial_design_toml
           analysis_toml parquet_results)
[ -z "${GWSWEEP_FUZZ_ONLY:-}" ] || read -r -a harnesses <<<"$GWSWEEP_FUZZ_ONLY"

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# -O1 -g with assertions on (no NDEBUG): fast enough to fuzz, and an assert is a finding too.
cmake -S . -B "$dir" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DGWSWEEP_FUZZ=ON -DGWSWEEP_SANITIZE=address,undefined \
  -DGWSWEEP_BUILD_TESTS=OFF -DGWSWEEP_BUILD_BENCH=OFF -DGWSWEEP_BUILD_PYTHON=OFF "${launcher[@]}" >/dev/null
cmake --build "$dir" --target gwsweep_fuzzers -j "$(nproc)"

# Seeds: the committed corpus (fuzz/corpus/<harness>/), the examples of each format (small ones
# whole, big ones cut to their first lines so mutations stay fast), the minimised findings
# (fuzz/findings/<harness>/) and, for Parquet, files from our own writer.
seeds="$dir/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{grasps_csv,markers_csv,trials_csv,object_toml,obj_mesh,study_toml,trial_design_toml,analysis_toml,parquet_results}
cp examples/grasps/*.csv "$seeds/grasps_csv/"
cp examples/markers/*.csv "$seeds/markers_csv/"
cp examples/trials/tiny_trials.csv "$seeds/trials_csv/"
head -n 60 examples/trials/reference_trials.csv >"$seeds/trials_csv/reference_trials_head.csv"
cp examples/objects/*.toml "$seeds/object_toml/"
head -n 80 examples/objects/rounded_box.obj >"$seeds/obj_mesh/rounded_box_head.obj"
cp examples/studies/*.toml "$seeds/study_toml/"
cp examples/studies/*.toml "$seeds/analysis_toml/"
cp examples/trials/*.toml "$seeds/trial_design_toml/"
"$dir/fuzz/make_parquet_seeds" "$seeds/parquet_results"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"

run_one() {  # harness -> log in $dir/logs/<harness>.log; exit status of the fuzzer
  local h="$1"
  local corpus="$dir/corpus/$h" artifacts="$dir/artifacts/$h/"
  mkdir -p "$corpus" "$artifacts"
  local extra=()
  # Parquet has no committed corpus (its seeds come from our writer, below): pass only folders
  # that exist, since libFuzzer stops at a missing one.
  [ -d "fuzz/corpus/$h" ] && extra+=("fuzz/corpus/$h")
  [ -d "fuzz/findings/$h" ] && extra+=("fuzz/findings/$h")
  # The first folder collects what the fuzzer finds (kept between runs); the rest are read only.
  # -timeout: an input taking 10 s is a hang; -rss_limit_mb: a 2 GB parse is a finding.
  "$dir/fuzz/${h}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts" \
    "$corpus" "$seeds/$h" "${extra[@]}" >"$dir/logs/$h.log" 2>&1
}

mkdir -p "$dir/logs"
echo "fuzz: ${#harnesses[@]} harnesses, ${seconds} s each, ${jobs} at a time (logs in $dir/logs/)"
declare -A pid_of
for h in "${harnesses[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  run_one "$h" &
  pid_of[$h]=$!
done

failed=0
printf '%-18s %12s %10s %8s  %s\n' harness execs execs/s corpus result
for h in "${harnesses[@]}"; do
  status=0
  wait "${pid_of[$h]}" || status=$?
  log="$dir/logs/$h.log"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  corpus=$(find "$dir/corpus/$h" -type f | wc -l)
  # A report that did not stop the run (a library built without -fno-sanitize-recover) fails too.
  if [ "$status" -ne 0 ] || grep -qE 'runtime error:|ERROR: (Address|Leak|UndefinedBehavior)Sanitizer' "$log"; then
    result="FAILED (status $status; see $log, input in $dir/artifacts/$h/)"
    failed=1
  else
    result=ok
  fi
  printf '%-18s %12s %10s %8s  %s\n' "$h" "${execs:-?}" "${rate:-?}" "$corpus" "$result"
done
if [ "$failed" -ne 0 ]; then
  for h in "${harnesses[@]}"; do
    log="$dir/logs/$h.log"
    grep -qE '^(==[0-9]+==ERROR|SUMMARY|.*runtime error:|.*deadly signal|.*fuzz harness:)' "$log" ||
      continue
    echo "--- $h:"
    # The cause (an uncaught exception's what(), a failed assert, a sanitizer report) and the
    # frames in our own code, so that a CI log alone says what broke.
    grep -E -m 12 'ERROR|SUMMARY|runtime error|deadly signal|fuzz harness:|terminate called|what\(\)|Assertion|Test unit written' "$log"
    grep -E '^ +#[0-9]+ .* /[^ ]*/(cli|jobs|engine|io|parquet|stats|table|kernels|fuzz)/' "$log" | head -n 8
    # The input itself, when small, so that it can be replayed without the CI machine's files:
    #   echo '...' | base64 -d > crash && build-fuzz/fuzz/<harness>_fuzzer crash
    for crash in "$dir/artifacts/$h/"*; do
      [ -f "$crash" ] || continue
      if [ "$(stat -c %s "$crash")" -le 4096 ]; then
        echo "input $(basename "$crash") (base64): $(base64 -w 0 "$crash")"
      fi
    done
  done
  exit 1
fi
