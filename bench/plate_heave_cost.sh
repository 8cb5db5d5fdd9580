#!/usr/bin/env bash
# What the pseudo-time solver costs inside dual time stepping on the film's
# flow (scenes/plate_heave.toml: a rigid 5 mm plate heaving at 465 Hz in
# still air, 128 x 128 cells, 100 steps a period, four periods): the force
# amplitude and phase per span (results.json, the whole periods of the
# second half) for each solver setting, against the same scene converged to
# a drop of 1e-6 by the multigrid (the reference), with sub-iterations
# (multigrid: cycles) and work units a step and the wall time.
# Prints a Markdown table.
# Usage: bench/plate_heave_cost.sh [LCEFSI] [--set ... for every run]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lcefsi=${1:-$root/build/lcefsi}; shift $(( $# > 0 ? 1 : 0 ))
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
variants=(
  "reference: multigrid V(1,1), CFL 5, drop 1e-6|--set fluid.subiteration_tolerance=1e-6 --set fluid.subiterations=300 --set fluid.multigrid.pre_smoothing=1"
  "multigrid V(1,1), CFL 5, drop 1e-4|--set fluid.subiteration_tolerance=1e-4 --set fluid.multigrid.pre_smoothing=1"
  "multigrid V(1,1), CFL 5, drop 1e-3|--set fluid.subiteration_tolerance=1e-3 --set fluid.multigrid.pre_smoothing=1"
  "multigrid V(2,1), CFL 5, drop 1e-3 (the scene)|--set fluid.subiteration_tolerance=1e-3 --set fluid.multigrid.pre_smoothing=2"
  "AF-ADI, CFL 30, drop 1e-4|--set fluid.solver=\"af_adi\" --set fluid.cfl=30 --set fluid.subiterations=400 --set fluid.subiteration_tolerance=1e-4"
  "AF-ADI, CFL 30, drop 1e-3|--set fluid.solver=\"af_adi\" --set fluid.cfl=30 --set fluid.subiterations=400 --set fluid.subiteration_tolerance=1e-3"
)
echo "| solver | force amplitude [N/m] | vs reference | phase [rad] | vs reference | sub-iterations a step (mean / max) | work units a step | wall [s] |"
echo "|---|---|---|---|---|---|---|---|"
i=0
for v in "${variants[@]}"; do
  name=${v%%|*}; args=${v#*|}; i=$((i + 1))
  # shellcheck disable=SC2086
  eval "\"$lcefsi\" run \"$root/scenes/plate_heave.toml\" --out \"$work/$i\" $args $*" \
    >"$work/$i.log" 2>&1 || { echo "| $name | failed: $(tail -n 1 "$work/$i.log") |"; continue; }
  /usr/bin/python3 - "$work/1/results.json" "$work/$i/results.json" "$name" <<'PY'
import json, sys
ref = json.load(open(sys.argv[1])); r = json.load(open(sys.argv[2]))
a, p = r["force_amplitude_n_per_m"], r["force_phase_rad"]
a0, p0 = ref["force_amplitude_n_per_m"], ref["force_phase_rad"]
steps = r["steps"]
print(f"| {sys.argv[3]} | {a:.5g} | {100 * (a / a0 - 1):+.3f} % | {p:.4f} | {p - p0:+.4f} "
      f"| {r['subiterations_mean']:.1f} / {r['subiterations_max']} | {r['work_units'] / steps:.1f} "
      f"| {r['wall_time_s']['total']:.0f} |")
PY
done
