#!/bin/bash
# `lagea sweep --launcher slurm` against a real single-node Slurm (tests/cli/slurm_cluster.sh):
# a 2 tasks x 1 method x 2 seeds sweep of tiny runs as one job array; one running array task is
# preempted with `scancel --signal=USR1 --batch`, checkpoints, is requeued (Restarts=1) and
# resumes, and its eval.csv, metrics.csv and summary.json equal those of the same run trained
# locally without interruption, except the fields that are wall-clock or where it ran: the
# wall_s/sps/time_* columns, and summary.json's run_dir, resumed_from, wall_s, steps_per_s,
# ms_per_step and gemm_multiply_adds_per_step.
# Also --dry-run (no Slurm needed), and the bad inputs: no sbatch on PATH, an unreachable
# controller, an unknown partition and a sweep directory made by another plan, each one line
# and exit status 2.
# Exit status 77 (skipped) where Slurm cannot start: not root, or slurm-wlm/munge not installed.
#   slurm_sweep_test.sh LAGEA WORK_DIR
set -u
lagea=$1
work=$2
here=$(dirname "$0")
export PATH="$PATH:/usr/sbin:/sbin"  # the daemons live there, and a non-login PATH may lack it
source "$here/slurm_cluster.sh"
rm -rf "$work"
mkdir -p "$work"
cluster=$(mktemp -d /tmp/lagea-slurm.XXXXXX)  # short: munged's socket path has a length limit
job=""
fail() { echo "FAILED: $*"; exit 1; }
cleanup() {
  [ -n "$job" ] && scancel "$job" 2>/dev/null
  slurm_stop
  rm -rf "$cluster"
}
trap cleanup EXIT

# --dry-run needs no Slurm: it prints the script, one array task per run, and writes nothing
"$lagea" sweep --launcher slurm --dry-run --steps 100 --methods sac --tasks reach,drawer-close \
  --seeds 1,2 --out "$work/dry" >"$work/dry.txt" || fail "--dry-run: $(cat "$work/dry.txt")"
grep -q '^#SBATCH --array=0-3$' "$work/dry.txt" && grep -q 'sweep --array-task' "$work/dry.txt" ||
  fail "--dry-run printed: $(cat "$work/dry.txt")"
[ ! -e "$work/dry" ] || fail "--dry-run wrote $work/dry"

# not in a $(subshell): slurm_stop needs what slurm_start set
slurm_start "$cluster" >"$work/slurm_start.txt" ||
  { echo "SKIPPED: Slurm cannot start here: $(cat "$work/slurm_start.txt")"; exit 77; }
export SLURM_CONF="$cluster/etc/slurm.conf"
echo "slurm is up ($(sinfo -h -o '%P %T %c CPUs'))"

# tiny runs: small networks, 200 warm-up steps, an evaluation every 400 steps
common=(--methods sac --steps 1500 --set train.warmup=200 --set eval.every=400
        --set sac.hidden=32 --set sac.batch_size=32)
plan=("${common[@]}" --tasks reach,drawer-close --seeds 1,2)

# Runs lagea with $@, expecting exit status 2 and one line on stderr containing $1's pattern.
expect_error() {
  pattern=$1
  shift
  "$@" >"$work/out.txt" 2>"$work/err.txt"
  rc=$?
  [ "$rc" -eq 2 ] || fail "$* exited $rc, expected 2: $(cat "$work/err.txt")"
  [ "$(wc -l <"$work/err.txt")" -eq 1 ] || fail "$*: more than one line: $(cat "$work/err.txt")"
  grep -q "^lagea: error: .*$pattern" "$work/err.txt" || fail "$*: $(cat "$work/err.txt")"
  echo "  refused: $(cat "$work/err.txt")"
}

echo "bad input:"
expect_error "no 'sbatch' on PATH" env PATH=/nonexistent "$lagea" sweep --launcher slurm \
  "${plan[@]}" --out "$work/no_sbatch"
expect_error "invalid partition specified: nope" "$lagea" sweep --launcher slurm \
  --partition nope "${plan[@]}" --out "$work/bad_partition"
sed 's/^SlurmctldPort=6817/SlurmctldPort=6899/' "$SLURM_CONF" >"$cluster/etc/unreachable.conf"
SLURM_CONF="$cluster/etc/unreachable.conf" expect_error "Unable to contact slurm controller" \
  "$lagea" sweep --launcher slurm "${plan[@]}" --out "$work/unreachable"

echo "submitting the sweep:"
"$lagea" sweep --launcher slurm "${plan[@]}" --out "$work/sweep" >"$work/submit.txt" 2>&1 ||
  fail "submit: $(cat "$work/submit.txt")"
