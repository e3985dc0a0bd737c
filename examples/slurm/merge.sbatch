#!/usr/bin/env bash
# The last step of a sharded gwsweep study: merges the SHARDS shard files into the final file
# (docs/slurm.md). Submitted by submit.sh with --dependency=afterok:<the shard array>, so it
# starts only when every shard task succeeded.
#SBATCH --job-name=gwsweep-merge
#SBATCH --cpus-per-task=1
set -euo pipefail

missing() {
  echo "merge.sbatch: $1 is not set: $2 (submit with examples/slurm/submit.sh, see docs/slurm.md)" >&2
  exit 2
}
[ -n "${SHARDS:-}" ] || missing SHARDS "the number of shards"
[ -n "${OUTDIR:-}" ] || missing OUTDIR "the folder of the shard files"
[ -n "${NAME:-}" ] || missing NAME "the shard files' name (the final file's name without .parquet)"
[ -n "${OUT:-}" ] || missing OUT "the final file"
if ! [[ $SHARDS =~ ^[1-9][0-9]*$ ]]; then
  echo "merge.sbatch: SHARDS must be a whole number >= 1, not '$SHARDS'" >&2
  exit 2
fi
GWSWEEP=${GWSWEEP:-gwsweep}

# Every shard, in order. A missing one is named here rather than left to the merge, because the
# usual cause (a task that failed, or an array submitted with another SHARDS) is a Slurm one.
shards=()
for k in $(seq 1 "$SHARDS"); do
  f="$OUTDIR/$NAME.shard-$k-of-$SHARDS.parquet"
  if [ ! -f "$f" ]; then
    echo "merge.sbatch: shard $k of $SHARDS is missing: $f (resubmit the array, see docs/slurm.md)" >&2
    exit 1
  fi
  shards+=("$f")
done

cmd=("$GWSWEEP" merge "${shards[@]}" --out "$OUT")
echo "merge.sbatch: job ${SLURM_JOB_ID:-?} on $(hostname): ${cmd[*]}"
"${cmd[@]}"
echo "merge.sbatch: done: $OUT"
