#!/usr/bin/env bash
# A symmetry plane through the film's centre line (coupling.symmetry_plane)
# gives the whole film's answer: scenes/film_3d.toml on a coarse grid (13 x
# 16 x 14 cells, the film 6 cells wide), the light pulse's first 10 steps,
# against its half (13 x 8 x 14 from the plane y = 0, the same grid lines:
# the half of the symmetric segment [-b/2, b/2] is the one-sided one of
# [0, b/2] with the same spacing at the edge). Both are solved to a fluid
# drop of 1e-5 and a coupling tolerance of 1e-6: the tip, the photo work and
# the gas's work (the film's side and the gas's, the half's twice) agree to
# 1e-4 (measured 1.4e-6: the plane's faces take the interior flux of the
# mirrored ghosts, the map the mirrored load).
# Usage: symmetry_same_answer.sh LCEFSI SOURCE_DIR WORKDIR
set -euo pipefail
lcefsi=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
scene=$src/scenes/film_3d.toml
common=(--set "fluid.grid.segments_x=[10, 3]" --set "fluid.grid.segments_z=[7, 7]"
        --set "fluid.grid.break_spacing=[2e-4, 5e-5, 5e-5]" --set "plate.elements=[10, 4]"
        --set time.end=2.5e-3 --set fluid.subiteration_tolerance=1e-5
        --set coupling.tolerance=1e-6 --set output.uncertainty=)
"$lcefsi" run "$scene" --out "$work/whole" "${common[@]}" \
  --set "fluid.grid.segments_y=[5, 6, 5]" >"$work/whole.log" 2>&1
"$lcefsi" run "$scene" --out "$work/half" "${common[@]}" \
  --set "fluid.grid.breaks_y=[0.0, 0.5e-3, 4.0e-3]" --set "fluid.grid.segments_y=[3, 5]" \
  --set coupling.symmetry_plane=ymin --set fluid.boundary.ymin.type=symmetry >"$work/half.log" 2>&1
grep -q "cells \[0, 10) x \[0, 3)" "$work/half.log" || { echo "FAIL: the half film is not on cells [0, 3) across"; exit 1; }
/usr/bin/python3 "$src/tests/regression/compare_results.py" "$work/whole/results.json" \
  "$work/half/results.json" 1e-4 tip_amplitude_m tip_mean_m photo_work_j fluid_work_j \
  fluid_work_gas_side_j
# the gas's force on the film and at the clamp: the whole film's, each step
/usr/bin/python3 - "$work" <<'PY'
import csv, sys
work = sys.argv[1]
def cols(run, name, keys):
    rows = list(csv.DictReader(open(f"{work}/{run}/{name}")))
    return {k: [float(r[k]) for r in rows] for k in keys}
bad = 0
for name, keys in (("forces.csv", ["film_fx", "film_fz"]),
                   ("coupling.csv", ["clamp_force_x_n", "clamp_force_z_n"])):
    w, h = cols("whole", name, keys), cols("half", name, keys)
    # the solver's tolerance is the flow's, so the force's largest
    # component scales both (the in-plane x force is 3e-4 of the normal one)
    scale = max(abs(x) for k in keys for x in w[k])
    for k in keys:
        d = max(abs(x - y) for x, y in zip(w[k], h[k])) / scale
        print(f"{'ok  ' if d <= 1e-4 else 'FAIL'} {name} {k}: largest difference {d:.2e} of the force's {scale:.3e} N")
        bad += d > 1e-4
sys.exit(1 if bad else 0)
PY
