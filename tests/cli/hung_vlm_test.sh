#!/bin/sh
# A VLM server that accepts connections and never answers must not hold a run: Ctrl-C ends it
# within delivery.stop_drain_s plus the checkpoint, with status 3 (read timeout 100 s, drain
# timeout 120 s, so a run that waited for the server would take minutes), and a second Ctrl-C a
# second or more after the first exits at once with status 130.
#   hung_vlm_test.sh LAGEA WORK_DIR
set -u
lagea=$1
work=$2
rm -rf "$work" && mkdir -p "$work"
python3 - "$work/port" <<'PY' &
import socket, sys
s = socket.socket()
s.bind(("127.0.0.1", 0))
s.listen(64)
open(sys.argv[1], "w").write(str(s.getsockname()[1]))
held = []
while True:
    held.append(s.accept()[0])  # read nothing, answer nothing
PY
server=$!
trap 'kill $server 2>/dev/null' EXIT
for _ in $(seq 1 100); do [ -s "$work/port" ] && break; sleep 0.1; done
url="http://127.0.0.1:$(cat "$work/port")/v1"

# Starts a lagea run against the server and waits until episode 0 is logged (its reflection is
# then in flight, and the end of episode 1 waits for it).
start_run() {
  run="$work/run-$1"
  shift
  "$lagea" train --task fetch-reach --method lagea --steps 100000 --set train.warmup=100 \
    --set "feedback.vlm=openai:$url" --set feedback.http.read_timeout_s=100 "$@" \
    --run-dir "$run" >"$run.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 1200); do
    [ -f "$run/metrics.csv" ] && [ "$(wc -l <"$run/metrics.csv")" -ge 2 ] && sleep 2 && return 0
    sleep 0.1
  done
  echo "no metrics row in 120 s"; cat "$run.log"; exit 1
}

# Sends SIGINT, waits for the run to end and checks its status ($1) and how long it took after
# the signal (at most $2 seconds).
interrupt() {
  begin=$(date +%s)
  kill -INT "$pid"
  wait "$pid"
  rc=$?
  took=$(($(date +%s) - begin))
  echo "Ctrl-C: status $rc after $took s"
  [ "$rc" -eq "$1" ] || { cat "$run.log"; exit 1; }
  [ "$took" -le "$2" ] || { echo "waited for the hung server"; exit 1; }
}

start_run once
interrupt 3 60
[ -f "$run/checkpoints/latest.ckpt" ] || { echo "no checkpoint"; exit 1; }

start_run twice --set delivery.stop_drain_s=100
kill -INT "$pid"
sleep 1.5
interrupt 130 10
echo "hung vlm: ok"
