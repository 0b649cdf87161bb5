#!/bin/sh
# SIGTERM (Slurm's preemption, `kill`) and SIGINT (^C) make `lagea train` write its checkpoint and
# exit with status 3, so wrappers and requeue logic can tell "interrupted" from "finished" (0)
# and "error" (2). A kill -9 soon after warm-up finds the checkpoint written at the end of
# warm-up, so `--resume` continues the run instead of meeting a dead end.
#   stop_signal_test.sh LAGEA WORK_DIR
set -u
lagea=$1
work=$2
rm -rf "$work"
mkdir -p "$work"

# Starts a long sac run in $work/run-$1 and waits for its first episode's row (past warm-up).
start_run() {
  run="$work/run-$1"
  "$lagea" train --task reach --method sac --steps 1000000 --set train.warmup=100 \
    --run-dir "$run" >"$work/$1.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 3000); do  # up to 300 s on a loaded machine
    [ "$(wc -l <"$run/metrics.csv" 2>/dev/null || echo 0)" -ge 2 ] && return 0
    sleep 0.1
  done
  echo "run $1 wrote no metrics row in 300 s"; cat "$work/$1.log"; exit 1
}

for signal in TERM INT; do
  start_run "$signal"
  kill -"$signal" "$pid"
  wait "$pid"
  rc=$?
  [ "$rc" -eq 3 ] || { cat "$work/$signal.log"; echo "SIG$signal: exit status $rc, expected 3"; exit 1; }
  grep -q '"interrupted": *true' "$run/summary.json" || { echo "SIG$signal: summary not interrupted"; exit 1; }
  [ -f "$run/checkpoints/latest.ckpt" ] || { echo "SIG$signal: no checkpoint"; exit 1; }
done

start_run KILL
kill -KILL "$pid"
wait "$pid"
[ -f "$run/checkpoints/latest.ckpt" ] || { echo "SIGKILL after warm-up: no checkpoint"; exit 1; }
# `lagea eval` says which step the checkpoint it evaluated was written at
"$lagea" eval --run "$run" --episodes 1 --json >"$work/eval.log" 2>&1 ||
  { cat "$work/eval.log"; echo "eval of the warm-up checkpoint failed"; exit 1; }
tail -1 "$work/eval.log" | grep -q '"step":100[,}]' || { cat "$work/eval.log"; exit 1; }
grep -q "latest.ckpt (step 100): 1 episodes" "$work/eval.log" || { cat "$work/eval.log"; exit 1; }
"$lagea" train --resume "$run" --steps 600 >"$work/resume.log" 2>&1 ||
  { cat "$work/resume.log"; echo "resume after SIGKILL failed"; exit 1; }
grep -q '"resumed_from": *100' "$run/summary.json" || { cat "$run/summary.json"; exit 1; }
echo "SIGTERM/SIGINT: checkpoint written, exit status 3; SIGKILL after warm-up: resumed from 100"
