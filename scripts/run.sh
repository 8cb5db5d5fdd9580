#!/usr/bin/env bash
# The main job: build lcefsi if needed, then run the default scene (a 5 mm x
# 1 mm x 50 um LCE film lit at resonance, in vacuum) into out/film_default and
# plot its tip history. Extra arguments go to lcefsi run, e.g.
#   bash scripts/run.sh --set film.thickness=25e-6
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
build=${LCEFSI_BUILD_DIR:-$root/build}
out=${LCEFSI_OUT:-$root/out/film_default}
"$build/lcefsi" run "$root/scenes/film_default.toml" --out "$out" "$@"
/usr/bin/python3 "$root/scripts/plot_tip.py" "$out"
