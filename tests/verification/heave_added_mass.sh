#!/usr/bin/env bash
# The heaving plate (scenes/plate_heave.toml, on 64 x 64 cells): the part of
# the force per span in phase with the displacement is the added mass of a
# flat plate of chord c in potential flow, rho pi (c/2)^2 omega^2 X (Newman,
# Marine Hydrodynamics, MIT Press 1977, the two-dimensional added masses: a
# plate of half-width a moving normal to itself, m_a = rho pi a^2), and
# the part in phase with the velocity takes energy from the plate (the air
# is not a source). The oscillatory Reynolds number omega c^2 / nu is about
# 4800, so the Stokes layers add O(Re^-1/2) ~ 1.4 %, and the edges' vortices
# at KC 0.31 a few per cent more: measured +4.4 % on 64 x 64 and +1.5 % on
# 128 x 128 (docs/flow_solver.md, "The multigrid in unsteady flow"): toward
# the potential value as the grid
# is refined; 6 % is allowed.
# Usage: heave_added_mass.sh LCEFSI SCENE WORKDIR
set -euo pipefail
lcefsi=$1 scene=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
"$lcefsi" run "$scene" --out "$work/out" --set "fluid.grid.cells=[64,1,64]" \
  >"$work/run.log" 2>&1 || { tail -n 5 "$work/run.log"; exit 1; }
/usr/bin/python3 - "$work/out/results.json" <<'PY'
import json, math, sys
r = json.load(open(sys.argv[1]))
c = r["reference_length_m"]
assert abs(c - 0.005) < 1e-12, f"FAIL: reference length {c} m, the scene's chord 0.005 m expected"
w = 2 * math.pi * r["frequency_hz"]
ma = r["density_kg_m3"] * math.pi * (c / 2) ** 2
a, phi = r["force_amplitude_n_per_m"], r["force_phase_rad"]
inphase, quad = a * math.cos(phi), a * math.sin(phi)
ref = ma * w * w * r["amplitude_m"]
err = inphase / ref - 1
print(f"in phase {inphase:.5g} N/m against the added mass {ref:.5g} N/m ({100 * err:+.2f} %), "
      f"in phase with the velocity {quad:.4g} N/m, {r['subiterations_mean']:.1f} cycles a step")
assert abs(err) < 0.06, "FAIL: the in-phase force is more than 6 % from the added mass"
assert quad > 0, "FAIL: the air gives energy to the plate"
assert r["unconverged_steps"] == 0, "FAIL: steps short of the tolerance"
print("ok")
PY
