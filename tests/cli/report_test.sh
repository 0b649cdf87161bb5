#!/bin/sh
# `lagea report` on real tiny runs: a sweep of sac and lagea on reach, two seeds of 600 steps
# (all warm-up, evaluated every 100), then the report of its directory. Checks that the sweep's
# results.md is the report's table part, that every section is there with the runs' provenance
# (lagea's feedback from the built-in critic, the machine), the convergence table has a row per
# run with its six evaluations, and that report.html carries its five figures inside it (the
# learning curves twice: final-step and any-step success).
set -eu
lagea=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir"
small="--set frames.size=16 --set image_encoder.pixels.preprocess.size=8 --set text_encoder.hash.dim=192"
# shellcheck disable=SC2086
"$lagea" sweep --methods sac,lagea --tasks reach --seeds 1,2 --steps 600 --set eval.every=100 \
  $small --out "$dir/sweep" >"$dir/sweep.log" 2>&1 || { cat "$dir/sweep.log"; exit 1; }
test -s "$dir/sweep/report/report.html"  # the sweep writes the report too
"$lagea" report "$dir/sweep" --out "$dir/report" --bootstrap-reps 500 --json | tail -1 |
  python3 -c 'import json,sys; j=json.load(sys.stdin); assert j["runs"] == 4, j'
python3 - "$dir/sweep/results.md" "$dir/report/report.md" "$dir/report/report.html" "$(hostname)" <<'PY'
import sys
results, md, html = (open(p).read() for p in sys.argv[1:4])
host = sys.argv[4]
for line in results.splitlines():  # results.md is the report's table part
    assert line in md, line
assert "| Task | sac | lagea |" in results and "| Average | " in results, results
assert "Final-step success (the paper's and FuRL's protocol) (%)" in results, results
assert "Any-step success (Meta-World's own protocol) (%)" in results, results
assert "4 of 4 runs finished" in results, results
for section in ["## What produced the numbers", "## IQM and mean over all task × seed runs",
                "## Probability of improvement", "## Performance profiles", "## Learning curves",
                "## Steps and wall-clock to convergence"]:
    assert section in md, section
assert "| lagea | built-in critic: reads simulator state (oracle feedback, not a VLM) | pixels | hash | 600 |" in md, md
assert "| sac | none (the method takes none) | none (no frames) | none | 600 |" in md, md
assert "| eval.every=100 frames.size=16 " in md, md  # the sweep's --set overrides
assert "Measured on: " + host + " (" in md, md  # with the CPU (where.jsonl)
assert "not recorded" not in md, md  # each session's build commit (where.jsonl)
for method in ["sac", "lagea"]:
    for seed in ["1", "2"]:
        assert f"| reach | {method} | {seed} | 6 | " in md, (method, seed)
assert "| P(row > column) | sac | lagea |" in md, md
assert html.count("data:image/png;base64,") == 5 and 'src="figures/' not in html
PY
for f in aggregates improvement profiles learning_curves learning_curves_any_step; do
  test -s "$dir/report/figures/$f.png"
done
echo "report test passed: $dir/report/report.html"
