#!/usr/bin/env bash
# The main job on the built-in defaults (README command 1 runs it after building).
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p runs
./build/lagea render --scene scenes/metaworld/reach.xml --camera corner2 --size 256x256 \
  --out runs/reach_corner2.png
