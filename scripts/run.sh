#!/usr/bin/env bash
# The main job: build lcefsi if needed, then run the default scene
# (a 5 mm x 1 mm x 50 um LCE film lit at resonance). Extra arguments go to
# lcefsi, e.g.  bash scripts/run.sh --set film.thickness=25e-6
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
build=${LCEFSI_BUILD_DIR:-$root/build}
exec "$build/lcefsi" check "$root/scenes/film_default.toml" "$@"
