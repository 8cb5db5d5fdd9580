#!/usr/bin/env bash
# Spline against FE plate, "what accuracy costs in time" for the structure:
# runs demo_plate_compare_{film,square,tapered} (the paper's film, a square
# of the same film, a tapered film) for every discretisation, then draws the
# frequency error against the wall time of assembly + modes, and the
# resonant-amplitude error against one Newmark step's time, into
# docs/plate_compare.png. Tables: out/plate_compare/plate_compare_*.md/.csv.
# Generalised-alpha (rho_inf 0.8) at dt = 5e-6 s (4000 steps): the
# resonant amplitude's time error is then about 2e-5 (3e-4 at the scenes'
# 2e-5 s); average acceleration leaves the fine meshes' stiff modes, struck
# by the light's start, ringing (2e-4 on the amplitude of the 160 x 32
# taper). About 17 minutes on one core.
# Usage: bench/plate_compare.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=$root/out/plate_compare
mkdir -p "$out"
for g in film square tapered; do
  "$build/demos/demo_plate_compare_$g" --out "$out" --dt 5e-6 \
    --set 'time.scheme="generalized_alpha"' 2>&1 | grep -v '^\[' || true
done
/usr/bin/python3 "$root/scripts/plot_plate_compare.py" "$out" "$root/docs/plate_compare.png"
for g in film square tapered; do
  echo; echo "### $g"; echo; cat "$out/plate_compare_$g.md"
done
