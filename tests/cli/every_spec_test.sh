#!/bin/sh
# Every spec in experiments/ end to end at a tiny budget: one seed, one task (the spec's first),
# 150 steps, tiny networks. A spec that needs external models is first refused without its
# parameters, naming one; then it runs with every parameter pointing at a loopback
# OpenAI-compatible server (fake_openai_server.py: reflections under the request's own schema,
# embeddings), which sees each arm's model; on fetch-reach, whose 50-step episodes end within
# the budget (a Meta-World episode is 500 steps: no reflection would be asked for). Each experiment's report is built and checked: the
# viewpoint section and its zero-shot table, the any-step learning curves, the external models in
# the provenance; and an evaluation with a held-out camera runs the same episodes.
#   every_spec_test.sh LAGEA SPECS_DIR WORK_DIR
set -eu
lagea=$1
specs=$2
dir=$3
here=$(dirname "$0")
rm -rf "$dir" && mkdir -p "$dir"
python3 "$here/fake_openai_server.py" "$dir/port" "$dir/models.log" &
server=$!
trap 'kill $server 2>/dev/null' EXIT
for _ in $(seq 1 100); do [ -s "$dir/port" ] && break; sleep 0.1; done
url="http://127.0.0.1:$(cat "$dir/port")/v1"

# spec NAME -> its first task, then its parameters without a default (tomllib: Debian's 3.11)
spec_field() {
  python3 - "$specs/$1.toml" "$2" <<'PY'
import sys, tomllib
s = tomllib.load(open(sys.argv[1], "rb"))
tasks = s.get("tasks") or s["arm"][0]["tasks"]
needs = [n for n, p in s.get("params", {}).items() if "default" not in p]
print(tasks[0] if sys.argv[2] == "task" else " ".join(needs))
PY
}

tiny="--set eval.every=150 --set eval.episodes_random=1 --set train.warmup=100 --set frames.size=16
  --set image_encoder.pixels.preprocess.size=8 --set text_encoder.hash.dim=192 --set sac.hidden=32
  --set sac.batch_size=32 --set replay.capacity=4000 --set shaping.heads.hidden=32
  --set shaping.heads.out=16 --set shaping.ranking.store_capacity=2000
  --set shaping.ranking.sample=32 --set feedback.num_frames=4"
names=$(ls "$specs" | sed -n 's/\.toml$//p')
for name in $names; do
  task=$(spec_field "$name" task)
  params=""
  for p in $(spec_field "$name" needs); do params="$params --param $p=$url"; done
  [ -z "$params" ] || task=fetch-reach
  out="$dir/$name"
  # shellcheck disable=SC2086
  set -- experiment run "$name" --steps 150 --seeds 1 --tasks "$task" --jobs 2 --out "$out" $tiny
  if [ -n "$params" ]; then
    if "$lagea" "$@" >"$dir/$name.refused.log" 2>&1; then echo "$name ran without --param"; exit 1; fi
    grep -q "experiment $name needs --param .*=VALUE" "$dir/$name.refused.log"
    test ! -e "$out"
  fi
  # shellcheck disable=SC2086
  "$lagea" "$@" $params >"$dir/$name.log" 2>&1 || { tail -20 "$dir/$name.log"; exit 1; }
  md=$out/report/report.md
  grep -q "^## Learning curves" "$md"
  grep -q "learning_curves_any_step.png" "$md"
  grep -q "^## Steps and wall-clock to convergence" "$md"
  test "$(grep -c 'data:image/png;base64,' "$out/report/report.html")" -ge 5
  echo "$name: $(grep -c "| $task |" "$md") table rows of $task"
done

# the external models were asked, each under its own model name, and the report names them
for model in Qwen2.5-VL-3B-Instruct SmolVLM2-2.2B-Instruct InternVL2-2B Open-Qwen2VL; do
  grep -q "/chat/completions $model$" "$dir/models.log"
  grep -q "$model" "$dir/vlm-backbones/report/report.md"
done
grep -q "/embeddings" "$dir/models.log"
# and their reflections reached the runs, each saying which server and model wrote it
grep -q '"source":"openai:'"$url"'","model":"SmolVLM2-2.2B-Instruct"' \
  "$dir/vlm-backbones/smolvlm2/fetch-reach__lagea__1/feedback.jsonl"
grep -q "| gpt2 | .*openai:$url" "$dir/text-encoders/report/report.md"
# the viewpoint report: one arm per camera, the zero-shot table, and why
md=$dir/viewpoints/report/report.md
grep -q "^## Viewpoint robustness" "$md"
grep -q "| Task | corner2 (trained) | topview (zero-shot) | corner (zero-shot) | corner3 (zero-shot) |" "$md"
grep -q "acts on the task's state vector, never on pixels" "$md"
grep -q "frames.camera=topview" "$md"
# an evaluation "at" a held-out camera runs the same episodes as at the trained one
run=$dir/viewpoints/corner2/$(spec_field viewpoints task)__lagea__1
for camera in corner2 topview; do
  "$lagea" eval --run "$run" --camera "$camera" --json | tail -1 |
    python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["success"], j["return"])' \
      >"$dir/eval_$camera.txt"
done
cmp "$dir/eval_corner2.txt" "$dir/eval_topview.txt"
# wall-clock: both arms' variants, the convergence section's runs
grep -q "observable:lagea" "$dir/wall-clock/report/report.md"
grep -q "hidden:furl" "$dir/wall-clock/report/report.md"
echo "every spec ran:" $names
