#!/usr/bin/env bash
# One shard of a gwsweep study: array task K computes shard K of SHARDS (docs/slurm.md).
# Submitted by submit.sh as an array (--array=1-SHARDS), which passes the variables below with
# --export. Options given to sbatch on the command line override these #SBATCH defaults.
#SBATCH --job-name=gwsweep-shard
# gwsweep uses every CPU it is given: ask for more with --cpus-per-task=N (submit.sh's extra
# arguments). The default is set here so that SLURM_CPUS_PER_TASK is always defined.
#SBATCH --cpus-per-task=1
# A task stopped by a node failure or preemption is requeued; --resume below makes the requeued
# task continue from its last checkpoint instead of starting over.
#SBATCH --requeue
set -euo pipefail

# A missing variable means the script was not submitted through submit.sh (or a variable was
# left out of --export): say which one, before any work.
missing() {
  echo "shard.sbatch: $1 is not set: $2 (submit with examples/slurm/submit.sh, see docs/slurm.md)" >&2
  exit 2
}
[ -n "${STUDY:-}" ] || missing STUDY "the study file"
[ -n "${SHARDS:-}" ] || missing SHARDS "the number of shards"
[ -n "${OUTDIR:-}" ] || missing OUTDIR "the folder of the shard files"
[ -n "${NAME:-}" ] || missing NAME "the shard files' name (the final file's name without .parquet)"
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || missing SLURM_ARRAY_TASK_ID "this is not an array task (sbatch --array=1-$SHARDS)"
[ -n "${SLURM_CPUS_PER_TASK:-}" ] || missing SLURM_CPUS_PER_TASK "the threads of this task (sbatch --cpus-per-task=N)"
if ! [[ $SHARDS =~ ^[1-9][0-9]*$ ]]; then
  echo "shard.sbatch: SHARDS must be a whole number >= 1, not '$SHARDS'" >&2
  exit 2
fi
GWSWEEP=${GWSWEEP:-gwsweep}
# Extra options of `gwsweep run` (for example --row-group-rows 256), split on spaces. Every shard
# and any whole run it is compared with must get the same ones.
read -r -a run_args <<<"${GWSWEEP_RUN_ARGS:-}"

k=$((SLURM_ARRAY_TASK_ID))
# Array task ids are 1-based here because shards are (--array=1-N); a task outside 1..SHARDS
# means the array and SHARDS disagree, which would leave shards missing or doubled.
if [ "$k" -lt 1 ] || [ "$k" -gt "$SHARDS" ]; then
  echo "shard.sbatch: array task $k is outside 1..$SHARDS: submit with --array=1-$SHARDS" >&2
  exit 2
fi
out="$OUTDIR/$NAME.shard-$k-of-$SHARDS.parquet"

# Always --resume: a requeued or resubmitted task continues from its checkpoint (or starts at
# the beginning when there is none), and on a finished shard gwsweep says it is complete and
# exits 0, so resubmitting the whole array redoes only what is missing.
cmd=("$GWSWEEP" run "$STUDY" --shard "$k/$SHARDS" --out "$out" --resume
  --threads "$SLURM_CPUS_PER_TASK" "${run_args[@]}")
# Said in the log because it is the first thing to know about a task that was run before.
# (The checkpoint first: while it exists gwsweep resumes, whatever else is there.)
if [ -f "$out.partial.checkpoint" ]; then
  start="continuing $out.partial from its last checkpoint"
elif [ -f "$out" ]; then
  start="$out exists: nothing to do"
else
  start="starting shard $k of $SHARDS"
fi
echo "shard.sbatch: job ${SLURM_ARRAY_JOB_ID:-?}_$k on $(hostname), $start: ${cmd[*]}"
"${cmd[@]}"
echo "shard.sbatch: shard $k of $SHARDS done: $out"
