#!/usr/bin/env bash
# Refactors keep behaviour: record short runs' metrics.csv/eval.csv with one binary, then compare
# the same runs of another binary against them.
#   bash scripts/behaviour_check.sh record DIR    # before the change
#   bash scripts/behaviour_check.sh compare DIR   # after it: exit 1 on any difference
# Runs: sac, furl and lagea on reach and drawer-open (fixed goal), seed 0, 3,000 steps with a
# 1,000-step warm-up, evaluated every 1,500 steps; and furl on drawer-close, seed 1, 4,000 steps
# with relay stopping for good after its first positive frame (episode 6, at step 3,000), so the
# run goes on past relay's end. Compared: every value of every column except
# the wall-clock ones (sps, wall_s, the time_* stage breakdown), as printed text. A column only
# the recorded run has must be empty or NaN in every row there (a method that stopped declaring a
# column it never reported); a column only the new run has must be 0 in every row (a new counter
# that never counted).
# LAGEA=path picks the binary (default ./build/lagea).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:?usage: behaviour_check.sh record|compare DIR}
dir=${2:?usage: behaviour_check.sh record|compare DIR}
lagea=${LAGEA:-./build/lagea}
case "$mode" in record | compare) ;; *) echo "unknown mode '$mode' (record|compare)" >&2; exit 2 ;; esac

runs_root="$dir/$mode"
rm -rf "$runs_root"
mkdir -p "$runs_root"
status=0
# name, then `lagea train` flags
runs=()
for task in reach drawer-open; do
  for method in sac furl lagea; do
    runs+=("$task-$method --task $task --method $method --seed 0 --steps 3000")
  done
done
runs+=("drawer-close-furl-relay-stops --task drawer-close --method furl --seed 1 --steps 4000 \
  --set shaping.relay.stop_after_positive=1")
for spec in "${runs[@]}"; do
  read -r -a words <<<"$spec"
  name=${words[0]}
  run="$runs_root/$name"
  echo "== $mode: $name"
  "$lagea" train --variant fixed "${words[@]:1}" --set train.warmup=1000 --set eval.every=1500 \
    --run-dir "$run" >"$run.log" 2>&1 || { echo "run failed, see $run.log" >&2; exit 1; }
  [ "$mode" = record ] && continue
  for csv in metrics.csv eval.csv; do
    python3 - "$dir/record/$name/$csv" "$run/$csv" <<'PY' || status=1
import csv, math, sys
old_path, new_path = sys.argv[1], sys.argv[2]
old, new = list(csv.DictReader(open(old_path))), list(csv.DictReader(open(new_path)))
def clock(c): return c in ("sps", "wall_s") or c.startswith("time_")
def empty(v): return v == "" or v.lower() == "nan"
problems = []
if len(old) != len(new): problems.append(f"{len(old)} rows recorded, {len(new)} now")
old_cols = list(old[0].keys()) if old else []
new_cols = list(new[0].keys()) if new else []
added = [c for c in new_cols if c not in old_cols and not clock(c)]
for c in added:  # a new counter that stayed zero (e.g. diverged) changes no behaviour
    if not all(r[c] in ("0", "0.0") for r in new): problems.append(f"new column '{c}' with values")
for c in old_cols:
    if c in new_cols or clock(c): continue
    if not all(empty(r[c]) for r in old): problems.append(f"column '{c}' with values is gone")
for i, (a, b) in enumerate(zip(old, new)):
    for c in new_cols:
        if clock(c) or c not in a: continue
        if a[c] != b[c]: problems.append(f"row {i} column '{c}': {a[c]} recorded, {b[c]} now")
name = new_path.split("/")[-2] + "/" + new_path.split("/")[-1]
if problems:
    print(f"DIFFERENT {name}: " + "; ".join(problems[:8]))
    sys.exit(1)
dropped = [c for c in old_cols if c not in new_cols]
extra = (f"; dropped all-empty: {', '.join(dropped)}" if dropped else "") + (f"; added all-zero: {', '.join(added)}" if added else "")
print(f"same      {name} ({len(new)} rows{extra})")
PY
  done
done
[ "$mode" = record ] && echo "recorded in $runs_root" && exit 0
[ $status -eq 0 ] && echo "behaviour unchanged" || echo "behaviour CHANGED" >&2
exit $status
