#!/usr/bin/env bash
# `gwsweep run` under mpirun (an MPI build, -DGWSWEEP_MPI=ON): for 1, 2 and 3 ranks the final file
# is the single run's, byte for byte; a rank killed mid-run leaves the other shards intact and the
# same command with --resume finishes it, byte for byte; --resume on a finished run says so;
# --shard under mpirun is a usage error. Run by ctest: mpi_run_test.sh GWSWEEP_BINARY SOURCE_DIR.
set -euo pipefail
gwsweep="$1"
source_dir="$2"
study="$source_dir/examples/studies/reference_tripod_study.toml"  # 8000 samples
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"

mpirun_args=(--oversubscribe)
# CI runs as root; OpenMPI refuses that unless told (this machine has no other user to run as).
[ "$(id -u)" -ne 0 ] || mpirun_args+=(--allow-run-as-root)
run_args=(run "$study" --row-group-rows 100 --quiet)
fail() { echo "FAIL: $*" >&2; exit 1; }

"$gwsweep" "${run_args[@]}" --out single.parquet

for ranks in 1 2 3; do
  mpirun "${mpirun_args[@]}" -np "$ranks" "$gwsweep" "${run_args[@]}" --out "np$ranks.parquet"
  cmp single.parquet "np$ranks.parquet" || fail "mpirun -np $ranks differs from the single run"
  leftovers=$(find . -name "np$ranks.parquet.*" | wc -l)
  [ "$leftovers" -eq 0 ] || fail "mpirun -np $ranks left shard files behind"
  echo "ok: mpirun -np $ranks gives the single run's file"
done

# Rank 1 is killed (the runner's test hook: SIGKILL once 250 of its rows are written); mpirun
# then stops rank 0, or rank 0 has finished its shard already.
status=0
mpirun "${mpirun_args[@]}" -np 1 "$gwsweep" "${run_args[@]}" --out killed.parquet : \
  -np 1 -x GWSWEEP_TEST_KILL_AFTER_ROWS=250 "$gwsweep" "${run_args[@]}" --out killed.parquet \
  >killed.log 2>&1 || status=$?
[ "$status" -ne 0 ] || fail "the run with a killed rank exited 0"
[ ! -e killed.parquet ] || fail "a final file appeared although a rank was killed"
[ -e killed.parquet.shard-2-of-2.partial ] || fail "the killed rank's partial shard is gone"
mpirun "${mpirun_args[@]}" -np 2 "$gwsweep" "${run_args[@]}" --out killed.parquet --resume
cmp single.parquet killed.parquet || fail "kill + resume differs from the single run"
echo "ok: a killed rank, then --resume, gives the single run's file"

before=$(sha256sum killed.parquet)
message=$(mpirun "${mpirun_args[@]}" -np 2 "$gwsweep" run "$study" --row-group-rows 100 \
  --out killed.parquet --resume 2>&1)
[ "$message" = "gwsweep: killed.parquet is complete: nothing to resume" ] ||
  fail "--resume on a finished run said: $message"
[ "$(sha256sum killed.parquet)" = "$before" ] || fail "--resume on a finished run changed it"
echo "ok: --resume on a finished run says so and changes nothing"

status=0
message=$(mpirun "${mpirun_args[@]}" -np 1 "$gwsweep" "${run_args[@]}" --shard 1/2 \
  --out x.parquet 2>&1) || status=$?
[ "$status" -ne 0 ] || fail "--shard under mpirun was accepted"
grep -q "gwsweep: error: --shard cannot be used under mpirun (each rank is a shard)" <<<"$message" ||
  fail "--shard under mpirun said: $message"
echo "ok: --shard under mpirun is refused"