cat "$work/submit.txt"
job=$(sed -n 's/^submitted job array \([0-9]*\) .*/\1/p' "$work/submit.txt")
[ -n "$job" ] || fail "no job id in the submission's output"
expect_error "made by another plan: its seeds are 1,2, not 1,3" "$lagea" sweep --launcher slurm \
  "${common[@]}" --tasks reach,drawer-close --seeds 1,3 --out "$work/sweep"

# the same run, here and uninterrupted, to compare with (it runs beside the sweep's tasks)
"$lagea" sweep "${common[@]}" --tasks reach --seeds 1 --jobs 1 --out "$work/local" \
  >"$work/local.txt" 2>&1 &
local_sweep=$!

# preempt array task 0 (reach sac 1) once it is past warm-up, training
run="$work/sweep/reach__sac__1"
for _ in $(seq 1 1200); do
  state=$(squeue -h -j "${job}_0" -o %T 2>/dev/null)
  rows=$( (wc -l <"$run/metrics.csv") 2>/dev/null || echo 0)
  [ "$state" = RUNNING ] && [ "$rows" -ge 2 ] && break
  sleep 0.1
done
[ "$state" = RUNNING ] || fail "array task 0 is $state, not RUNNING with metrics rows"
scancel -v --signal=USR1 --batch "${job}_0" >"$work/scancel.txt" 2>&1 &
scancel_pid=$!
# Slurm 22.05's scancel answers "Job is in transitional state, retrying" while the task is
# being requeued and signals again 5 s later, which would stop the requeued task once more:
# once lagea has taken the signal (checkpoint, summary "interrupted"), stop scancel.
for _ in $(seq 1 300); do
  grep -q '"interrupted": *true' "$run/summary.json" 2>/dev/null && break
  sleep 0.1
done
kill "$scancel_pid" 2>/dev/null
wait "$scancel_pid"
grep -q '"interrupted": *true' "$run/summary.json" 2>/dev/null ||
  fail "array task 0 did not checkpoint on USR1 in 30 s: $(cat "$work/scancel.txt")"
echo "preempted ${job}_0 at about step $(tail -1 "$run/metrics.csv" | cut -d, -f1)"

for _ in $(seq 1 1500); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.1
done
[ -z "$(squeue -h -j "$job")" ] || fail "the job array did not finish in 150 s: $(squeue -j "$job")"
wait "$local_sweep" || fail "local run: $(cat "$work/local.txt")"

echo "checks:"
scontrol show job "${job}_0" | grep -q 'Restarts=1' ||
  fail "array task 0 was not requeued once: $(scontrol show job "${job}_0" | grep -o 'Restarts=[0-9]*')"
echo "  scontrol: ${job}_0 Restarts=1, $(scontrol show job "${job}_0" | grep -o 'JobState=[A-Z]*')"
grep -q '"SLURM_RESTART_COUNT":"1"' "$run/where.jsonl" || fail "where.jsonl: $(cat "$run/where.jsonl")"
[ "$(wc -l <"$run/where.jsonl")" -eq 2 ] || fail "where.jsonl: $(cat "$run/where.jsonl")"
resumed=$(sed -n 's/.*"resumed_from": *\([0-9]*\).*/\1/p' "$run/summary.json")
[ "${resumed:-0}" -gt 200 ] || fail "the requeued task did not resume past warm-up: $resumed"
echo "  where.jsonl: 2 sessions, the second with SLURM_RESTART_COUNT 1; resumed from step $resumed"
python3 "$here/compare_runs.py" "$run" "$work/local/reach__sac__1" || fail "runs differ"

"$lagea" sweep --status "$work/sweep" >"$work/status.txt" 2>&1 || fail "$(cat "$work/status.txt")"
grep -q '4 runs: 4 done, 0 running, 0 stopped, 0 failed, 0 pending' "$work/status.txt" ||
  fail "status: $(cat "$work/status.txt")"
grep -q '^  sacct: ' "$work/status.txt" || fail "status says nothing of sacct"
echo "  --status: $(grep '4 runs' "$work/status.txt"); $(grep '^  sacct' "$work/status.txt")"
"$lagea" sweep --report-only --out "$work/sweep" >"$work/report.txt" 2>&1 ||
  fail "report: $(cat "$work/report.txt")"
grep -q '4 of 4 runs finished' "$work/sweep/results.md" || fail "$(cat "$work/sweep/results.md")"
echo "slurm sweep: 4 of 4 runs done; the preempted one requeued once, resumed, equal to a local run"
