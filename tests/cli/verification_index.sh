#!/usr/bin/env bash
# docs/verification.md has a row for every ctest entry labelled
# verification: fails naming the entries it lacks (a verification test added
# without saying what it verifies against what).
# Usage: verification_index.sh CTEST BUILD_DIR SOURCE_DIR
set -euo pipefail
ctest=$1 build=$2 src=$3
page="$src/docs/verification.md"
[[ -f $page ]] || { echo "FAIL: $page is missing"; exit 1; }
names=$("$ctest" --test-dir "$build" -N -L verification | sed -n 's/^ *Test *#[0-9]*: *//p' \
  | sed 's/_np[0-9]*$//' | sort -u)
[[ -n $names ]] || { echo "FAIL: ctest lists no verification test in $build"; exit 1; }
missing=()
for n in $names; do
  grep -q "\`$n\`\|\`${n}_np[0-9]*\`" "$page" || missing+=("$n")
done
if (( ${#missing[@]} )); then
  echo "FAIL: docs/verification.md has no row for: ${missing[*]}"
  exit 1
fi
echo "ok: docs/verification.md names all $(wc -w <<<"$names") verification tests"
