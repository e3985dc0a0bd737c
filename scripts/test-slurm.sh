#!/usr/bin/env bash
# End-to-end test of examples/slurm/ (docs/slurm.md) on a real Slurm cluster of one node, started
# here from scratch: munged, slurmctld and slurmd in a temporary folder, this machine as the only
# node. It submits the bundled tripod study as 3 shards through submit.sh and checks that:
#   1. a first submission whose shard tasks are killed part-way (gwsweep's test hook) fails the
#      array, and its merge job is cancelled instead of waiting for ever;
#   2. submitting the same command again resumes the shards and merges them into a file equal,
#      byte for byte, to a plain `gwsweep run` of the study;
#   3. a third submission is a no-op for every shard (each says it is complete, its file is not
#      touched) and merges the same bytes again.
# Every daemon it started is stopped on exit, pass or fail.
#
#   bash scripts/test-slurm.sh   # GWSWEEP=path/to/gwsweep: another build; GWSWEEP_SLURM_KEEP=1:
#                                # keep the cluster's folder (logs, shard files) after a pass
#
# Needs root (the cluster runs its jobs as SlurmUser root) and the packages of
# scripts/install-deps.sh (slurm-wlm, munge). Takes 30 to 50 s on a 2-core machine.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)

fail() {
  echo "test-slurm: FAIL: $*" >&2
  exit 1
}
GWSWEEP=$(realpath -- "${GWSWEEP:-build/cli/gwsweep}")
[ -x "$GWSWEEP" ] || fail "$GWSWEEP is not an executable: build it (cmake --build build --target gwsweep) or set GWSWEEP"
[ "$(id -u)" -eq 0 ] || fail "needs root: the test cluster runs its daemons and jobs as root"
for tool in munged mungekey slurmctld slurmd sbatch sinfo scontrol squeue scancel; do
  command -v "$tool" >/dev/null || fail "$tool not found: run bash scripts/install-deps.sh"
done
# Deadlines (seconds), generous for a loaded 2-core machine; the loops below end as soon as the
# condition holds, so a fast machine does not wait for them.
daemon_deadline=${GWSWEEP_SLURM_DAEMON_DEADLINE:-60}
job_deadline=${GWSWEEP_SLURM_JOB_DEADLINE:-300}

study="$repo/examples/studies/reference_tripod_study.toml"
shards=3
# Small row groups, so that each of the 3 shards of the 8000 samples holds several row groups and
# the kill below lands after some checkpoints.
export GWSWEEP_RUN_ARGS="--row-group-rows 256"

# munged insists that every folder above its socket is searchable by all (755), and that its
# key is private: the key lives in a folder of its own.
work=$(mktemp -d /tmp/gwsweep-slurm-test.XXXXXX)
chmod 755 "$work"
mkdir -p "$work"/{munge-key,munge-run,state,spool,log,out,plain}
chmod 700 "$work/munge-key"

