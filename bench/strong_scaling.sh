#!/usr/bin/env bash
# Strong scaling of the fluid solver: the same grids on 1 and 2 ranks (or
# the ranks given), the multigrid solver, one case each of a steady 2-D
# solve, a steady 3-D solve and an unsteady run with a body. Prints a
# Markdown table (cycles, work units, wall time, speed-up and parallel
# efficiency against the first rank count) and appends CSV rows to
# ${LCEFSI_BENCH_CSV:-out/bench/strong_scaling.csv}. The cycles may differ
# with the ranks (the AF-ADI lines are cut at the subdomain boundaries), the
# converged answer does not (verification_fluid_multigrid_mpi).
# Usage: bash bench/strong_scaling.sh [LCEFSI] ["1 2"]
# bench/scaling_model.py extrapolates from these numbers to many ranks.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lcefsi=${1:-$root/build/lcefsi}
ranks=${2:-"1 2"}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
csv=${LCEFSI_BENCH_CSV:-$root/out/bench/strong_scaling.csv}
mkdir -p "$(dirname "$csv")"
[ -f "$csv" ] || echo "case,cells,ranks,cycles,work_units,wall_s,speedup,efficiency" >"$csv"
mg=(--set 'fluid.solver="multigrid"' --set 'fluid.reconstruction="unlimited"')
# name | cells | scene | settings
cases=(
  "cavity Re 100 257^2|66049|scenes/cavity_re100.toml|fluid.grid.cells=[257,1,257] fluid.cfl=10"
  "cube cavity Re 100 48^3|110592|scenes/cavity3d_re100.toml|fluid.grid.cells=[48,48,48]"
  "cylinder Re 100 128x96, 150 steps|12288|scenes/cylinder_re100.toml|fluid.grid.cells=[128,1,96] fluid.cfl=5 time.end=15"
)
echo "| case | ranks | cycles | work units | wall [s] | speed-up | efficiency |"
echo "|---|---|---|---|---|---|---|"
for c in "${cases[@]}"; do
  IFS='|' read -r name cells scene settings <<<"$c"
  extra=()
  for kv in $settings; do extra+=(--set "$kv"); done
  t1=""
  for np in $ranks; do
    out="$work/$np"
    rm -rf "$out"
    mpirun -np "$np" "$lcefsi" run "$root/$scene" --out "$out" "${mg[@]}" "${extra[@]}" \
      >"$work/log" 2>&1 || { tail -5 "$work/log"; exit 1; }
    read -r cyc wu wall < <(/usr/bin/python3 - "$out/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
steps = r.get("steps")
# unsteady: per step
cyc = r["subiterations_mean"] if steps else r["iterations"]
wu = r["work_units"] / steps if steps else r["work_units"]
print(cyc, wu, r["wall_time_s"]["total"])
PY
)
    [ -n "$t1" ] || { t1=$wall; np1=$np; }
    read -r sp eff < <(/usr/bin/python3 -c "s=$t1/$wall; print(f'{s:.2f}', f'{s*$np1/$np:.2f}')")
    printf '| %s | %s | %.1f | %.1f | %.1f | %s | %s |\n' "$name" "$np" "$cyc" "$wu" "$wall" "$sp" "$eff"
    echo "$name,$cells,$np,$cyc,$wu,$wall,$sp,$eff" >>"$csv"
  done
done
