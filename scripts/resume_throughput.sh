#!/usr/bin/env bash
# Training throughput past where throughput.sh's 6,000 fresh steps reach: a copy of a run that has
# a checkpoint (e.g. one past its first successes, with FuRL's positive store filled and relay
# stopped) resumed for STEPS more env steps by each binary, ROUNDS times, alternating. Prints
# env-steps/s and where the resumed part's time went (summary.json's ms per step; evaluation and
# checkpoint writes left out), and whether every binary logged the same numbers (metrics.csv
# without its wall-clock columns).
#   LAGEAS="OLD/lagea ./build/lagea" bash scripts/resume_throughput.sh RUN_DIR [STEPS] [ROUNDS]
# (default: ./build/lagea, 3000 steps, 2 rounds). RUN_DIR is only read; each copy goes to a
# temporary directory (a 1M-step run's checkpoint is a few GB) and is removed after.
set -euo pipefail
cd "$(dirname "$0")/.."
run=${1:?usage: resume_throughput.sh RUN_DIR [STEPS] [ROUNDS]}
steps=${2:-3000}
rounds=${3:-2}
read -r -a binaries <<<"${LAGEAS:-./build/lagea}"
[[ -f $run/checkpoints/latest.ckpt ]] || { echo "no checkpoint in '$run'" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the checkpoint's step, as this tree's `lagea eval` reports it (a checkpoint is replaced whole, so
# a live run's can be read)
done_steps=$(./build/lagea eval --run "$run" --episodes 1 --json | tail -1 |
  python3 -c 'import json, sys; print(json.load(sys.stdin)["step"])')
to=$((done_steps + steps))
echo "== $run resumed to step $to, $(date -u +%F), $(nproc) cores; load before: $(cut -d' ' -f1 /proc/loadavg)"
for round in $(seq "$rounds"); do
  for i in "${!binaries[@]}"; do
    rm -rf "$work/run"
    cp -r "$run" "$work/run"
    "${binaries[$i]}" train --resume "$work/run" --steps "$to" >/dev/null
    cp "$work/run/summary.json" "$work/summary-$i-$round.json"
    cp "$work/run/metrics.csv" "$work/metrics-$i-$round.csv"
  done
done
python3 - "$work" "$rounds" "${binaries[@]}" <<'EOF'
import csv, json, sys
work, rounds, binaries = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
main = ["act", "physics", "render", "encode", "store", "sample", "reward", "sac", "wait_heads"]
side = ["heads", "plain_sac"]
def numbers(path):
    rows = list(csv.reader(open(path)))
    keep = [i for i, k in enumerate(rows[0]) if not (k.startswith("time_") or k in ("sps", "wall_s"))]
    return [[r[i] for i in keep] for r in rows]
first = None
for i, binary in enumerate(binaries):
    for r in range(1, rounds + 1):
        s = json.load(open(f"{work}/summary-{i}-{r}.json"))
        ms = s["ms_per_step"]
        step_ms = sum(v for k, v in ms.items() if k not in side + ["eval", "checkpoint"])
        print(f"{binary} (round {r}, from step {s['resumed_from']}): {1000 / step_ms:.1f} env-steps/s")
        print("  main ms: " + " ".join(f"{k} {ms.get(k, 0):.2f}" for k in main))
        print("  side ms: " + " ".join(f"{k} {ms.get(k, 0):.2f}" for k in side))
        n = numbers(f"{work}/metrics-{i}-{r}.csv")
        first = first or n
        print("  numbers: " + ("same as the first run" if n == first else "DIFFER from the first run"))
EOF