pids=()  # the daemons this script started, in start order
stop_daemons() {
  local status=$?
  set +e
  if [ -n "${SLURM_CONF:-}" ] && kill -0 "${pids[1]:-0}" 2>/dev/null; then
    # Jobs still running (a failed run) are cancelled first: slurmstepd and gwsweep outlive
    # slurmd otherwise.
    scancel --quiet --user=root 2>/dev/null
    local until=$((SECONDS + 30))
    while [ -n "$(squeue -h -t running,completing 2>/dev/null)" ] && [ $SECONDS -lt $until ]; do
      sleep 0.2
    done
  fi
  # Last started, first stopped: slurmd, slurmctld, munged.
  local i pid until
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    pid=${pids[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    until=$((SECONDS + 30))
    while kill -0 "$pid" 2>/dev/null && [ $SECONDS -lt $until ]; do sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  # slurmstepd (one per job) detaches to PID 1, so an ended job's stepd is reaped by PID 1, not
  # by us; wait for that, so that a check right after the test sees no Slurm process at all.
  until=$((SECONDS + 30))
  while pgrep -x slurmstepd >/dev/null && [ $SECONDS -lt $until ]; do sleep 0.1; done
  pgrep -ax slurmstepd >&2 && echo "test-slurm: warning: slurmstepd processes remain" >&2
  if [ "$status" -eq 0 ] && [ -z "${GWSWEEP_SLURM_KEEP:-}" ]; then
    rm -rf "$work"
  elif [ "$status" -eq 0 ]; then
    echo "test-slurm: GWSWEEP_SLURM_KEEP is set: everything is kept in $work"
  else
    for f in "$work"/log/*; do
      echo "---- last lines of $f" >&2
      tail -n 15 "$f" >&2
    done
    for f in "$work"/out/*.log; do
      [ -f "$f" ] || continue
      echo "---- $f" >&2
      tail -n 15 "$f" >&2
    done
    echo "test-slurm: everything is kept in $work" >&2
  fi
  exit "$status"
}
trap stop_daemons EXIT
trap 'exit 130' INT TERM

# A daemon that died while we wait for it is reported with its own last words at once.
check_daemons_alive() {
  local name pid i=0
  for name in munged slurmctld slurmd; do
    pid=${pids[i]:-}
    i=$((i + 1))
    [ -n "$pid" ] || continue
    kill -0 "$pid" 2>/dev/null || fail "$name (pid $pid) exited; its log: $work/log/$name.out"
  done
}

# ---- 0. the scripts' own errors, before any daemon: each is one clear line, and nothing runs
# Runs "$@" expecting it to fail with $1 in its stderr.
expect_error() {
  local want=$1 err
  shift
  if err=$("$@" 2>&1 >/dev/null); then fail "$* succeeded"; fi
  grep -qF -- "$want" <<<"$err" || fail "$*: expected '$want' in: $err"
}
nowhere="$work/errors"
mkdir "$nowhere"
no_slurm=(env -u SLURM_ARRAY_TASK_ID -u SLURM_CPUS_PER_TASK -u STUDY -u SHARDS -u OUTDIR -u NAME -u OUT)
task_env=("${no_slurm[@]}" STUDY="$study" SHARDS=3 OUTDIR="$nowhere" NAME=x SLURM_CPUS_PER_TASK=1)
expect_error "STUDY is not set" "${no_slurm[@]}" bash examples/slurm/shard.sbatch
expect_error "array task 4 is outside 1..3" "${task_env[@]}" SLURM_ARRAY_TASK_ID=4 bash examples/slurm/shard.sbatch
expect_error "OUT is not set" "${no_slurm[@]}" SHARDS=3 OUTDIR="$nowhere" NAME=x bash examples/slurm/merge.sbatch
expect_error "shard 1 of 3 is missing" "${task_env[@]}" OUT="$nowhere/x.parquet" bash examples/slurm/merge.sbatch
expect_error "SHARDS must be a whole number >= 1, not '0'" examples/slurm/submit.sh "$study" 0 "$nowhere/x.parquet"
expect_error "its folder $nowhere/missing does not exist" examples/slurm/submit.sh "$study" 3 "$nowhere/missing/x.parquet"
expect_error "no such readable study file" examples/slurm/submit.sh "$nowhere/none.toml" 3 "$nowhere/x.parquet"
expect_error "is not on PATH" env GWSWEEP=no-such-gwsweep examples/slurm/submit.sh "$study" 3 "$nowhere/x.parquet"
expect_error "cannot pass a value with a comma" env GWSWEEP="$GWSWEEP" examples/slurm/submit.sh "$study" 3 "$nowhere/a,b.parquet"
[ -z "$(ls -A "$nowhere")" ] || fail "a refused command left files in $nowhere: $(ls -A "$nowhere")"
rmdir "$nowhere"
echo "test-slurm: the scripts' errors are named"

# ---- munge: the authentication every Slurm message carries
mungekey --create --keyfile="$work/munge-key/munge.key"
munge_socket="$work/munge-run/munge.socket"
munged --foreground --key-file="$work/munge-key/munge.key" --socket="$munge_socket" \
  --pid-file="$work/munge-run/munged.pid" --seed-file="$work/munge-key/munged.seed" \
  >"$work/log/munged.out" 2>&1 &
pids+=($!)
until=$((SECONDS + daemon_deadline))
until munge --socket="$munge_socket" --no-input 2>/dev/null | unmunge --socket="$munge_socket" >/dev/null 2>&1; do
  check_daemons_alive
  [ $SECONDS -lt $until ] || fail "munged did not answer within ${daemon_deadline}s"
  sleep 0.1
done

# ---- slurm.conf: one node, localhost, with this machine's CPUs and memory as slurmd sees them
node_hardware=$(slurmd -C | sed -n '1s/^NodeName=[^ ]* //p')
[ -n "$node_hardware" ] || fail "slurmd -C printed no hardware line"
ctld_port=${GWSWEEP_SLURMCTLD_PORT:-6817}
slurmd_port=${GWSWEEP_SLURMD_PORT:-6818}
cat >"$work/slurm.conf" <<EOF
# Written by scripts/test-slurm.sh: a throw-away cluster of one node.
ClusterName=gwsweep-test
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
# CI runs as root; a dedicated slurm user buys nothing in a throw-away container.
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/state/slurmctld.pid
SlurmdPidFile=$work/spool/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
# No cgroups: processes are tracked through /proc, and tasks are not bound to CPUs.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
# CPUs are the consumable resource, so the 1-CPU shard tasks share the node.
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
# Finished jobs stay visible to scontrol for an hour: without accounting, that is how the test
# reads their final state.
MinJobAge=3600
ReturnToService=2
MailProg=/bin/true
NodeName=localhost NodeAddr=127.0.0.1 $node_hardware State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
# Every Slurm command and daemon below (and the jobs, through --export=ALL) reads this file.
export SLURM_CONF="$work/slurm.conf"

slurmctld -D >"$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N localhost >"$work/log/slurmd.out" 2>&1 &
pids+=($!)
until=$((SECONDS + daemon_deadline))
until [ "$(sinfo -h -n localhost -o %T 2>/dev/null)" = "idle" ]; do
  check_daemons_alive
  [ $SECONDS -lt $until ] || fail "the node is not idle after ${daemon_deadline}s: $(sinfo -h -o '%T %E' 2>&1)"
  sleep 0.2
done
echo "test-slurm: cluster up: $(sinfo -h -o '%P %D node(s) %c CPUs %m MB %T')"

# ---- helpers on jobs
terminal='COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|PREEMPTED|BOOT_FAIL|DEADLINE|OUT_OF_MEMORY'
# The state of job $1, or of each task of array job $1, one per line.
job_states() {
  scontrol show job -o "$1" | grep -o 'JobState=[A-Z_]*' | cut -d= -f2
}
# Waits until job $1 (every task of it) has ended, then checks that each ended as $2.
wait_for_job() {
  local id=$1 expected=$2 states
  local until=$((SECONDS + job_deadline))
  while :; do
    states=$(job_states "$id")
    if [ -n "$states" ] && ! grep -qvE "^($terminal)\$" <<<"$states"; then break; fi
    check_daemons_alive
    [ $SECONDS -lt $until ] || fail "job $id not finished after ${job_deadline}s: $(tr '\n' ' ' <<<"$states")"
    sleep 0.2
  done
  if grep -qvx "$expected" <<<"$states"; then
    fail "job $id ended as $(tr '\n' ' ' <<<"$states")instead of $expected: $(scontrol show job -o "$id" | grep -o 'JobState=[^ ]* Reason=[^ ]*\|ExitCode=[^ ]*' | tr '\n' ' ')"
  fi
}
# Runs submit.sh, echoing its output, and sets array_job and merge_job from it.
submit_study() {
  local log
  log=$(GWSWEEP="$GWSWEEP" examples/slurm/submit.sh "$study" "$shards" "$work/out/tripod.parquet" \
    --cpus-per-task=1 2>&1) || fail "submit.sh failed: $log"
  echo "$log"
  array_job=$(sed -n 's/^shard array job: //p' <<<"$log")
  merge_job=$(sed -n 's/^merge job: //p' <<<"$log")
  if [ -z "$array_job" ] || [ -z "$merge_job" ]; then fail "submit.sh printed no job ids"; fi
}
shard_file() { echo "$work/out/tripod.shard-$1-of-$shards.parquet"; }

# ---- the reference: the same study in one plain run
# shellcheck disable=SC2086  # GWSWEEP_RUN_ARGS is a list of words on purpose
"$GWSWEEP" run "$study" --out "$work/plain/tripod.parquet" --quiet $GWSWEEP_RUN_ARGS

# ---- 1. every shard task is killed (SIGKILL) after 600 of its rows: the array fails
echo "test-slurm: submission 1, each shard killed after 600 rows"
GWSWEEP_TEST_KILL_AFTER_ROWS=600 submit_study
wait_for_job "$array_job" FAILED
wait_for_job "$merge_job" CANCELLED
for k in $(seq 1 $shards); do
  f=$(shard_file "$k")
  [ ! -e "$f" ] || fail "$f exists after its task was killed"
  if [ ! -f "$f.partial" ] || [ ! -f "$f.partial.checkpoint" ]; then
    fail "$f.partial and its checkpoint should be kept after the kill"
  fi
done
[ ! -e "$work/out/tripod.parquet" ] || fail "the merged file exists after a failed array"

# ---- 2. the same command again: the shards resume, the merge runs
echo "test-slurm: submission 2, the same command: resume and merge"
submit_study
wait_for_job "$array_job" COMPLETED
wait_for_job "$merge_job" COMPLETED
for k in $(seq 1 $shards); do
  grep -q "continuing .*partial from its last checkpoint" "$work/out/tripod.shard-$k-of-$shards.log" ||
    fail "shard $k's task did not find its checkpoint: $work/out/tripod.shard-$k-of-$shards.log"
done
cmp "$work/out/tripod.parquet" "$work/plain/tripod.parquet" ||
  fail "the merged file differs from the plain run's"
echo "test-slurm: merged file == plain run ($(stat -c %s "$work/plain/tripod.parquet") bytes)"

# ---- 3. once more: every shard task is a no-op, the merge writes the same bytes
echo "test-slurm: submission 3, the same command: every shard already complete"
declare -A before
for k in $(seq 1 $shards); do before[$k]=$(stat -c '%i %s %Y.%y' "$(shard_file "$k")"); done
submit_study
wait_for_job "$array_job" COMPLETED
wait_for_job "$merge_job" COMPLETED
for k in $(seq 1 $shards); do
  f=$(shard_file "$k")
  [ "$(stat -c '%i %s %Y.%y' "$f")" = "${before[$k]}" ] || fail "$f was rewritten by a no-op task"
  grep -q "is complete: nothing to resume" "$work/out/tripod.shard-$k-of-$shards.log" ||
    fail "shard $k's log does not say the shard is complete"
done
cmp "$work/out/tripod.parquet" "$work/plain/tripod.parquet" ||
  fail "the merged file of the third submission differs from the plain run's"
echo "test-slurm: PASS"
