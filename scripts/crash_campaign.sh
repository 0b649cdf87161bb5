#!/usr/bin/env bash
# Crash campaign: `kill -9` a short `lagea train` at seeded random moments, resume it to the end
# with --resume, and compare the result with an uninterrupted run of the same seed
# (tests/cli/compare_runs.py: eval.csv, metrics.csv and summary.json without the clock columns
# and fields). Trials alternate sac and lagea and cycle through three kinds of moment:
#   random      a delay drawn from [0, 0.9 x the uninterrupted run's wall time)
#   early       the moment a file drawn from those a run creates before its first checkpoint
#               is created: .lock, config.toml.tmp (no config.toml yet: the trial starts the run
#               again), metrics.csv or where.jsonl (--resume restarts it from step 0)
#   checkpoint  a delay drawn as for random, then the next moment a checkpoint is being written
#               (checkpoints/latest.ckpt.tmp exists)
# A trial whose run ends before its moment (a less loaded machine than the reference's) is run
# again with the delay halved, twice at most. Each trial prints what happened; the last line is
# "K/N identical". Exit 1 unless all are.
#   bash scripts/crash_campaign.sh [--trials N] [--steps S] [--seed K] [--work DIR]
#                                  [--set key=value ...]
# --trials 20, --steps 2000 (warm-up 500, a checkpoint every 500 steps, an evaluation every
# 1,000), --seed 1 (the runs' seed and the delays' generator), --work a fresh temporary folder;
# --set adds config values to every run (the CTest test's tiny networks). LAGEA=path picks the
# binary (default ./build/lagea).
set -uo pipefail
cd "$(dirname "$0")/.."
lagea=${LAGEA:-$PWD/build/lagea}
compare=$PWD/tests/cli/compare_runs.py
watch=$PWD/scripts/crash_watch.py
trials=20 steps=2000 seed=1 work=""
sets=(--set train.warmup=500 --set train.checkpoint_every=500 --set eval.every=1000)
while [ $# -gt 0 ]; do
  case "$1" in
    --trials) trials=$2 ;;
    --steps) steps=$2 ;;
    --seed) seed=$2 ;;
    --work) work=$2 ;;
    --set) sets+=(--set "$2") ;;
    *) echo "crash_campaign.sh: unknown argument '$1' (see the script's header)" >&2; exit 2 ;;
  esac
  shift 2
done
[ -n "$work" ] || work=$(mktemp -d /tmp/lagea_crash.XXXXXX)
rm -rf "$work" && mkdir -p "$work" || exit 2
methods=(sac lagea)
kinds=(random early checkpoint)

now() { date +%s.%N; }
elapsed() { python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.2f}')" "$1" "$2"; }
# draw SEED MAX: a delay in [0, MAX) seconds; pick SEED NAME...: one of the names; each from a
# generator seeded by SEED alone
draw() { python3 -c "import random, sys; print(f'{random.Random(sys.argv[1]).uniform(0, float(sys.argv[2])):.3f}')" "$@"; }
pick() { python3 -c "import random, sys; print(random.Random(sys.argv[1]).choice(sys.argv[2:]))" "$@"; }
# run_command METHOD RUN_DIR: the campaign's run as the array `cmd`
run_command() {
  cmd=("$lagea" train --task reach --variant fixed --method "$1" --seed "$seed" --steps "$steps"
    "${sets[@]}" --run-dir "$2")
}

# The uninterrupted runs, timed.
declare -A total
for method in "${methods[@]}"; do
  run="$work/reference-$method"
  run_command "$method" "$run"
  start=$(now)
  "${cmd[@]}" >"$run.log" 2>&1 || { echo "the uninterrupted $method run failed, see $run.log" >&2; exit 1; }
  total[$method]=$(elapsed "$start" "$(now)")
  echo "reference $method: ${total[$method]} s"
done

# kill_at KIND RUN TRIAL_SEED SCALE: runs the trial's run and kills it at the trial's moment
# (a drawn delay times SCALE, or a drawn file's creation); prints when
kill_at() {
  local kind=$1 run=$2 delay=0 file=-
  case "$kind" in
    early) file="$run/$(pick "$3" .lock config.toml.tmp metrics.csv where.jsonl)" ;;
    *) delay=$(draw "$3" "$(python3 -c "print($4 * 0.9 * ${total[$method]})")") ;;
  esac
  [ "$kind" = checkpoint ] && file="$run/checkpoints/latest.ckpt.tmp"
  mkdir -p "$run/checkpoints"  # the folders the killer watches, there before the run starts
  run_command "$method" "$run"
  python3 "$watch" "$delay" "$file" "$run.log" -- "${cmd[@]}"
}

# What the kill left: resume, restart (no checkpoint yet) or a rerun (no config.toml yet).
finish() {
  local method=$1 run=$2
  if [ -e "$run/checkpoints/latest.ckpt" ]; then
    echo -n "resumed (metrics.csv had $(($(wc -l <"$run/metrics.csv") - 1)) rows)"
    "$lagea" train --resume "$run" >>"$run.log" 2>&1
  elif [ -e "$run/config.toml" ]; then
    echo -n "restarted (no checkpoint yet)"
    "$lagea" train --resume "$run" >>"$run.log" 2>&1
  else
    echo -n "started again (no config.toml yet)"
    run_command "$method" "$run"
    "${cmd[@]}" >>"$run.log" 2>&1
  fi
}

same=0
for ((i = 0; i < trials; i++)); do
  method=${methods[i % 2]} kind=${kinds[i % 3]}
  run="$work/trial-$i-$method"
  # a run faster than the reference (a less loaded machine) may end first: again, sooner
  for scale in 1 0.5 0.25; do
    rm -rf "$run" "$run.log"
    moment=$(kill_at "$kind" "$run" "$seed-$i" "$scale")
    [[ "$moment" == finished* ]] || break
  done
  mid_write=$([ -e "$run/checkpoints/latest.ckpt.tmp" ] && echo ", during a checkpoint write" || true)
  if [[ "$moment" == finished* ]]; then
    outcome="not killed (it finished first)"
  else
    outcome="$(finish "$method" "$run")"
    rc=$?
    [ $rc -eq 0 ] || outcome="$outcome: FAILED (exit $rc, see $run.log)"
  fi
  if python3 "$compare" "$work/reference-$method" "$run" >"$run.compare" 2>&1; then
    verdict=identical
    same=$((same + 1))
  else
    verdict="DIFFERENT: $(tail -n 1 "$run.compare")"
  fi
  echo "trial $i: $method, $kind: $moment$mid_write; $outcome; $verdict"
done
echo "$same/$trials identical (runs in $work)"
[ "$same" -eq "$trials" ]
