#!/usr/bin/env bash
# Usage: expect_error.sh PATTERN COMMAND...
# Passes when COMMAND exits non-zero AND its output matches PATTERN
# (grep -E, case-insensitive). A bad input must be refused, and the message
# must name what was wrong.
set -u
pattern=$1; shift
out=$("$@" 2>&1); rc=$?
if [ "$rc" -eq 0 ]; then
  echo "FAIL: command succeeded but should have been refused: $*"; echo "$out"; exit 1
fi
if ! echo "$out" | grep -qiE -- "$pattern"; then
  echo "FAIL: refused (rc=$rc) but the message does not name '$pattern':"; echo "$out"; exit 1
fi
echo "ok: refused (rc=$rc), names '$pattern'"; echo "$out" | head -5
