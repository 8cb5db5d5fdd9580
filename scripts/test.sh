#!/usr/bin/env bash
# The whole test suite: build lcefsi if needed, then run every ctest test
# (labels unit, verification, regression, stability; MPI tests at np 2).
# Extra arguments go to ctest, e.g.  bash scripts/test.sh -L unit
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
build=${LCEFSI_BUILD_DIR:-$root/build}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
t0=$(date +%s)
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" "$@"
echo "test: ctest took $(( $(date +%s) - t0 )) s"
