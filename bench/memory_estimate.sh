#!/usr/bin/env bash
# Peak resident memory of the solvers at a few sizes (one rank), the data of
# the memory model that `lcefsi check` uses to refuse what this machine cannot
# hold (src/scene/scene.cpp, MemoryModel). Usage: bash bench/memory_estimate.sh
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
L=${LCEFSI:-$root/build/lcefsi}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
peak() { /usr/bin/time -f "%M" "$@" >/dev/null 2>"$tmp/err" || { cat "$tmp/err"; exit 1; }; tail -1 "$tmp/err"; }
echo "case,size,unknowns,peak_kb"
for n in 256 512; do
  echo "fluid_steady,$n,$((n * n)),$(peak "$L" run "$root/scenes/cavity_re100.toml" --out "$tmp/a$n" \
    --set "fluid.grid.cells=[$n,1,$n]" --set fluid.max_iterations=3 --set 'output.line=[]')"
  echo "fluid_unsteady_moving,$n,$((n * n)),$(peak "$L" run "$root/scenes/oscillating_cylinder.toml" --out "$tmp/b$n" \
    --set "fluid.grid.cells=[$n,1,$n]" --set fluid.subiterations=2 --set 'fluid.on_unconverged_step="warn"' \
    --set time.end=2e-6 --set time.dt=1e-6)"
done
for n in 64 128 192; do
  echo "spline_plate,$n,$(((n + 1) * (n + 3))),$(peak "$L" run "$root/scenes/film_default.toml" --out "$tmp/c$n" \
    --set "plate.elements=[$n,$n]" --set time.end=4e-5)"
done
for n in 32 64; do
  echo "fe_plate_p3,$n,$(((3 * n + 1) * (3 * n + 1))),$(peak "$L" run "$root/scenes/film_fe.toml" --out "$tmp/d$n" \
    --set "plate.elements=[$n,$n]" --set time.end=4e-5)"
done
