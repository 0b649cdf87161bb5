#!/usr/bin/env bash
# Training throughput in env-steps/s of plain SAC and of the full LaGEA loop (render, encode,
# feedback, shaping and head updates, SAC update) on the same task, measured in one run.
# The timed part is after a short warm-up, so both numbers are dominated by the update phase.
#   bash scripts/throughput.sh [TASK] [STEPS] [TRAIN FLAGS...]   (default: reach, 6000 steps)
# Extra flags go to both `lagea train` runs, e.g. --set train.overlap_heads=false.
set -euo pipefail
cd "$(dirname "$0")/.."
task=${1:-reach}
steps=${2:-6000}
extra=("${@:3}")
lagea=${LAGEA:-./build/lagea}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for method in sac lagea; do
  "$lagea" train --task "$task" --variant fixed --method "$method" --steps "$steps" \
    --set train.warmup=1000 --set eval.every=1000000 --set train.checkpoint_every=1000000 \
    --run-dir "$out/$method" "${extra[@]}" >/dev/null
  # metrics.csv: sps per episode; the episodes after warm-up are the update phase
  python3 - "$out/$method/metrics.csv" "$method" <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
updating = [float(r["sps"]) for r in rows if r["critic_loss"] not in ("", "nan")]
print(f"{sys.argv[2]:6s} {sum(updating) / len(updating):7.1f} env-steps/s "
      f"(mean over {len(updating)} episodes with updates)")
EOF
done
