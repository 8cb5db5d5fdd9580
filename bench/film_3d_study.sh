#!/usr/bin/env bash
# The film in 3-D against Sader's theory: what the ring-down's fluid-loaded
# resonance f_R and quality factor Q cost, and how far they are from the
# slender-beam theory, over grid, time step and box (docs/cases/film_3d.md).
# Each case is one ring-down on 2 MPI ranks (the benchmark
# configuration); the table gives the cells, steps, mean coupling
# iterations and fluid sub-iterations a step, the wall time and the errors.
# Usage: bash bench/film_3d_study.sh [BUILD_DIR] [WORKDIR] [CASE ...]
#   cases: narrow_coarse narrow_mid narrow narrow_fine narrow_dt2 narrow_box
#          default default_thick (all by default)
set -euo pipefail
build=${1:-build}; work=${2:-/tmp/lcefsi_film_3d_study}; shift $(( $# > 2 ? 2 : $# ))
here=$(cd "$(dirname "$0")/.." && pwd)
lcefsi=$(cd "$build" && pwd)/lcefsi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p "$work"
narrow=$here/scenes/film_3d_narrow.toml
default=$here/scenes/film_3d.toml
coarse=(--set "fluid.grid.segments_x=[10, 3]" --set "fluid.grid.segments_y=[5, 4, 5]"
        --set "fluid.grid.segments_z=[7, 7]" --set "fluid.grid.break_spacing=[2e-4, 5e-5, 5e-5]")
# about 1.5 times the cells per direction, in even numbers (the multigrid
# coarsens a direction while its cells halve: 39 cells would leave it one
# level, and a fluid solve 300 cycles)
fine=(--set "fluid.grid.segments_x=[30, 10]" --set "fluid.grid.segments_y=[16, 12, 16]"
      --set "fluid.grid.segments_z=[22, 22]"
      --set "fluid.grid.break_spacing=[6.667e-5, 1.667e-5, 1.667e-5]")
# the cheapest within the goal: 18 x 20 x 20 cells, 23 steps a period
mid=(--set "fluid.grid.segments_x=[14, 4]" --set "fluid.grid.segments_y=[7, 6, 7]"
     --set "fluid.grid.segments_z=[10, 10]" --set "fluid.grid.break_spacing=[1.4e-4, 3.5e-5, 3.5e-5]"
     --set time.dt=5e-4)
# the box twice as far from the film in y and z, 6 mm past the tip; the
# cells near the film as in the base grid
box=(--set "fluid.grid.breaks_x=[0.0, 5.0e-3, 11.0e-3]" --set "fluid.grid.segments_x=[20, 9]"
     --set "fluid.grid.breaks_y=[-6.75e-3, -0.25e-3, 0.25e-3, 6.75e-3]"
     --set "fluid.grid.segments_y=[14, 8, 14]"
     --set "fluid.grid.breaks_z=[-7.0e-3, 0.0, 7.0e-3]" --set "fluid.grid.segments_z=[18, 18]")
# the default 50 um film in air: 465 Hz, Q about 128; a swing of 1 % of b
thick=(--set film.thickness=50e-6 --set light.surface_strain=2.5e-5
       --set fluid.velocity_scale=0.03 --set time.dt=4.5e-5 --set time.end=0.0098)
cases=("$@"); [ ${#cases[@]} -gt 0 ] || cases=(narrow_coarse narrow_mid narrow narrow_fine narrow_dt2 narrow_box default default_thick)
for c in "${cases[@]}"; do
  case $c in
    narrow_coarse) args=("$narrow" "${coarse[@]}") ;;
    narrow_mid) args=("$narrow" "${mid[@]}") ;;
    narrow) args=("$narrow") ;;
    narrow_fine) args=("$narrow" "${fine[@]}") ;;
    narrow_dt2) args=("$narrow" --set time.dt=1.25e-4) ;;
    narrow_box) args=("$narrow" "${box[@]}") ;;
    default) args=("$default") ;;
    default_thick) args=("$default" "${thick[@]}") ;;
    *) echo "unknown case $c" >&2; exit 1 ;;
  esac
  rm -rf "$work/$c"
  mpirun -np 2 "$lcefsi" run "${args[@]}" --out "$work/$c" > "$work/$c.log" 2>&1 || [[ $? == 2 ]]
done
/usr/bin/python3 - "$work" "${cases[@]}" <<'PY'
import json, sys
work, cases = sys.argv[1], sys.argv[2:]
print("| case | cells | steps | coupling its | fluid sub-its | wall s (2 ranks) | f_R Hz | Sader f_R | error | Q | Sader Q | error |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for c in cases:
    j = json.load(open(f"{work}/{c}/results.json"))
    t = j["sader"]
    f = j["fluid_resonance_hz"]; q = j["quality_factor"]
    num = lambda x, s: "-" if x is None else s % x
    pct = lambda x: "-" if x is None else "%+.2f %%" % (100 * x)
    print(f"| {c} | {j['cells']} | {j['cost']['steps']} | {j['coupling_iterations_mean']:.2f} | "
          f"{j['fluid_subiterations_mean']:.1f} | {j['wall_time_s']['total']:.0f} | "
          f"{num(f, '%.3f')} | {t['fluid_resonance_hz']:.3f} | {pct(t.get('fluid_resonance_error'))} | "
          f"{num(q, '%.3f')} | {t['quality_factor']:.3f} | {pct(t.get('quality_factor_error'))} |")
PY
