#!/bin/sh
# Each filesystem problem of a run directory is refused before anything is written: exit 2, one
# line on stderr, `lagea: error: ...` naming the path and what was expected, nothing on stdout,
# nothing created or changed on disk.
#   filesystem_errors_test.sh LAGEA WORK_DIR files|readonly
# files: a --run-dir that is a regular file, one under a regular file, --resume of a file.
# readonly: a read-only parent directory, a read-only run directory on --resume. Root ignores
# permission bits, so as root the directories are made immutable (chattr +i) instead; where
# that is not possible the test is skipped (exit 77).
set -u
lagea=$1
work=$2
mode=$3
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1  # a stray default run directory would appear here as runs/

# expect_refusal WHAT EXPECTED ARGS...: `lagea train ARGS` fails as described above, its one
# stderr line containing EXPECTED.
expect_refusal() {
  what=$1 expected=$2
  shift 2
  "$lagea" train --task reach --steps 20 "$@" >out.txt 2>err.txt
  rc=$?
  echo "$what: exit $rc: $(cat err.txt)"
  [ "$rc" -eq 2 ] || { echo "FAIL $what: exit status $rc, expected 2"; exit 1; }
  [ "$(wc -l <err.txt)" -eq 1 ] || { echo "FAIL $what: stderr is not one line"; exit 1; }
  grep -q '^lagea: error: ' err.txt || { echo "FAIL $what: not a lagea: error: line"; exit 1; }
  grep -qF -- "$expected" err.txt || { echo "FAIL $what: expected \"$expected\""; exit 1; }
  [ ! -s out.txt ] || { echo "FAIL $what: wrote to stdout: $(cat out.txt)"; exit 1; }
  [ ! -e runs ] || { echo "FAIL $what: created runs/"; exit 1; }
}

if [ "$mode" = files ]; then
  echo keep >file
  expect_refusal "run dir is a file" "run directory '$work/file' is a file (expected a directory" \
    --run-dir "$work/file"
  expect_refusal "run dir under a file" \
    "cannot create run directory '$work/file/run': '$work/file' is a file (expected a directory)" \
    --run-dir "$work/file/run"
  expect_refusal "resume of a file" "cannot resume '$work/file': it is a file" --resume "$work/file"
  [ "$(cat file)" = keep ] || { echo "FAIL: the file was changed"; exit 1; }
  echo "all refused"
  exit 0
fi

# make_readonly DIR: no new entries in DIR, for root too.
undo=""
trap 'for d in $undo; do chattr -i "$d" 2>/dev/null; chmod u+w "$d"; done' EXIT
make_readonly() {
  undo="$undo $1"
  if [ "$(id -u)" -ne 0 ]; then chmod a-w "$1" && return 0; fi
  chattr +i "$1" 2>/dev/null && return 0
  echo "skipped: running as root, which ignores permission bits, and 'chattr +i $1' failed" \
    "(no immutable flag on this file system)"
  exit 77
}

mkdir ro
make_readonly ro
expect_refusal "read-only parent" \
  "cannot create run directory '$work/ro/run': '$work/ro' is not writable" --run-dir "$work/ro/run"
[ -z "$(ls -A ro)" ] || { echo "FAIL: something was created in ro/"; exit 1; }

"$lagea" train --task reach --method sac --steps 20 --set train.warmup=10 --run-dir "$work/run" \
  >train.log 2>&1 || { cat train.log; echo "FAIL: the run to resume did not train"; exit 1; }
before=$(ls -l --full-time run run/checkpoints | md5sum; cat run/metrics.csv run/eval.csv | md5sum)
make_readonly run
expect_refusal "read-only run dir on --resume" "cannot resume '$work/run': '$work/run' is not writable" \
  --resume "$work/run"
after=$(ls -l --full-time run run/checkpoints | md5sum; cat run/metrics.csv run/eval.csv | md5sum)
[ "$before" = "$after" ] || { echo "FAIL: the run directory was changed"; exit 1; }
echo "all refused"
