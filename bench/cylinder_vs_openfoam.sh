#!/usr/bin/env bash
# The cylinder at Re 100 on the 128 x 96 O-grid, dt 0.1 to t = 150, lcefsi
# beside pimpleFoam in the same call, run in turn (lcefsi, pimpleFoam,
# lcefsi, ...) so that both see the same machine: each run's Strouhal
# number, mean drag, lift amplitude and wall time, then the medians and the
# median of the pairwise time ratios lcefsi / pimpleFoam. The goal carried
# from issue 15: St within 1 % of 0.165 in at most half of pimpleFoam's time.
# Usage: bench/cylinder_vs_openfoam.sh [RUNS] [LCEFSI] [-- extra --set ...]
#   RUNS (default 3) pairs; LCEFSI default build/lcefsi.
# lcefsi runs scenes/cylinder_re100.toml with the settings below (the
# scene's own grid is 64 x 48 with AF-ADI alone); extra arguments after --
# are added to its command line (e.g. -- --set fluid.subiteration_tolerance=1e-2).
#   fluid.grid.cells = [128, 1, 96]   pimpleFoam's grid node for node
#   fluid.solver = "multigrid", fluid.cfl = 5
#   fluid.extrapolate = true          the velocity extrapolated from n, n-1
#   fluid.subiteration_tolerance = 0.1  a drop of 1e-1 a step: one cycle a
#     step; St 0.1637 against 0.1642 at 1e-2 (docs/cost.md)
# pimpleFoam: bench/openfoam_cylinder.sh 128 96 (its settings there).
# Needs OpenFOAM v1912 (apt-get install openfoam).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-3}
lcefsi=${2:-$root/build/lcefsi}
shift $(( $# >= 2 ? 2 : $# )) || true
[ "${1:-}" == "--" ] && shift
extra=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
settings=(--set "fluid.grid.cells=[128,1,96]" --set 'fluid.solver="multigrid"' --set fluid.cfl=5
  --set fluid.extrapolate=true --set fluid.subiteration_tolerance=0.1)
echo "| run | lcefsi St | C_D | C_L | cycles a step | wall [s] | pimpleFoam St | C_D | C_L | wall [s] | ratio |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
: >"$work/rows"
for r in $(seq 1 "$runs"); do
  t0=$(date +%s.%N)
  "$lcefsi" run "$root/scenes/cylinder_re100.toml" --out "$work/lcefsi_$r" "${settings[@]}" "${extra[@]}" \
    >"$work/lcefsi_$r.log" 2>&1 || { echo "lcefsi failed:" >&2; tail -n 3 "$work/lcefsi_$r.log" >&2; exit 1; }
  t1=$(date +%s.%N)
  LCEFSI_BENCH_CSV="$work/of.csv" bash "$root/bench/openfoam_cylinder.sh" 128 96 >"$work/of_$r.md" 2>"$work/of_$r.log" \
    || { echo "pimpleFoam failed:" >&2; tail -n 3 "$work/of_$r.log" >&2; exit 1; }
  /usr/bin/python3 - "$work/lcefsi_$r/results.json" "$work/of.csv" "$t0" "$t1" "$r" >>"$work/rows" <<'PY'
import csv, json, sys
j = json.load(open(sys.argv[1]))
of = list(csv.DictReader(open(sys.argv[2])))[-1]
wall = float(sys.argv[4]) - float(sys.argv[3])
print(sys.argv[5], j["strouhal"], j["drag_coefficient_mean"], j["lift_coefficient_amplitude"],
      j["subiterations_mean"], wall, of["strouhal"], of["cd_mean"], of["cl_amplitude"], of["wall_s"])
PY
  tail -n 1 "$work/rows" | awk '{printf "| %d | %.4f | %.4f | %.4f | %.2f | %.1f | %.4f | %.4f | %.4f | %.1f | %.3f |\n", $1,$2,$3,$4,$5,$6,$7,$8,$9,$10,$6/$10}'
done
/usr/bin/python3 - "$work/rows" <<'PY'
import statistics as s, sys
rows = [l.split() for l in open(sys.argv[1])]
lw = [float(r[5]) for r in rows]; ow = [float(r[9]) for r in rows]
ratio = [a / b for a, b in zip(lw, ow)]
st = float(rows[-1][1])
print(f"\nmedians of {len(rows)}: lcefsi {s.median(lw):.1f} s (St {st:.4f}, {100 * (st / 0.165 - 1):+.2f} % of 0.165), "
      f"pimpleFoam {s.median(ow):.1f} s (St {float(rows[-1][6]):.4f}); lcefsi / pimpleFoam {s.median(ratio):.3f} "
      f"(goal <= 0.5 with St within 1 %)")
PY
