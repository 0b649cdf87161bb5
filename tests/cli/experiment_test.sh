#!/bin/sh
# `lagea experiment`: the repository's specs are listed; a tiny two-arm spec (plain SAC, SAC
# with small networks, on reach) runs through the sweep engine with --steps and --seeds
# overriding the spec, each arm a sweep of its own, then one report labels the runs by arm. A
# rerun trains nothing; a directory made by another version of the spec is refused.
set -eu
lagea=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir/specs"
"$lagea" experiment list --json | tail -1 |
  python3 -c 'import json,sys; j=json.load(sys.stdin); assert "mt10" in j["experiments"], j'
cat >"$dir/specs/tiny.toml" <<'TOML'
reproduces = "a test of the experiment runner"
description = "sac with two network sizes on reach"
tasks = ["reach"]
seeds = [1, 2, 3]
steps = 100000
sets = ["eval.every=100"]
[[arm]]
name = "plain"
method = "sac"
[[arm]]
name = "small-net"
method = "sac"
sets = ["sac.hidden=32"]
TOML
"$lagea" experiment --specs "$dir/specs" list | grep -q "^tiny .*a test of the experiment runner (6 runs"
run() { "$lagea" experiment run tiny --specs "$dir/specs" --steps 300 --seeds 1,2 --out "$dir/out" "$@"; }
# on a cluster each arm is a job array of its own (--dry-run prints their scripts, writes nothing)
run --launcher slurm --dry-run >"$dir/dry.log" 2>&1 || { cat "$dir/dry.log"; exit 1; }
test "$(grep -c '^#SBATCH --array=0-1' "$dir/dry.log")" -eq 2
grep -q "sweep --array-task .*/out/small-net" "$dir/dry.log"
test ! -e "$dir/out"
run >"$dir/run1.log" 2>&1 || { cat "$dir/run1.log"; exit 1; }
for arm in plain small-net; do
  grep -q "| reach | 0.0 (0.0) |" "$dir/out/$arm/results.md"
  test -f "$dir/out/$arm/reach__sac__2/summary.json"
  test ! -e "$dir/out/$arm/reach__sac__3"
done
grep -q "sac.hidden=32" "$dir/out/small-net/sweep.json"
grep -q "| plain | .* | eval.every=100 |$" "$dir/out/report/report.md"
grep -q "| small-net | .* | eval.every=100 sac.hidden=32 |$" "$dir/out/report/report.md"
md=$dir/out/report/report.md
grep -q "| Task | plain | small-net |" "$md"
grep -q "| small-net | none (the method takes none) | none (no frames) | none | 300 |" "$md"
grep -q "| reach | small-net | 2 | 3 | not converged | – |" "$md"
test "$(grep -c 'data:image/png;base64,' "$dir/out/report/report.html")" -ge 1
run >"$dir/run2.log" 2>&1
grep -q "2 runs, 2 finished before, 0 to train" "$dir/run2.log"
sed -i 's/sac.hidden=32/sac.hidden=64/' "$dir/specs/tiny.toml"
if run >"$dir/run3.log" 2>&1; then echo "a changed spec was not refused"; exit 1; fi
grep -q "was made by another version of its spec" "$dir/run3.log"
echo "experiment test passed: $md"
