#!/usr/bin/env bash
# Submits a gwsweep study to Slurm as SHARDS array tasks (shard.sbatch) and one merge job
# (merge.sbatch) that starts only when every shard succeeded (docs/slurm.md).
#
#   examples/slurm/submit.sh STUDY.toml SHARDS OUT.parquet [extra sbatch arguments...]
#
# The shard files are OUTDIR/NAME.shard-K-of-N.parquet beside OUT (NAME: OUT's name without
# .parquet), the logs OUTDIR/NAME.shard-K-of-N.log and OUTDIR/NAME.merge.log. Extra arguments
# (--partition, --account, --time, --cpus-per-task=N, ...) go to both sbatch calls.
# Environment: GWSWEEP (the program; default gwsweep on PATH), GWSWEEP_RUN_ARGS (extra options of
# `gwsweep run`, split on spaces, e.g. "--row-group-rows 4096").
# Running the same command again after a failed task resubmits the array: finished shards are
# no-ops, interrupted ones resume from their checkpoint.
set -euo pipefail

fail() {
  echo "submit.sh: $*" >&2
  exit 2
}
[ $# -ge 3 ] || fail "usage: submit.sh STUDY.toml SHARDS OUT.parquet [extra sbatch arguments...]"
study_arg=$1
shards=$2
out_arg=$3
shift 3
extra=("$@")

[[ $shards =~ ^[1-9][0-9]*$ ]] || fail "SHARDS must be a whole number >= 1, not '$shards'"
if [ ! -f "$study_arg" ] || [ ! -r "$study_arg" ]; then
  fail "$study_arg: no such readable study file"
fi
out_dir_arg=$(dirname -- "$out_arg")
[ -d "$out_dir_arg" ] || fail "$out_arg: its folder $out_dir_arg does not exist (create it first)"
[ -n "$(basename -- "$out_arg" .parquet)" ] || fail "$out_arg: needs a file name"
command -v sbatch >/dev/null || fail "sbatch not found: run this on a Slurm login node"

# The jobs may start in another working directory (and on another node): give them absolute
# paths. The study's own relative paths (object, trials) are resolved against the study file.
STUDY=$(realpath -- "$study_arg")
OUTDIR=$(realpath -- "$out_dir_arg")
NAME=$(basename -- "$out_arg" .parquet)
OUT="$OUTDIR/$(basename -- "$out_arg")"
GWSWEEP=${GWSWEEP:-gwsweep}
if [[ $GWSWEEP == */* ]]; then
  [ -x "$GWSWEEP" ] || fail "GWSWEEP=$GWSWEEP is not an executable file"
  GWSWEEP=$(realpath -- "$GWSWEEP")
else
  # Checked here, on the login node, so a missing program fails now and not in every task.
  command -v "$GWSWEEP" >/dev/null || fail "$GWSWEEP is not on PATH: set GWSWEEP=/path/to/gwsweep"
fi
GWSWEEP_RUN_ARGS=${GWSWEEP_RUN_ARGS:-}

# sbatch --export takes NAME=VALUE pairs separated by commas, so a value cannot hold one.
for v in STUDY OUTDIR NAME OUT GWSWEEP GWSWEEP_RUN_ARGS; do
  [[ ${!v} != *,* ]] || fail "$v=${!v}: sbatch --export cannot pass a value with a comma"
done
# ALL keeps the submitting shell's environment (PATH, loaded modules, OMP settings); the named
# variables are what the job scripts read.
export_list="ALL,STUDY=$STUDY,SHARDS=$shards,OUTDIR=$OUTDIR,NAME=$NAME,OUT=$OUT,GWSWEEP=$GWSWEEP,GWSWEEP_RUN_ARGS=$GWSWEEP_RUN_ARGS"

here=$(cd -- "$(dirname -- "${BASH_SOURCE[0]}")" && pwd)
# sbatch prints "JOBID" or "JOBID;CLUSTER" with --parsable.
submit() {
  printf '+' >&2
  printf ' %q' sbatch "$@" >&2
  printf '\n' >&2
  local id
  id=$(sbatch "$@") || return 1
  echo "${id%%;*}"
}

# Logs are appended (--open-mode=append) so that a resubmitted or requeued task adds to its
# shard's log instead of replacing the first attempt's messages.
array_args=(--parsable --array="1-$shards" --job-name="gwsweep-$NAME-shard"
  --output="$OUTDIR/$NAME.shard-%a-of-$shards.log" --open-mode=append
  --export="$export_list" "${extra[@]}" "$here/shard.sbatch")
array_id=$(submit "${array_args[@]}")
echo "shard array job: $array_id"

# afterok on an array job waits for all of its tasks to succeed. If one fails the dependency
# can never be met; --kill-on-invalid-dep=yes then cancels the merge instead of leaving it
# pending for ever.
merge_args=(--parsable --dependency="afterok:$array_id" --kill-on-invalid-dep=yes
  --job-name="gwsweep-$NAME-merge" --output="$OUTDIR/$NAME.merge.log" --open-mode=append
  --export="$export_list" "${extra[@]}" "$here/merge.sbatch")
if ! merge_id=$(submit "${merge_args[@]}"); then
  echo "submit.sh: the merge job was not submitted; the shard array $array_id was (scancel $array_id to stop it)" >&2
  exit 1
fi
echo "merge job: $merge_id"
