#!/usr/bin/env bash
# What accuracy costs in time for the oscillating cylinder
# (scenes/oscillating_cylinder.toml, Re 26): the in-line force amplitude and
# phase against the unsteady Stokes solution (results.json carries both)
# for grid sizes and steps per period, with sub-iterations per step and wall
# time. The first radial cell scales with the cells around (1.2e-5 m at 64).
# Prints a Markdown table and appends CSV rows to $LCEFSI_BENCH_CSV
# (default out/bench/oscillating_cylinder_cost.csv); plot with
# scripts/plot_oscillation_cost.py.
# Usage: bench/oscillating_cylinder_cost.sh ["AxR:steps AxR:steps ..."] [LCEFSI]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
settings=${1:-"64x48:40 64x48:60 64x48:120 96x64:60 128x96:60 128x96:120"}
lcefsi=${2:-$root/build/lcefsi}
csv=${LCEFSI_BENCH_CSV:-$root/out/bench/oscillating_cylinder_cost.csv}
mkdir -p "$(dirname "$csv")"
[ -f "$csv" ] || echo "around,radial,steps_per_period,amplitude_error,phase_error_rad,subiterations_mean,wall_s" >"$csv"
work=$(mktemp -d)
echo "| grid | steps a period | A error | phi error [rad] | sub-iterations a step | wall [s] |"
echo "|---|---|---|---|---|---|"
for s in $settings; do
  grid=${s%%:*} spp=${s##*:}
  na=${grid%%x*} nr=${grid##*x}
  h0=$(/usr/bin/python3 -c "print(1.2e-5 * 64 / $na)")
  dt=$(/usr/bin/python3 -c "print(1e-3 / $spp)")
  "$lcefsi" run "$root/scenes/oscillating_cylinder.toml" --out "$work/$s" \
    --set "fluid.grid.cells=[$na,1,$nr]" --set fluid.grid.first_spacing=$h0 \
    --set time.dt=$dt >/dev/null 2>&1 || true
  /usr/bin/python3 - "$work/$s/results.json" "$na" "$nr" "$spp" "$csv" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); na, nr, spp, csv = sys.argv[2:6]
ea = r["force_amplitude_n_per_m"] / r["stokes_force_amplitude_n_per_m"] - 1
ep = r["force_phase_rad"] - r["stokes_force_phase_rad"]
print(f"| {na} x {nr} | {spp} | {100 * ea:+.2f} % | {ep:+.4f} | {r['subiterations_mean']:.1f} | {r['wall_time_s']['total']:.0f} |")
with open(csv, "a") as f:
    f.write(f"{na},{nr},{spp},{ea},{ep},{r['subiterations_mean']},{r['wall_time_s']['total']}\n")
PY
done
