#!/usr/bin/env bash
# Usage: hard_film_cases.sh LCEFSI FILM_AIR_SCENE WORKDIR
# Hard coupled cases of the film in air (20 x 20 cells, two light periods):
# each either runs stably with finite outputs or stops with a diagnosis
# (exit 1 and completed: false naming the step), never writes a NaN or inf
# and never hangs (each has a time limit):
#   1 Pa, rarefied (the viscosity 1/14 of the continuum one, beta raised);
#   10 atm (ten times the density: the gas's added mass near the film's);
#   a tip swing of 40 % of the film's length (twice the photostrain);
#   time steps 10 times the scene's (10.7 a light period);
#   a film 100 times lighter than the gas can follow (density 10 kg/m^3:
#     the added mass ten times the film's), under IQN-ILS, Aitken and
#     constant relaxation;
#   a grid clustered to the film's plane (fluid.grid.focus_clustering 5.3)
#     to cells 1000 times longer than thick there (checked from
#     plane_nodes.csv).
# Measured outcomes: every case completes (the light film in 3.9, 5.2 and
# 6.5 coupling iterations a step under IQN-ILS, Aitken and constant
# relaxation 0.5) except the 40 % swing, which folds this coarse grid next to
# the tip at step 44 and stops naming the step and the cell (the shipped
# 64 x 64 grid carries the sweep's largest swing, 61 % of the film's
# length, docs/cases/film_air.md).
set -u
lcefsi=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
base=(--set "fluid.grid.cells=[20,1,20]" --set time.end=4.4e-3
  --set output.analysis_start=2.2e-3 --set output.field_interval=5)
check() { # name expected(complete|stop|either) extra args...
  local name=$1 expect=$2; shift 2
  local d="$work/$name"
  timeout 600 "$lcefsi" run "$scene" --out "$d" "${base[@]}" "$@" >"$work/$name.log" 2>&1
  local rc=$?
  [[ $rc == 124 ]] && { fail "$name: did not finish in 600 s"; return; }
  case $expect in
    complete) [[ $rc == 0 || $rc == 2 ]] || fail "$name: exit $rc, expected a completed run: $(tail -1 "$work/$name.log")" ;;
    stop) [[ $rc == 1 ]] || fail "$name: exit $rc, expected a diagnosed stop" ;;
  esac
  if [[ $rc == 1 ]]; then
    grep -qE "time step [0-9]+" "$work/$name.log" || fail "$name: the stop names no step: $(tail -1 "$work/$name.log")"
  fi
  /usr/bin/python3 "$(dirname "$0")/../cli/finite_outputs.py" "$d" || fail "$name: a NaN or inf in an output"
  /usr/bin/python3 - "$d" "$rc" <<'PY' || fail "$name: results.json"
import json, sys
d, rc = sys.argv[1], int(sys.argv[2])
r = json.load(open(f"{d}/results.json"))
assert r["completed"] is (rc in (0, 2)), (r["completed"], rc)
print(f"{d.split('/')[-1]}: exit {rc}, completed {r['completed']}, "
      f"tip amplitude {r.get('tip_amplitude_m')}, coupling its {r.get('coupling_iterations_mean')}"
      + (f"; {r['failure'][:90]}" if not r["completed"] else ""))
PY
}
check one_pascal complete --set gas.pressure=1 --set fluid.beta=1e5
check ten_atmospheres complete --set gas.pressure=1013250
check swing_40_percent stop --set light.surface_strain=0.02
check large_dt complete --set time.dt=2e-4 --set time.end=4.4e-3
check light_film_iqn_ils complete --set film.density=10
check light_film_aitken complete --set film.density=10 --set 'coupling.acceleration="aitken"'
check light_film_constant complete --set film.density=10 --set 'coupling.acceleration="constant"'
check stretched_1000 complete --set "fluid.grid.focus=[0,0,0]" --set "fluid.grid.focus_clustering=[0,0,5.3]"
/usr/bin/python3 - "$work/stretched_1000" <<'PY' || fail "stretched_1000: the grid is not stretched to 1000"
import csv, sys
x = {(int(r["i"]), int(r["k"])): (float(r["x_m"]), float(r["z_m"]))
     for r in csv.DictReader(open(f"{sys.argv[1]}/plane_nodes.csv"))}
ks = sorted({k for _, k in x})
# the cell beside the film's middle (node 5 of 20 along x, the film's plane
# is node 10 along z)
dx = x[(6, 10)][0] - x[(5, 10)][0]
dz = min(abs(x[(5, k + 1)][1] - x[(5, k)][1]) for k in ks[:-1])
print(f"stretched_1000: aspect ratio {dx / dz:.0f} at the film")
assert dx / dz >= 1000, dx / dz
PY
echo "$fails check(s) failed"
exit $((fails > 0))
