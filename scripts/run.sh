#!/usr/bin/env bash
# The main job: build lcefsi if needed, then run the default 5 mm x 1 mm x
# 50 um LCE film lit at resonance, clamped in still air at one atmosphere and
# coupled strongly to the gas, three ways: the film in vacuum (a second,
# out/film_air_vacuum), the 2-D section of an infinitely wide film
# (scenes/film_air.toml, about 15 s, out/film_air_2d) and the film as it is,
# in 3-D with the gas around its edges (scenes/film_air_3d.toml, about 70 s,
# out/film_air). Then it plots the three tip histories into
# out/film_air/tip.png, six frames of the pressure around the 3-D film over
# its last light period (along its centre line and across it) into
# out/film_air/frames.png, and prints what the width changes
# (scripts/compare_width.py, out/film_air/width.csv).
# Extra arguments go to every lcefsi run, e.g.
#   bash scripts/run.sh --set gas.pressure=1013.25
# LCEFSI_OUT sets the 3-D run's folder (the others beside it: _2d, _vacuum),
# LCEFSI_RANKS the MPI ranks (default: the cores, at most 2), LCEFSI_MAIN=2d
# runs the 2-D section and the vacuum film only (into LCEFSI_OUT, as before
# the 3-D film was the main job).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
LCEFSI_BUILD_TARGET=lcefsi bash "$root/scripts/setup.sh"
build=${LCEFSI_BUILD_DIR:-$root/build}
out=${LCEFSI_OUT:-$root/out/film_air}
ranks=${LCEFSI_RANKS:-$(nproc)}
[ "$ranks" -le 2 ] || ranks=2
main=${LCEFSI_MAIN:-3d}
case $main in
  3d | 2d) ;;
  *) echo "error: LCEFSI_MAIN=$main; allowed: 3d (the default), 2d" >&2; exit 1 ;;
esac
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
section="$root/scenes/film_air.toml"
film_3d="$root/scenes/film_air_3d.toml"
# the vacuum run first: a second, no fluid, and its folder is checked before
# the long runs start
"$build/lcefsi" run "$section" --out "${out}_vacuum" --set effects.fluid=false "$@" >/dev/null
if [ "$main" == 2d ]; then
  mpirun -np "$ranks" "$build/lcefsi" run "$section" --out "$out" "$@"
  /usr/bin/python3 "$root/scripts/plot_tip.py" "$out" "${out}_vacuum"
  if [ -f "$out/fields.h5" ]; then
    /usr/bin/python3 "$root/scripts/plot_frames.py" "$out"
  fi
  exit 0
fi
# the 3-D scene validated before the 2-D run: a --set it refuses costs no
# 2-D run
"$build/lcefsi" check "$film_3d" "$@" >/dev/null
echo "== the 2-D section of an infinitely wide film (scenes/film_air.toml) into ${out}_2d"
mpirun -np "$ranks" "$build/lcefsi" run "$section" --out "${out}_2d" "$@" >"${out}_2d.log" 2>&1 \
  || { tail -n 20 "${out}_2d.log"; exit 1; }
echo "   done: its summary in ${out}_2d.log"
echo "== the film as it is, in 3-D (scenes/film_air_3d.toml) into $out"
mpirun -np "$ranks" "$build/lcefsi" run "$film_3d" --out "$out" "$@"
/usr/bin/python3 "$root/scripts/plot_tip.py" "$out" "${out}_vacuum" "${out}_2d"
if [ -f "$out/fields.h5" ]; then
  /usr/bin/python3 "$root/scripts/plot_frames.py" "$out"
fi
/usr/bin/python3 "$root/scripts/compare_width.py" "$out" "${out}_2d" "${out}_vacuum"
