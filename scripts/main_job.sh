#!/usr/bin/env bash
# The main job on the built-in defaults (README command 1 runs it after building): a short LaGEA
# training (method lagea) on reach with a fixed goal, using the weightless built-ins (state critic
# for the reflections, pixel image encoder, hashed text encoder). About five to six minutes on 2 cores.
# It leaves a run directory runs/reach__lagea__0__<time>/ with feedback.jsonl (one reflection per
# episode), metrics.csv (shaping statistics per episode), eval.csv, summary.json, a TensorBoard
# event file, curves.png/.svg, episodes.jsonl and the card of the last episode (cards/).
set -euo pipefail
cd "$(dirname "$0")/.."
lagea=${LAGEA:-./build/lagea}
mkdir -p runs
"$lagea" render --scene scenes/metaworld/reach.xml --camera corner2 --size 256x256 \
  --out runs/reach_corner2.png
# a shorter warm-up and denser evaluation than the paper's, so the curve has points in minutes
run="runs/reach__lagea__0__$(date +%Y%m%d-%H%M%S)"
"$lagea" train --task reach --variant fixed --method lagea --steps 25000 \
  --set train.warmup=5000 --set eval.every=5000 --run-dir "$run"
# what the feedback saw in the last episode (after training: a card costs it no throughput)
"$lagea" episode-card "$run"
