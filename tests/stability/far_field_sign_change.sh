#!/usr/bin/env bash
# A far-field face whose normal velocity changes sign with a tangential
# velocity (the heaving plate's far field, every half period) must not lock
# the pseudo-iteration into a cycle: with the inflow/outflow switch taken
# at U^ = 0 sharp, step 43 of scenes/plate_heave.toml (its first sign
# change at the outer boundary x = 5 mm) repeated five residuals forever
# (2.5e1 .. 3.3e1 m/s^2, drop 5e-3) and stopped after 100 cycles; AF-ADI
# alone likewise after 300 (both at a drop of 1e-4, V(1,1) cycles: the
# setting run here). Every one of the first 50 steps must meet its
# tolerance within the scene's limit of 100 cycles; they need 14 a step on
# average.
# Usage: far_field_sign_change.sh LCEFSI SCENE WORKDIR
set -u
lcefsi=$1 scene=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
out=$("$lcefsi" run "$scene" --out "$work/out" --set time.end=1.0752688172043011e-3 \
  --set fluid.subiteration_tolerance=1e-4 --set fluid.multigrid.pre_smoothing=1 \
  --set 'fluid.on_unconverged_step="stop"' 2>&1); rc=$?
echo "$out" | tail -n 4
[ "$rc" -eq 0 ] || { echo "FAIL: the run stopped (exit $rc)"; exit 1; }
/usr/bin/python3 - "$work/out/results.json" <<'PY' || exit 1
import json, sys
r = json.load(open(sys.argv[1]))
assert r["steps"] == 50, f"FAIL: {r['steps']} steps, 50 expected"
assert r["unconverged_steps"] == 0, f"FAIL: {r['unconverged_steps']} steps unconverged"
print(f"ok: 50 steps, all converged, {r['subiterations_mean']:.1f} cycles a step (at most {r['subiterations_max']})")
PY
