#!/usr/bin/env bash
# Long runs' small result files into the repository, and the report over all of them there.
# Each RUN_DIR's eval.csv, summary.json, config.toml and where.jsonl (those it has) go to
# DEST/<RUN_DIR's name>/, and its metrics.csv (one row per episode, megabytes at 1M steps) as
# metrics-10k.csv: each column's mean over the episodes that end in each 10,000-step window
# (step: the window's end; episode: its last), and `lagea plot`'s curves.png of the run (success,
# return, reward terms, ρ and α, losses). Checkpoints, logs and event files stay behind
# (large and machine-specific). Then `lagea report DEST` rewrites DEST/report/: report.md and its figures
# (the self-contained HTML is left out: it repeats the figures). Without RUN_DIRs it only
# rewrites the report from what DEST holds; with --check it changes nothing and exits 1 when
# DEST/report/report.md is not the report of what DEST holds (a test runs it on the paper row).
#   bash scripts/run_results.sh DEST [RUN_DIR...]
#   bash scripts/run_results.sh --check DEST
#   e.g. bash scripts/run_results.sh docs/results/paper-row /work/runs/paper-row/*
# A run still in progress is copied as it stands: its eval.csv so far, its config.toml, and the
# summary.json of its last finished or interrupted session, which a run in its first session
# does not have yet (train writes it as a session ends). The report shows such a run as
# unfinished, with the step of its last evaluation.
# LAGEA=path/to/lagea overrides build/lagea.
set -euo pipefail
cd "$(dirname "$0")/.."
lagea=${LAGEA:-build/lagea}
check=false
if [[ ${1:-} == --check ]]; then check=true; shift; fi
dest=${1:?usage: run_results.sh [--check] DEST [RUN_DIR...]}
shift
$check && (($#)) && { echo "--check takes no RUN_DIR" >&2; exit 2; }
for run in "$@"; do
  [[ -f $run/eval.csv && ( -f $run/summary.json || -f $run/config.toml ) ]] ||
    { echo "'$run' is not a run directory with results (it needs eval.csv, and summary.json" \
        "or config.toml)" >&2; exit 2; }
done
for run in "$@"; do
  into="$dest/$(basename "$run")"
  mkdir -p "$into"
  for f in eval.csv summary.json config.toml where.jsonl; do
    [[ -f $run/$f ]] && cp "$run/$f" "$into/$f"
  done
  if [[ -f $run/metrics.csv ]]; then
    python3 - "$run/metrics.csv" "$into/metrics-10k.csv" <<'PY'
import csv, sys
window = 10000
rows = list(csv.DictReader(open(sys.argv[1])))
groups = {}
for r in rows:
    groups.setdefault((int(r["step"]) + window - 1) // window * window, []).append(r)
with open(sys.argv[2], "w", newline="") as out:
    w = csv.DictWriter(out, fieldnames=list(rows[0].keys()) if rows else ["step"])
    w.writeheader()
    for end, group in sorted(groups.items()):
        row = {"step": end, "episode": group[-1]["episode"]}
        for c in w.fieldnames:
            if c in row: continue
            values = [float(r[c]) for r in group if r[c] not in ("", "nan", "-nan")]
            row[c] = f"{sum(values) / len(values):.6g}" if values else ""
        w.writerow(row)
PY
    "$lagea" plot "$run" --out "$into/curves.png" >/dev/null
    rm -f "$into/curves.svg"  # the PNG is enough to look at; the SVG is twice its size
  fi
  echo "$run -> $into ($(($(wc -l <"$into/eval.csv") - 1)) evaluations)"
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$lagea" report "$dest" --out "$work/report" >/dev/null
if $check; then
  diff -u "$dest/report/report.md" "$work/report/report.md" >&2 ||
    { echo "$dest/report is stale: bash scripts/run_results.sh $dest" >&2; exit 1; }
  echo "$dest/report/report.md is the report of the runs in $dest"
  exit 0
fi
rm -rf "$dest/report"
mkdir -p "$dest/report"
cp -r "$work/report/report.md" "$work/report/figures" "$dest/report/"
echo "wrote $dest/report/report.md and its figures"
