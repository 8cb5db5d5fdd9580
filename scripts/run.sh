#!/usr/bin/env bash
# The main job: build lcefsi if needed, then run scenes/film_air.toml (the
# default 5 mm x 1 mm x 50 um LCE film lit at resonance, clamped in still air
# at one atmosphere, coupled strongly to the gas) on all cores into
# out/film_air, the same film in vacuum into out/film_air_vacuum, then plot
# both tip histories into out/film_air/tip.png and six frames of the pressure
# around the film over its last light period into out/film_air/frames.png.
# Extra arguments go to both lcefsi runs, e.g.
#   bash scripts/run.sh --set gas.pressure=1013.25
# LCEFSI_OUT sets the output folder, LCEFSI_RANKS the MPI ranks (default: the
# cores, at most 2: the 64 x 64 grid gains nothing beyond).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
LCEFSI_BUILD_TARGET=lcefsi bash "$root/scripts/setup.sh"
build=${LCEFSI_BUILD_DIR:-$root/build}
out=${LCEFSI_OUT:-$root/out/film_air}
ranks=${LCEFSI_RANKS:-$(nproc)}
[ "$ranks" -le 2 ] || ranks=2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
scene="$root/scenes/film_air.toml"
# the vacuum run first: a second, no fluid, and its folder is checked before
# the long run starts
"$build/lcefsi" run "$scene" --out "${out}_vacuum" --set effects.fluid=false "$@" >/dev/null
mpirun -np "$ranks" "$build/lcefsi" run "$scene" --out "$out" "$@"
/usr/bin/python3 "$root/scripts/plot_tip.py" "$out" "${out}_vacuum"
if [ -f "$out/fields.h5" ]; then
  /usr/bin/python3 "$root/scripts/plot_frames.py" "$out"
fi
