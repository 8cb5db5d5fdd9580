#!/usr/bin/env bash
# The interface's energy error: the work the gas receives measured on the
# film's side (the trapezoid of the film's gas load over its displacement
# increments) and on the gas's side (dt times the fluid's wall-face forces
# dotted with the wall velocities its residual used), and how it scales with
# the time step and the coupling tolerance, for weak and strong coupling.
#   film: the main job (scenes/film_air.toml) over its analysis window, the
#         error as a fraction of the photo work (results.json
#         interface_energy_error);
#   flap: Wall's flap (scenes/wall_flap.toml) over its first 0.5 s (no
#         light), the difference of the two sides' work over the window
#         0.25-0.5 s as a fraction of the flap's largest energy there.
# Both: the velocity mismatch is the largest difference between the wall
# velocity the fluid used and the film's, over the film's largest velocity.
# Prints one table row a case (2 ranks each); the runs go to WORKDIR.
# Usage: bash bench/interface_energy.sh [BUILD_DIR] [WORKDIR] [film|flap|all]
set -euo pipefail
build=${1:-build}; work=${2:-/tmp/lcefsi_interface_energy}; which=${3:-all}
here=$(cd "$(dirname "$0")/.." && pwd)
lcefsi=$(cd "$build" && pwd)/lcefsi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$work"
row() { # scene name args...
  local scene=$1 name=$2; shift 2
  rm -rf "$work/$name"
  local t0=$(date +%s.%N)
  mpirun -np 2 "$lcefsi" run "$here/scenes/$scene" --out "$work/$name" "$@" \
    > "$work/$name.log" 2>&1 || true
  local t1=$(date +%s.%N)
  /usr/bin/python3 - "$work/$name" "$name" "$(echo "$t1 - $t0" | bc)" <<'PY'
import json, sys
d, name, wall = sys.argv[1], sys.argv[2], float(sys.argv[3])
j = json.load(open(d + "/results.json"))
k = j["scene"]["keys"]
def v(key):
    return k[key]["value"] if key in k else "-"
def f(x, fmt):
    return "-" if x is None else format(x, fmt)
import csv
t0, t1 = j["analysis_window_s"] if "analysis_window_s" in j else (0.0, 1e300)
rows = [r for r in csv.DictReader(open(d + "/coupling.csv"))
        if t0 - 1e-12 <= float(r["time_s"]) <= t1 + 1e-12]
energy = max(float(r["film_energy_j"]) for r in rows) if rows else 0.0
run_err = j["interface_energy_error_j"] / energy if energy > 0 else None
print(f"| {name} | {v('effects.coupling')} | {v('time.dt')} | {v('coupling.tolerance')} | "
      f"{j['coupling_iterations_mean']:.2f} | {f(j.get('interface_energy_error'), '+.2e')} | "
      f"{f(run_err, '+.2e')} | {f(j.get('interface_velocity_mismatch'), '.2e')} | "
      f"{f(j.get('efficiency'), '.4f')} | {j['tip_amplitude_m']:.6e} | {wall:.0f} |"
      + ("" if j["completed"] else " stopped"))
PY
}
echo "| case | coupling | dt s | tolerance | its a step | error / photo work | error / film's largest energy | velocity mismatch | efficiency | tip amplitude m | wall s |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
if [[ $which == film || $which == all ]]; then
  row film_air.toml film_strong_1e-4
  row film_air.toml film_strong_1e-3 --set coupling.tolerance=1e-3
  row film_air.toml film_strong_1e-5 --set coupling.tolerance=1e-5
  row film_air.toml film_strong_dt4e-5 --set time.dt=4e-5
  row film_air.toml film_strong_dt1e-5 --set time.dt=1e-5
  row film_air.toml film_weak --set 'effects.coupling="weak"'
  row film_air.toml film_weak_dt1e-5 --set 'effects.coupling="weak"' --set time.dt=1e-5
fi
if [[ $which == flap || $which == all ]]; then
  flap=(--set time.end=0.5 --set output.analysis_start=0.25)
  row wall_flap.toml flap_strong_1e-4 "${flap[@]}"
  row wall_flap.toml flap_strong_1e-3 "${flap[@]}" --set coupling.tolerance=1e-3
  row wall_flap.toml flap_strong_1e-5 "${flap[@]}" --set coupling.tolerance=1e-5
  row wall_flap.toml flap_strong_dt5e-3 "${flap[@]}" --set time.dt=5e-3
  row wall_flap.toml flap_strong_dt1.25e-3 "${flap[@]}" --set time.dt=1.25e-3
fi
