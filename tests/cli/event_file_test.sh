#!/bin/sh
# A run's TensorBoard event files read back by an independent parser (read_events.py: Debian's
# protoc compiles the same tensorboard.proto for Debian's python3-protobuf): a short LaGEA run
# (built-in critic), then --resume to more steps, whose events go on in a second file with no
# (tag, step) in both; the closing evaluation of the first session came after its checkpoint,
# so it is gone from eval.csv and from the events alike.
#   event_file_test.sh LAGEA PYTHON PROTOC PROTO_DIR WORK_DIR
set -eu
lagea=$1 python=$2 protoc=$3 proto_dir=$4 work=$5
here=$(dirname "$0")
rm -rf "$work"
mkdir -p "$work"
"$protoc" --proto_path="$proto_dir" --python_out="$work" tensorboard.proto
run="$work/run"
train() {
  "$lagea" train "$@" >"$work/train.log" 2>&1 || { cat "$work/train.log"; exit 1; }
}
# evaluations at 400, 800, 1200 and the closing one at 1500; episodes 0-2 end at 500, 1000, 1500;
# a card every 2 episodes: episode 0's, when its reflection enters its rows as episode 1 ends
# (and episode 2's after the resume, as episode 3 ends)
train --task reach --variant fixed --method lagea --seed 0 --steps 1500 \
  --set train.warmup=500 --set eval.every=400 --set cards.every=2 --run-dir "$run"
"$python" "$here/read_events.py" "$work" "$run" 1
[ "$(ls "$run/cards")" = episode_0.png ] || { ls "$run/cards"; echo "cards: not episode 0's alone"; exit 1; }
train --resume "$run" --steps 2000
"$python" "$here/read_events.py" "$work" "$run" 2

# the figures: PNG sizes read from their headers, the SVG's and card's text looked for
png_size() { "$python" -c 'import struct,sys; print("%dx%d" % struct.unpack(">II", open(sys.argv[1],"rb").read()[16:24]))' "$1"; }
[ "$(png_size "$run/curves.png")" = 1400x1660 ] || { echo "curves.png is $(png_size "$run/curves.png")"; exit 1; }
for text in "Alignment losses" "eval, any step" "Task progress" "ρ"; do
  grep -q "$text" "$run/curves.svg" || { echo "curves.svg has no '$text'"; exit 1; }
done
[ -f "$run/cards/episode_2.png" ] || { ls "$run/cards"; echo "the resumed run drew no card"; exit 1; }
"$lagea" episode-card "$run" --episode 1 --out "$work/card.png" >"$work/card.log" 2>&1 ||
  { cat "$work/card.log"; exit 1; }
[ "$(png_size "$work/card.png")" = 1600x1150 ] || { echo "card is $(png_size "$work/card.png")"; exit 1; }
"$lagea" episode-card "$run" --episode 9 2>"$work/card.err" && { echo "episode 9 drawn"; exit 1; }
grep -q "has no episode 9 (it holds episodes 0 to 3)" "$work/card.err" || { cat "$work/card.err"; exit 1; }
echo "figures: curves.png/.svg, training's cards of episodes 0 and 2, episode-card of episode 1"
