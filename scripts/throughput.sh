#!/usr/bin/env bash
# Training throughput of plain SAC, FuRL and the full LaGEA loop on one task, measured in one run,
# with where each step's time goes (metrics.csv's time_* columns) and the arithmetic floor: the
# GEMM multiply-adds per env step the run did (summary.json) over the GEMM rate that
# bench/gemm_bench measures here and now, with both cores busy.
# Only episodes with updates count (the warm-up's are dropped), so the numbers are the update
# phase's, which is what a long run's wall time is made of.
#   bash scripts/throughput.sh [TASK] [STEPS] [TRAIN FLAGS...]   (default: reach, 6000 steps)
# Extra flags go to every `lagea train` run, e.g. --set train.overlap_heads=false; with
# --set sac.bf16_gemm=true the floor uses the bfloat16 layer's rate (BM_LinearBf16).
# METHODS="sac lagea" picks the methods (default: sac furl lagea).
set -euo pipefail
cd "$(dirname "$0")/.."
task=${1:-reach}
steps=${2:-6000}
extra=("${@:3}")
lagea=${LAGEA:-./build/lagea}
read -r -a methods <<<"${METHODS:-sac furl lagea}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "== $task, $steps steps (1000 warm-up), $(date -u +%F); load before: $(cut -d' ' -f1 /proc/loadavg)"
gemm=BM_Linear
[[ " ${extra[*]} " == *"sac.bf16_gemm=true"* ]] && gemm=BM_LinearBf16
./build/bench/gemm_bench --benchmark_format=json --benchmark_filter="$gemm/256" >"$out/gemm.json"
for method in "${methods[@]}"; do
  "$lagea" train --task "$task" --variant fixed --method "$method" --steps "$steps" \
    --set train.warmup=1000 --set eval.every=1000000 --set train.checkpoint_every=1000000 \
    --run-dir "$out/$method" "${extra[@]}" >/dev/null
done
python3 - "$out" "$gemm" "${methods[@]}" <<'EOF'
import csv, json, math, sys
out, gemm, methods = sys.argv[1], sys.argv[2], sys.argv[3:]
gmacs = json.load(open(f"{out}/gemm.json"))["benchmarks"][0]["GMAC/s"]
cores = 2
table = {}
for m in methods:
    rows = [r for r in csv.DictReader(open(f"{out}/{m}/metrics.csv"))
            if r["critic_loss"] not in ("", "nan")]
    cols = [c for c in rows[0] if c.startswith("time_")]
    mean = lambda c: sum(float(r[c]) for r in rows) / len(rows)
    # a binary from before the count (LAGEA=old, for an A/B) has no floor
    macs = json.load(open(f"{out}/{m}/summary.json")).get("gemm_multiply_adds_per_step", math.nan)
    floor_ms = macs / (gmacs * 1e9) * 1000 / cores
    table[m] = {"sps": mean("sps"), "episodes": len(rows), "macs": macs, "floor": floor_ms,
                **{c[5:-3]: mean(c) for c in cols}}
# the host as the runs recorded it (family and model: cloud hosts share model names, not speeds)
print("host:", json.loads(open(f"{out}/{methods[0]}/where.jsonl").readline())["cpu"])
print(f"GEMM rate ({gemm}: learn::mlp, one 256x256x256 layer, 1 thread): {gmacs:.1f} GMAC/s")
print(f"{'':24s}" + "".join(f"{m:>10s}" for m in methods))
def line(name, key, fmt="{:10.2f}"):
    print(f"{name:24s}" + "".join(fmt.format(table[m][key]) for m in methods))
line("env-steps/s", "sps", "{:10.1f}")
line("episodes measured", "episodes", "{:10d}")
print("ms per env step, main thread:")
main = ["act", "physics", "render", "encode", "record", "store", "sample", "reward", "sac",
        "wait_heads", "episode_end", "eval", "checkpoint"]
for k in main: line(f"  {k}", k)
for m in methods: table[m]["total"] = sum(table[m][k] for k in main)
line("  = sum", "total")
print("ms per env step, beside it on the side threads:")
for k in ["heads", "plain_sac"]: line(f"  {k}", k)
print("arithmetic:")
for m in methods: table[m]["gmacs"] = table[m]["macs"] / 1e6
line("  GEMM M multiply-adds", "gmacs", "{:10.0f}")
line(f"  floor ms ({cores} cores)", "floor")
for m in methods: table[m]["floor_sps"] = 1000 / table[m]["floor"]
line("  floor env-steps/s", "floor_sps", "{:10.0f}")
EOF
