#!/usr/bin/env bash
# Usage: error_on_one_rank.sh MPIRUN LCEFSI SCENE WORKDIR
# An error raised on rank 1 only (the test hook LCEFSI_TEST_FAIL_ON_RANK)
# must end both ranks with a non-zero status and the message, never hang:
# rank 0 waits in a collective call for rank 1 when it happens. ctest's
# TIMEOUT catches a hang; this script also bounds it with timeout(1).
set -u
mpirun=$1 lcefsi=$2 scene=$3 work=$4
rm -rf "$work"
t0=$(date +%s)
out=$(LCEFSI_TEST_FAIL_ON_RANK=1 timeout 50 "$mpirun" -np 2 -x LCEFSI_TEST_FAIL_ON_RANK \
  "$lcefsi" run "$scene" --out "$work" 2>&1)
rc=$?
echo "$out" | tail -5
if [ $rc -eq 0 ]; then echo "FAIL: the run succeeded"; exit 1; fi
if [ $rc -eq 124 ]; then echo "FAIL: the run hung (killed after 50 s)"; exit 1; fi
echo "$out" | grep -q "error on rank 1 of 2: test failure raised on rank 1 only" \
  || { echo "FAIL: rank 1's message is missing"; exit 1; }
echo "ok: rank 1's error ended both ranks (rc $rc) in $(( $(date +%s) - t0 )) s"
