#!/bin/sh
# fit-encoder through the CLI: a tiny fit on reach writes the module and its metadata;
# probe-encoder (writing its similarity curves) and a short training load it as fitted:FILE,
# each saying on stderr what it is;
# training seeds that overlap the probe's are refused and nothing is written.
set -eu
lagea=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir"
"$lagea" fit-encoder --task reach --size 48 --episodes 2 --steps 5 --probe-episodes 1 \
  --threads 1 --out "$dir/enc.pt" --json >"$dir/fit.log" 2>&1
tail -1 "$dir/fit.log" | python3 -c '
import json, sys
j = json.load(sys.stdin)
assert j["tasks"] == ["reach-v2"] and len(j["probe"]) == 1, j'
python3 - "$dir/enc.pt.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
assert "not a pretrained LIV" in m["what"], m["what"]
assert m["train_seeds"] == [1000, 1001] and m["probe_seeds"] == [0, 0], m
assert m["preprocess"] == {"crop": "none", "size": 48, "normalise": "clip"}, m["preprocess"]
assert len(m["losses"]) == 5 and "steps = 5" in m["config"], m
PY
"$lagea" probe-encoder --task reach --episodes 1 --image-encoder "fitted:$dir/enc.pt" \
  --curves "$dir/curves.csv" >"$dir/probe.log" 2>&1
python3 - "$dir/curves.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 2 * 501, len(rows)  # an expert and a random episode, reset + 500 steps each
assert {r["policy"] for r in rows} == {"expert", "random"}, rows[0]
assert any(r["success"] == "1" for r in rows if r["policy"] == "expert")
PY
if "$lagea" probe-encoder --task reach --episodes 1 --curves "$dir/no/such/dir/c.csv" \
  >"$dir/bad.log" 2>&1; then
  echo "an unwritable --curves path was accepted" >&2
  exit 1
fi
grep -q "c.csv" "$dir/bad.log"
grep -q "fitted:$dir/enc.pt: in-domain image encoder fitted on scripted-expert videos" "$dir/probe.log"
grep -q "held-out seeds 0..0" "$dir/probe.log"
"$lagea" train --task reach --method furl --steps 300 --set train.warmup=100 \
  --set eval.every=300 --set image_encoder.spec="fitted:$dir/enc.pt" --run-dir "$dir/run" \
  >"$dir/train.log" 2>&1
grep -q "not a pretrained LIV" "$dir/train.log"
test -f "$dir/run/summary.json"
if "$lagea" fit-encoder --task reach --seed 1 --steps 1 --out "$dir/x.pt" 2>"$dir/err.log"; then
  echo "overlapping seeds were accepted" >&2
  exit 1
fi
grep -q "overlap the held-out probe seeds" "$dir/err.log"
test ! -e "$dir/x.pt"
echo "fit-encoder CLI: ok"
