#!/usr/bin/env bash
# clang-format (the repository's .clang-format, clang-format-14) over every C++ file we own.
#   bash scripts/format.sh          # rewrite the files in place
#   bash scripts/format.sh --check  # change nothing; list the files that drift, exit 1 if any
set -euo pipefail
cd "$(dirname "$0")/.."
tool=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$tool" ] || { echo "clang-format-14 is not installed (apt-get install clang-format-14)" >&2; exit 2; }
# tracked files and new ones not yet added (a new file is checked before its first commit)
mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cc' '*.h')
if [ "${1:-}" = "--check" ]; then
  drift=()
  for f in "${files[@]}"; do
    "$tool" --dry-run --Werror "$f" >/dev/null 2>&1 || drift+=("$f")
  done
  if [ ${#drift[@]} -gt 0 ]; then
    printf 'clang-format drift (run bash scripts/format.sh):\n'; printf '  %s\n' "${drift[@]}"
    exit 1
  fi
  echo "clang-format: ${#files[@]} files clean"
else
  "$tool" -i "${files[@]}"
fi
