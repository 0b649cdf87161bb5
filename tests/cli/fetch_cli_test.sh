#!/bin/sh
# Fetch through the CLI: `lagea tasks` lists both families (Reach's observation is 13-D), an
# expert rollout of every Fetch task runs, a goal-image contact sheet of the family is written,
# and a short lagea training on PickAndPlace (random goals) reflects on its Fetch episodes.
set -eu
lagea=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir"
"$lagea" tasks --json | tail -1 >"$dir/tasks.json"
python3 - "$dir/tasks.json" <<'PY'
import json, sys
tasks = {t["name"]: t for t in json.load(open(sys.argv[1]))["tasks"]}
assert {t["family"] for t in tasks.values()} == {"metaworld", "fetch"}, tasks.keys()
assert tasks["FetchReach-v4"]["obs_dim"] == 13 and tasks["FetchPush-v4"]["obs_dim"] == 28
assert tasks["FetchSlide-v4"]["horizon"] == 50 and tasks["FetchSlide-v4"]["substeps"] == 20
PY
for task in fetch-reach fetch-push fetch-pick-and-place; do
  "$lagea" rollout --task "$task" --policy expert --episodes 3 --seed 100 --json | tail -1 |
    python3 -c 'import json,sys; j=json.load(sys.stdin); assert j["success_final"] > 0.6, j'
done
"$lagea" goal-image --task fetch --size 32x32 --out "$dir/goals.png" --json | tail -1 |
  python3 -c 'import json,sys; j=json.load(sys.stdin); assert len(j["images"]) == 8, j'
"$lagea" train --task FetchPickAndPlace --variant random --method lagea --steps 300 \
  --set train.warmup=100 --set eval.every=300 --run-dir "$dir/run" >"$dir/train.log" 2>&1
python3 - "$dir/run/feedback.jsonl" <<'PY'
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
assert len(rows) >= 5 and all(r["task"] == "FetchPickAndPlace-v4" for r in rows), rows[:1]
assert all(r["reflection"]["key_frame_indices"][-1] < 50 for r in rows if r["ok"])
PY
echo "fetch cli: ok"
