"""Whether two run directories hold the same training: eval.csv, metrics.csv and summary.json
equal except the wall-clock columns (wall_s, sps, the time_* stage breakdown) and summary.json's
run_dir, resumed_from, wall_s, steps_per_s, ms_per_step and gemm_multiply_adds_per_step (where and
how fast it ran, and what one session of a resumed run did).
   compare_runs.py RUN_A RUN_B   exit 0 when equal, else 1 naming the first difference"""
import csv
import json
import sys

CLOCK_COLUMNS = {"wall_s", "sps"}
SUMMARY_SKIPPED = {"run_dir", "resumed_from", "wall_s", "steps_per_s", "ms_per_step",
                   "gemm_multiply_adds_per_step"}


def clock(name):
    return name in CLOCK_COLUMNS or name.startswith("time_")


def csv_rows(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    keep = [i for i, name in enumerate(rows[0]) if not clock(name)]
    return [[row[i] for i in keep] for row in rows]


def summary(path):
    with open(path) as f:
        return {k: v for k, v in json.load(f).items() if k not in SUMMARY_SKIPPED}


def main(a, b):
    for name in ("eval.csv", "metrics.csv"):
        rows_a, rows_b = csv_rows(f"{a}/{name}"), csv_rows(f"{b}/{name}")
        if rows_a != rows_b:
            diff = next(i for i, (x, y) in enumerate(zip(rows_a + [[]], rows_b + [[]])) if x != y)
            print(f"{name} differs at line {diff + 1}: {rows_a[diff:diff + 1]} vs {rows_b[diff:diff + 1]}")
            return 1
        print(f"  {name}: {len(rows_a) - 1} rows equal (without {', '.join(sorted(CLOCK_COLUMNS))}, time_*)")
    sa, sb = summary(f"{a}/summary.json"), summary(f"{b}/summary.json")
    if sa != sb:
        print(f"summary.json differs: {sa} vs {sb}")
        return 1
    print(f"  summary.json: equal without {', '.join(sorted(SUMMARY_SKIPPED))}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
