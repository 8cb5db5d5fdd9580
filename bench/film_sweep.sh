#!/usr/bin/env bash
# The study of the film in gas (docs/cases/film_air.md): three film sizes
# (scale.factor 0.5, 1, 2: 2.5, 5 and 10 mm at the default aspect and
# thickness ratios) at four ambient pressures and in vacuum, with and
# without the seed's structural damping (without it the photostrain ten
# times smaller), as one lcefsi sweep of 30 cases, two at once; then the
# plots and the table (scripts/plot_film_sweep.py) and the sweep's wall
# time. A stopped run resumes where it stopped (finished cases are skipped).
# Usage: bash bench/film_sweep.sh [LCEFSI] [OUT]   (default out/sweep_film_air)
# Measured (2026-12, this machine's 2 cores): 41.4 min for the 30 cases.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lcefsi=${1:-$root/build/lcefsi}
out=${2:-$root/out/sweep_film_air}
start=$(date +%s)
"$lcefsi" sweep "$root/scenes/film_air.toml" --out "$out" --jobs "${LCEFSI_JOBS:-2}" \
  --set output.field_interval=0 \
  --vary scale.factor=0.5,1,2 \
  --vary "gas.pressure:fluid.beta:effects.fluid=101325:100:true,10132.5:100:true,1013.25:1000:true,101.325:10000:true,101325:100:false" \
  --vary "effects.structural_damping:light.surface_strain=true:0.01,false:0.001"
/usr/bin/python3 "$root/scripts/plot_film_sweep.py" "$out"
cat "$out/film_table.md"
echo "sweep wall time: $(( ($(date +%s) - start) / 60 )) min $(( ($(date +%s) - start) % 60 )) s"
