#!/usr/bin/env bash
# The main job's film in 3-D (scenes/film_air_3d.toml, L/b = 5) lit a
# hundred times weaker (light.surface_strain 1e-4: a tip swing of 11 um,
# KC = 2 pi A / b = 0.07, the linear regime) against Sader's theory of a
# slender cantilever in a viscous fluid (J. Appl. Phys. 84, 64, 1998; the
# run's results.json "sader", Gamma checked against Brumley et al. 2010 by
# FluidSader.BladeFunctionIsBrumleysTable), raised by the three-dimensional
# correction of Van Eysden & Sader (J. Appl. Phys. 101, 044908, 2007) at
# L/b = 5. The run's gas Q from the forced response on the two coarsest
# levels of the study of tests/data/film_air_3d_small_amplitude.csv,
# Richardson-extrapolated at that study's observed order, must lie within
# the file's tolerance of the corrected theory; the added mass must lie
# below the slender-beam value (the tip relieves the film). Both runs on
# 2 ranks, about 2 minutes.
# Usage: film_air_3d_small_amplitude.sh LCEFSI SCENE DATA.csv WORKDIR
set -euo pipefail
lcefsi=$1 scene=$2 data=$3 work=$4
rm -rf "$work"; mkdir -p "$work"
# the study's settings (its interface predictor of the first order, the
# fluid's drop of 1e-2 from Q^n a coupling iteration)
common=(--set output.field_interval=0 --set 'output.uncertainty=""'
  --set light.surface_strain=1e-4 --set coupling.absolute_tolerance=1e-11
  --set coupling.predictor_order=1 --set fluid.subiteration_tolerance=1e-2
  --set fluid.extrapolate=false)
level0=(--set "fluid.grid.segments_x=[8,4]" --set "fluid.grid.segments_y=[4,4]"
  --set "fluid.grid.segments_z=[8,8]" --set "fluid.grid.break_spacing=[2.25e-4,5.625e-5,5.625e-5]"
  --set "plate.elements=[8,4]" --set time.dt=4.5e-5)
level1=(--set "fluid.grid.segments_x=[12,6]" --set "fluid.grid.segments_y=[6,6]"
  --set "fluid.grid.segments_z=[12,12]" --set "fluid.grid.break_spacing=[1.5e-4,3.75e-5,3.75e-5]"
  --set "plate.elements=[12,6]" --set time.dt=3e-5)
for l in 0 1; do
  eval "args=(\"\${level$l[@]}\")"
  mpirun -np 2 "$lcefsi" run "$scene" --out "$work/level_$l" "${common[@]}" "${args[@]}" \
    >"$work/level_$l.log" 2>&1 || { tail -n 5 "$work/level_$l.log"; exit 1; }
done
/usr/bin/python3 - "$data" "$work/level_0/results.json" "$work/level_1/results.json" <<'PY'
import csv, json, sys
rows = [l for l in open(sys.argv[1]) if not l.startswith("#")]
d = {r["quantity"]: float(r["value"]) for r in csv.DictReader(rows)}
r0, r1 = (json.load(open(f)) for f in sys.argv[2:4])
for r in (r0, r1):
    assert r["completed"] and r["coupling_unconverged_steps"] == 0 and r["fluid_unconverged_steps"] == 0, \
        "FAIL: a run did not complete every step to its tolerances"
    kc = 6.283185307179586 * r["tip_amplitude_m"] / float(r["scene"]["keys"]["film.width"]["value"])
    assert kc < 0.1, f"FAIL: KC {kc:.3g}: not the linear regime the theory is for"
q0, q1 = r0["gas_quality_factor"], r1["gas_quality_factor"]
ratio, p = d["ratio"], d["observed_order_gas_q"]
q_ext = q1 + (q1 - q0) / (ratio ** p - 1.0)
q_sader = r1["sader"]["quality_factor"]
lo, hi = d["correction_3d_q_low"], d["correction_3d_q_high"]
tol = d["tolerance"]
err = q_ext / q_sader - 1.0
print(f"gas Q {q0:.4g} (level 0), {q1:.4g} (level 1), extrapolated at order {p:g}: {q_ext:.4g}; "
      f"Sader {q_sader:.4g}, the run {100 * err:+.2f} % (the 3-D correction: +{100 * lo:g} to +{100 * hi:g} %, "
      f"tolerance {100 * tol:g} %)")
assert lo - tol <= err <= hi + tol, "FAIL: the extrapolated gas Q is outside the corrected theory's band"
ma, ma_sader = r1["added_mass_ratio"], (r1["fluid_resonance_hz"] ** 2 * (1 + r1["added_mass_ratio"])
                                        / r1["sader"]["fluid_resonance_hz"] ** 2 - 1.0)
print(f"added mass {ma:.5f} against the slender beam's {ma_sader:.5f} ({100 * (ma / ma_sader - 1):+.1f} %)")
assert ma < (1.0 - d["correction_3d_gamma_r_low"]) * ma_sader, \
    "FAIL: the added mass is not below the slender-beam value by the tip's relief"
print("ok")
PY
