#!/usr/bin/env bash
# What runs on one rank runs on two with the same answer: run a scene with
# lcefsi at np 1 and np 2 and compare the headline numbers of results.json.
# Usage: mpi_same_answer.sh LCEFSI SCENE WORKDIR [--set ...]
set -euo pipefail
lcefsi=$1 scene=$2 work=$3; shift 3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"; mkdir -p "$work"
# exit 2: a run that finished with steps short of a tolerance it was told
# to warn about (the impulsive start of a flow); its answer still compares
run() { "$@" || [[ $? == 2 ]]; }
run "$lcefsi" run "$scene" --out "$work/np1" "$@" >"$work/np1.log" 2>&1
run mpirun -np 2 "$lcefsi" run "$scene" --out "$work/np2" "$@" >"$work/np2.log" 2>&1
# The spline plate is replicated per rank: identical arithmetic, so 1e-12
# by default; a distributed FE plate agrees to its solver tolerances
# (LCEFSI_RTOL). LCEFSI_KEYS names other keys to compare.
keys=${LCEFSI_KEYS:-modes_hz tip_amplitude_m period_s phase_lag_rad photo_work_per_cycle_j}
# shellcheck disable=SC2086
/usr/bin/python3 "$here/compare_results.py" "$work/np1/results.json" "$work/np2/results.json" \
  "${LCEFSI_RTOL:-1e-12}" $keys
