#!/usr/bin/env bash
# What a coupled step of the 3-D main job costs, and what a better start of
# each step and coupling iteration saves (issue 32's goal: at most 1.5
# multigrid cycles a coupling iteration on average): scenes/film_air_3d.toml
# for its first 100 steps (2 ms, a light period) on 2 ranks, as shipped and
# with each start in turn (the shipped scene predicts the interface at
# second order and extrapolates the fluid's velocity from the last two
# steps, fluid.extrapolate, to a residual drop of 3e-2 a coupling
# iteration): the drop of 1e-2 without the extrapolation (the scene before),
# the extrapolation alone off, the interface predicted linearly
# (predictor_order = 1), a drop of 1e-1, one pre-smoothing a cycle instead
# of two, the interleaved loop (two fluid cycles a coupling iteration).
# Prints a row a variant: coupling iterations
# and multigrid cycles a step, cycles a coupling iteration, the tip at 2 ms
# against the shipped run's, the wall time.
# Usage: bash bench/film_air_3d_step_cost.sh [LCEFSI] [OUT]   (default out/film_air_3d_step_cost)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lcefsi=${1:-$root/build/lcefsi}
out=${2:-$root/out/film_air_3d_step_cost}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
short=(--set time.end=2e-3 --set output.analysis_start='"half"' --set output.field_interval=0 --set 'output.uncertainty=""')
names=(shipped drop_1e-2 no_extrapolation predictor_1 drop_1e-1 pre_smoothing_1 interleaved_2)
for name in "${names[@]}"; do
  case $name in
    shipped) extra=() ;;
    drop_1e-2) extra=(--set fluid.subiteration_tolerance=1e-2 --set fluid.extrapolate=false) ;;
    no_extrapolation) extra=(--set fluid.extrapolate=false) ;;
    predictor_1) extra=(--set coupling.predictor_order=1) ;;
    drop_1e-1) extra=(--set fluid.subiteration_tolerance=1e-1) ;;
    pre_smoothing_1) extra=(--set fluid.multigrid.pre_smoothing=1) ;;
    interleaved_2) extra=(--set 'coupling.loop="interleaved"' --set coupling.interleaved_subiterations=2) ;;
  esac
  [ -f "$out/$name/results.json" ] && continue
  rm -rf "${out:?}/$name"
  mpirun -np 2 "$lcefsi" run "$root/scenes/film_air_3d.toml" --out "$out/$name" "${short[@]}" "${extra[@]}" \
    >"$out/$name.log" 2>&1 || echo "$name: failed (exit $?), see $out/$name.log"
done
/usr/bin/python3 - "$out" "${names[@]}" <<'PY'
import json, os, sys, csv
out, names = sys.argv[1], sys.argv[2:]
def tip_at_end(d):
    rows = list(csv.DictReader(open(os.path.join(d, "probes.csv"))))
    return float(rows[-1]["tip_displacement_m"])
base = None
print("| variant | coupling its a step | fluid cycles a step | cycles a coupling iteration | tip at 2 ms [mm] | vs shipped | wall [s] |")
print("|---|---|---|---|---|---|---|")
for n in names:
    d = os.path.join(out, n)
    try:
        r = json.load(open(os.path.join(d, "results.json")))
    except OSError:
        print(f"| {n} | failed | | | | | |"); continue
    tip = tip_at_end(d)
    base = tip if base is None else base
    its, cyc = r["coupling_iterations_mean"], r["fluid_subiterations_mean"]
    print(f"| {n} | {its:.2f} | {cyc:.1f} | {cyc / its:.2f} | {tip * 1e3:.5f} | {100 * (tip / base - 1):+.3f} % | "
          f"{r['wall_time_s']['total']:.0f} |")
PY
