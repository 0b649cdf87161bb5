#!/bin/sh
# SIGTERM (Slurm's preemption, `kill`) and SIGINT (^C) make `lagea train` write its checkpoint and
# exit with status 3, so wrappers and requeue logic can tell "interrupted" from "finished" (0)
# and "error" (2); `--resume` then continues the run.
#   stop_signal_test.sh LAGEA WORK_DIR
set -u
lagea=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
for signal in TERM INT; do
  run="$work/run-$signal"
  "$lagea" train --task reach --method sac --steps 1000000 --set train.warmup=100 \
    --run-dir "$run" >"$work/$signal.log" 2>&1 &
  pid=$!
  # wait for the first episode's row: the run is past set-up and stepping
  for _ in $(seq 1 3000); do  # up to 300 s on a loaded machine
    [ "$(wc -l <"$run/metrics.csv" 2>/dev/null || echo 0)" -ge 2 ] && break
    sleep 0.1
  done
  kill -"$signal" "$pid"
  wait "$pid"
  rc=$?
  cat "$work/$signal.log"
  [ "$rc" -eq 3 ] || { echo "SIG$signal: exit status $rc, expected 3"; exit 1; }
  grep -q '"interrupted": *true' "$run/summary.json" || { echo "SIG$signal: summary not interrupted"; exit 1; }
  ls "$run"/checkpoints/* >/dev/null 2>&1 || { echo "SIG$signal: no checkpoint"; exit 1; }
done
echo "both signals: checkpoint written, exit status 3"
