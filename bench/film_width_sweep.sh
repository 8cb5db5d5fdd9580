#!/usr/bin/env bash
# What the width does (docs/cases/film_air_3d.md, "What the width does"): the
# main job's film in 3-D (scenes/film_air_3d.toml) at five widths b = 0.5, 1,
# 2, 5 and 10 mm (L/b = 10 to 0.5, the box reaching 3.5 mm past the edge)
# and three light strengths (light.surface_strain 1e-4, 1e-3, 1e-2: tip
# swings of about 0.01, 0.1 and 1 mm), on the middle level of the scene's
# converge study (12 x 12 x 24 cells, plate 12 x 6, dt 3e-5 s: its answers
# within 1-3 % of the shipped level's), as one lcefsi sweep on 2 ranks a
# case; then the 2-D section (scenes/film_air.toml, the wide limit) at the
# same three strengths; then scripts/plot_width_sweep.py: width.png and
# width_table.md (added mass, gas Q and efficiency against L/b, with the 2-D
# section and Sader's theory, the narrow limit, as asymptotes). A stopped
# run resumes (finished cases are skipped). The interface predictor of the
# first order and the fluid's drop of 1e-2 without extrapolation, in 3-D and
# 2-D, as the sweep was measured (the scenes' quadratic predictor, the
# extrapolated start and the drop of 3e-2 since move their answers by less
# than 0.3 % and cut the fluid's cycles by 2 to 5).
# Usage: bash bench/film_width_sweep.sh [LCEFSI] [OUT]   (default out/film_width)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lcefsi=${1:-$root/build/lcefsi}
out=${2:-$root/out/film_width}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
start=$(date +%s)
widths=""
for b in 0.5e-3 1e-3 2e-3 5e-3 10e-3; do
  half=$(/usr/bin/python3 -c "print(repr($b / 2))")
  far=$(/usr/bin/python3 -c "print(repr($b / 2 + 3.5e-3))")
  widths+="${widths:+,}$b:[0.0,$half,$far]:[{name=\"film\",type=\"plate\",min=[0.0,-$half,0.0],max=[5.0e-3,$half,0.0]}]"
done
# the coupling's absolute floor a thousandth of a step's tip increment
strengths="1e-4:1e-11,1e-3:1e-10,1e-2:1e-9"
"$lcefsi" sweep "$root/scenes/film_air_3d.toml" --out "$out/3d" --ranks 2 --jobs 1 \
  --set "fluid.grid.segments_x=[12,6]" --set "fluid.grid.segments_y=[6,6]" \
  --set "fluid.grid.segments_z=[12,12]" --set "fluid.grid.break_spacing=[1.5e-4,3.75e-5,3.75e-5]" \
  --set "plate.elements=[12,6]" --set time.dt=3e-5 --set output.field_interval=0 \
  --set 'output.uncertainty=""' --set coupling.predictor_order=1 \
  --set fluid.subiteration_tolerance=1e-2 --set fluid.extrapolate=false \
  --vary "film.width:fluid.grid.breaks_y:fluid.body=$widths" \
  --vary "light.surface_strain:coupling.absolute_tolerance=$strengths"
"$lcefsi" sweep "$root/scenes/film_air.toml" --out "$out/2d" --ranks 2 --jobs 1 \
  --set output.field_interval=0 --set 'output.uncertainty=""' --set coupling.predictor_order=1 \
  --set fluid.subiteration_tolerance=1e-2 --set fluid.extrapolate=false \
  --vary "light.surface_strain:coupling.absolute_tolerance=$strengths"
/usr/bin/python3 "$root/scripts/plot_width_sweep.py" "$out"
cat "$out/width_table.md"
echo "sweep wall time: $(( ($(date +%s) - start) / 60 )) min $(( ($(date +%s) - start) % 60 )) s"
