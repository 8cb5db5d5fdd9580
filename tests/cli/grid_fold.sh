#!/usr/bin/env bash
# Usage: grid_fold.sh LCEFSI FILM_AIR_SCENE WORKDIR
# A film driven so hard that the grid would fold: the default film in air
# under eight times the seed's photostrain (its tip would swing past 20 % of
# its length within a few steps) on a coarse 20 x 20 grid. The algebraic
# mover inverts a cell next to the tip; the run stops at that step, names
# the step and the cell, exits 1, and keeps what it has: results.json with
# completed: false and the diagnosis, and histories and fields that hold no
# NaN or inf -- none of them, the HDF5 snapshots included.
set -u
lcefsi=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
out=$("$lcefsi" run "$scene" --out "$work/run" --set "fluid.grid.cells=[20,1,20]" \
  --set light.surface_strain=0.08 --set time.end=2e-3 --set output.analysis_start=0 \
  --set output.field_interval=5 2>&1); rc=$?
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
[[ $rc == 1 ]] || fail "exit code $rc, expected 1"
echo "$out" | grep -q "completed: false" || fail "the message does not say completed: false"
echo "$out" | grep -qE "time step [0-9]+ .*cell \([0-9]+, [0-9]+, [0-9]+\) has volume -" \
  || fail "the message names no step and inverted cell: $(echo "$out" | tail -1)"
/usr/bin/python3 "$(dirname "$0")/finite_outputs.py" "$work/run" || fail "a NaN or inf in an output"
/usr/bin/python3 - "$work/run" <<'PY' || fail "results.json / histories"
import csv, json, sys
d = sys.argv[1]
r = json.load(open(f"{d}/results.json"))
assert r["completed"] is False, r["completed"]
assert "inverted" in r["failure"], r["failure"]
steps = list(csv.DictReader(open(f"{d}/coupling.csv")))
assert len(steps) >= 1, "no accepted step kept"
print(f"ok: completed false after {len(steps)} accepted steps: {r['failure'][:100]}")
PY
exit $((fails > 0))
