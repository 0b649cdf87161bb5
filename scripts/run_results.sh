#!/usr/bin/env bash
# Long runs' small result files into the repository, and the report over all of them there.
# Each RUN_DIR's eval.csv, summary.json, config.toml and where.jsonl (those it has) go to
# DEST/<RUN_DIR's name>/; checkpoints, logs and event files stay behind (they are large and
# machine-specific). Then `lagea report DEST` rewrites DEST/report/: report.md and its figures
# (the self-contained HTML is left out: it repeats the figures). Without RUN_DIRs it only
# rewrites the report from what DEST holds; with --check it changes nothing and exits 1 when
# DEST/report/report.md is not the report of what DEST holds (a test runs it on the paper row).
#   bash scripts/run_results.sh DEST [RUN_DIR...]
#   bash scripts/run_results.sh --check DEST
#   e.g. bash scripts/run_results.sh docs/results/paper-row /work/runs/paper-row/*
# A run still in progress is copied as it stands: its eval.csv so far, and the summary.json of
# its last finished or interrupted session (the report shows it as unfinished).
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
  [[ -f $run/summary.json && -f $run/eval.csv ]] ||
    { echo "'$run' is not a run directory with results (no summary.json or eval.csv)" >&2; exit 2; }
done
for run in "$@"; do
  into="$dest/$(basename "$run")"
  mkdir -p "$into"
  for f in eval.csv summary.json config.toml where.jsonl; do
    [[ -f $run/$f ]] && cp "$run/$f" "$into/$f"
  done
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
