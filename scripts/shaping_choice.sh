#!/usr/bin/env bash
# The measurement behind two lagea defaults (docs/shaping.md "Measured defaults"): relay RL on or
# off (relay.enabled) and the reference's rho scaling on or off (rho.reference_scaling). Trains
# lagea in the four combinations on each task (fixed goal, one seed), two runs at a time, and
# prints per run: training episodes with any success, final and best eval success, the spread of
# the shaping term the critic sees (shaping_std, mean |shaping_mean|), the saturated fraction of
# phi's tanh arguments, and env-steps/s.
#   bash scripts/shaping_choice.sh OUT_DIR [STEPS] [SEED] [TASK...]  (default 30000, 1, reach drawer-open)
# Runs go to OUT_DIR/<task>-relay<0|1>-scaling<0|1>; a finished run is reused, not retrained.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: shaping_choice.sh OUT_DIR [STEPS] [SEED] [TASK...]}
steps=${2:-30000}
seed=${3:-1}
tasks=("${@:4}")
[ ${#tasks[@]} -eq 0 ] && tasks=(reach drawer-open)
lagea=${LAGEA:-./build/lagea}
mkdir -p "$out"

train() {  # task relay scaling
  local run="$out/$1-relay$2-scaling$3"
  [ -f "$run/summary.json" ] && return 0
  rm -rf "$run"
  nice -n 10 "$lagea" train --task "$1" --variant fixed --method lagea --seed "$seed" \
    --steps "$steps" --set eval.every=10000 --set shaping.relay.enabled="$([ "$2" = 1 ] && echo true || echo false)" \
    --set shaping.rho.reference_scaling="$([ "$3" = 1 ] && echo true || echo false)" \
    --run-dir "$run" >"$run.log" 2>&1 || { echo "run failed, see $run.log" >&2; return 1; }
}

for task in "${tasks[@]}"; do
  for relay in 0 1; do
    train "$task" "$relay" 0 & train "$task" "$relay" 1 & wait
  done
done

python3 - "$out" "${tasks[@]}" <<'PY'
import csv, json, math, os, sys
out, tasks = sys.argv[1], sys.argv[2:]
def num(v):
    try: return float(v)
    except ValueError: return math.nan
def mean(xs):
    xs = [x for x in xs if not math.isnan(x)]
    return sum(xs) / len(xs) if xs else math.nan
print("| task | relay | ref. scaling | train episodes with a success | final eval | best eval "
      "| shaping_std | mean abs(shaping_mean) | phi_saturated | env-steps/s |")
print("|---|---|---|---|---|---|---|---|---|---|")
for task in tasks:
    for relay in (0, 1):
        for scaling in (0, 1):
            run = os.path.join(out, f"{task}-relay{relay}-scaling{scaling}")
            rows = list(csv.DictReader(open(os.path.join(run, "metrics.csv"))))
            summary = json.load(open(os.path.join(run, "summary.json")))
            hits = sum(num(r["success_any"]) > 0 for r in rows)
            upd = [r for r in rows if not math.isnan(num(r.get("shaping_std", "nan")))]
            print(f"| {task} | {'on' if relay else 'off'} | {'on' if scaling else 'off'} "
                  f"| {hits}/{len(rows)} | {summary['eval_success']:.0%} "
                  f"| {summary['best_eval_success']:.0%} "
                  f"| {mean([num(r['shaping_std']) for r in upd]):.4f} "
                  f"| {mean([abs(num(r['shaping_mean'])) for r in upd]):.4f} "
                  f"| {mean([num(r['phi_saturated']) for r in upd]):.2f} "
                  f"| {summary['steps_per_s']:.0f} |")
PY
