#!/usr/bin/env bash
# What the main job's accuracy costs: scenes/film_air.toml on several grids
# and time steps (one rank a run, as many runs at once as LCEFSI_JOBS, default
# the cores), each against the finest of them. Prints a Markdown table (tip
# amplitude, phase lag, efficiency, their differences from the reference,
# coupling iterations and fluid cycles a step, wall time) and appends CSV rows
# to ${LCEFSI_BENCH_CSV:-out/bench/film_air_cost.csv}.
# Usage: bash bench/film_air_cost.sh [LCEFSI] ["NX:DT ..."]
#   default cases: 48:2e-5 64:2e-5 96:2e-5 64:4e-5 64:1e-5; the reference is
#   the first case of the finest grid at the smallest dt given.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lcefsi=${1:-$root/build/lcefsi}
cases=${2:-"48:2e-5 64:2e-5 96:2e-5 64:4e-5 64:1e-5"}
jobs=${LCEFSI_JOBS:-$(nproc)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
csv=${LCEFSI_BENCH_CSV:-$root/out/bench/film_air_cost.csv}
mkdir -p "$(dirname "$csv")"
[ -f "$csv" ] || echo "cells,dt_s,tip_amplitude_m,phase_lag_rad,efficiency,coupling_iterations,fluid_cycles,wall_s" >"$csv"
for c in $cases; do
  n=${c%%:*}; dt=${c##*:}
  echo "$lcefsi run $root/scenes/film_air.toml --out $work/${n}_$dt --set fluid.grid.cells=[$n,1,$n] --set time.dt=$dt > $work/${n}_$dt.log 2>&1"
done | xargs -P "$jobs" -I{} sh -c '{}'
/usr/bin/python3 - "$work" "$csv" $cases <<'PY'
import json, sys
work, csv, cases = sys.argv[1], sys.argv[2], sys.argv[3:]
rows = []
for c in cases:
    n, dt = c.split(":")
    r = json.load(open(f"{work}/{n}_{dt}/results.json"))
    rows.append((int(n), float(dt), r))
ref = max(rows, key=lambda x: (x[0], -x[1]))
fine_n = ref[0]
ref = min((x for x in rows if x[0] == fine_n), key=lambda x: x[1])
a0, l0, e0 = (ref[2][k] for k in ("tip_amplitude_m", "phase_lag_rad", "efficiency"))
print("| grid | dt [s] | tip amplitude [mm] | vs ref | phase lag [rad] | vs ref | efficiency | vs ref | coupling its | fluid cycles a step | wall [s] |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
with open(csv, "a") as f:
    for n, dt, r in rows:
        a, l, e = r["tip_amplitude_m"], r["phase_lag_rad"], r["efficiency"]
        tag = " (reference)" if r is ref[2] else ""
        print(f"| {n} x {n}{tag} | {dt:g} | {a * 1e3:.4f} | {100 * (a / a0 - 1):+.2f} % | {l:.4f} | {l - l0:+.4f} | "
              f"{e:.4f} | {100 * (e / e0 - 1):+.1f} % | {r['coupling_iterations_mean']:.2f} | "
              f"{r['fluid_subiterations_mean']:.1f} | {r['wall_time_s']['total']:.0f} |")
        f.write(f"{n},{dt},{a},{l},{e},{r['coupling_iterations_mean']},{r['fluid_subiterations_mean']},{r['wall_time_s']['total']}\n")
PY
