#!/usr/bin/env bash
# Usage: bash bench/checkpoint_cost.sh [BUILD_DIR]
# What checkpoints cost on the main job's grid (scenes/film_air.toml, 64 x 64,
# one rank, 60 steps): the size of a checkpoint, and the wall time of the run
# with a checkpoint every 5 steps against none (farm-bench, medians and the
# pair-by-pair ratio). The figures are quoted in docs/reliability.md.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$src/build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args="--set time.end=1.2e-3 --set output.analysis_start=0 --set output.field_interval=0"
"$build/lcefsi" run "$src/scenes/film_air.toml" --out "$work/size" $args \
  --set output.checkpoint_interval=60 >/dev/null
echo "checkpoint of the 64 x 64 film in air (one rank): $(du -sb "$work/size/checkpoints/step_00000060" | cut -f1) bytes:"
ls -l "$work/size/checkpoints/step_00000060"
farm-bench -n 3 --timeout 1200 \
  --vs "$build/lcefsi run $src/scenes/film_air.toml --out $work/b $args" \
  -- "$build/lcefsi" run "$src/scenes/film_air.toml" --out "$work/a" $args \
  --set output.checkpoint_interval=5
