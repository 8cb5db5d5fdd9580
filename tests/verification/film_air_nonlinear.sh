#!/usr/bin/env bash
# The geometrically exact film in the gas (the main job's 2-D section,
# scenes/film_air.toml, film.kinematics = "nonlinear"), on its study's
# second level (32 x 32 cells, 8 intervals, dt 4e-5 s) to t = 0.006 s:
#  1. at full light (the tip swings to 0.7 rad): the run's energy balance
#     closes (energy_balance_error, the film's energy change against the
#     photo work, the gas's work and the damping's dissipation: exact for
#     the energy-conserving scheme, < 1e-9 of the photo work asserted) and
#     the interface map stays conservative on the deformed, in-plane moving
#     film (interface_energy_error, the film side's gas work against the
#     gas side's, < 1e-3 as the linear film's); the tip moves towards the
#     clamp;
#  2. at a weak light (surface strain 1e-4, tip slope 7e-3, nu = 0) the
#     strip's tip history is the linear plate's within 2e-3 of its swing:
#     the plate's own anticlastic bending by M_yy (tests/verification/
#     film_kinematics.sh) bounds the agreement, not the linearisation
#     (slope^2 ~ 5e-5 of the swing);
#  3. the strip in the gas on one and on two ranks, the steps solved tight
#     (a fluid drop of 1e-5, the coupling to 1e-6, as
#     regression_film_air_mpi_same_answer), two light periods: the same tip
#     history to 1e-6 of its swing (6.7e-8 when written: the partition
#     changes the iterations
#     path, not the answer; 8e-5 at the scene's own tolerances).
# Usage: film_air_nonlinear.sh LCEFSI SOURCE_DIR WORKDIR MPIEXEC
set -u
lcefsi=$1 src=$2 work=$3 mpiexec=$4
rm -rf "$work" && mkdir -p "$work"
scene="$src/scenes/film_air.toml"
level=(--set 'fluid.grid.cells=[32,1,32]' --set 'plate.elements=[8,2]' --set time.dt=4e-5
       --set time.end=0.006 --set output.analysis_start=0.0015 --set 'output.uncertainty=""')
go() { local name=$1 np=$2; shift 2
  "$mpiexec" -np "$np" "$lcefsi" run "$scene" --out "$work/$name" "${level[@]}" "$@" >"$work/$name.log" 2>&1 \
    || { tail -20 "$work/$name.log"; echo "FAIL: run $name"; exit 1; }; }
go full 2 --set 'film.kinematics="nonlinear"'
tight=(--set 'film.kinematics="nonlinear"' --set time.end=4.4e-3 --set fluid.subiteration_tolerance=1e-5 --set coupling.tolerance=1e-6)
go tight_np1 1 "${tight[@]}"
go tight_np2 2 "${tight[@]}"
go weak_linear 2 --set light.surface_strain=1e-4 --set film.poisson_ratio=0
go weak_nonlinear 2 --set light.surface_strain=1e-4 --set film.poisson_ratio=0 --set 'film.kinematics="nonlinear"'
/usr/bin/python3 - "$work" <<'PY'
import csv, json, sys
w = sys.argv[1]
res = lambda n: json.load(open(f"{w}/{n}/results.json"))
def probes(n, col="tip_displacement_m"):
    return [float(r[col]) for r in csv.DictReader(open(f"{w}/{n}/probes.csv"))]
fails = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        fails.append(what)
r = res("full")
check(r["completed"] and r["film_kinematics"]["model"] == "nonlinear", f"the strip in the gas ran: {r['film_kinematics']}")
check(abs(r["energy_balance_error"]) < 1e-9, f"energy balance error {r['energy_balance_error']:.2e} of the photo work (< 1e-9)")
check(abs(r["interface_energy_error"]) < 1e-3, f"interface energy error {r['interface_energy_error']:.2e} (< 1e-3)")
check(r["max_slope_rad"] > 0.5, f"largest rotation {r['max_slope_rad']:.3f} rad")
x = probes("full", "tip_x_displacement_m")
check(min(x) < -1e-4, f"the tip moves towards the clamp: {min(x):.3e} m")
a, b = probes("weak_linear"), probes("weak_nonlinear")
swing = max(abs(v) for v in a)
d = max(abs(p - q) for p, q in zip(a, b))
check(d < 2e-3 * swing, f"weak light: the strip's tip history against the plate's, largest difference {d / swing:.2e} of the swing (< 2e-3)")
z1, z2 = probes("tight_np1"), probes("tight_np2")
swing = max(abs(v) for v in z1)
d = max(abs(p - q) for p, q in zip(z1, z2))
check(len(z1) == len(z2) and d < 1e-6 * swing, f"1 against 2 ranks: largest tip difference {d / swing:.2e} of the swing (< 1e-6)")
sys.exit(1 if fails else 0)
PY
