#!/usr/bin/env bash
# What accuracy costs in time for the cylinder at Re 100: Strouhal number,
# mean drag and lift amplitude against the time step and the sub-iteration
# tolerance on the scene's grid, each against the finest setting (the
# first), with sub-iterations per step and wall time. Prints a Markdown table
# and appends CSV rows to $LCEFSI_BENCH_CSV (default
# out/bench/cylinder_cost.csv).
# Usage: bench/cylinder_cost.sh ["dt:tol dt:tol ..."] [LCEFSI] [END]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
settings=${1:-"0.05:1e-4 0.4:1e-2 0.4:1e-3 0.2:1e-2 0.2:1e-3 0.1:1e-2 0.1:1e-3"}
lcefsi=${2:-$root/build/lcefsi}
end=${3:-100}
csv=${LCEFSI_BENCH_CSV:-$root/out/bench/cylinder_cost.csv}
mkdir -p "$(dirname "$csv")"
[ -f "$csv" ] || echo "dt,tolerance,strouhal,drag_coefficient_mean,lift_coefficient_amplitude,subiterations_mean,unconverged_steps,wall_s" >"$csv"
work=$(mktemp -d)
echo "| dt | drop | St | C_D | C_L amplitude | St error vs first | sub-iterations a step | steps short | wall [s] |"
echo "|---|---|---|---|---|---|---|---|---|"
ref=""
for s in $settings; do
  dt=${s%%:*} tol=${s##*:}
  "$lcefsi" run "$root/scenes/cylinder_re100.toml" --out "$work/$s" \
    --set time.dt=$dt --set time.end=$end --set fluid.subiteration_tolerance=$tol \
    --set fluid.subiterations=400 >/dev/null 2>&1 || true
  line=$(/usr/bin/python3 - "$work/$s/results.json" "$dt" "$tol" "$ref" "$csv" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); dt, tol, ref = sys.argv[2], sys.argv[3], sys.argv[4]
st = r["strouhal"]; err = "reference" if not ref else f"{100 * (st / float(ref) - 1):+.2f} %"
print(f"| {dt} | {tol} | {st:.4f} | {r['drag_coefficient_mean']:.4f} | {r['lift_coefficient_amplitude']:.4f} | {err} | "
      f"{r['subiterations_mean']:.1f} | {r['unconverged_steps']} | {r['wall_time_s']['total']:.0f} |")
with open(sys.argv[5], "a") as f:
    f.write(f"{dt},{tol},{st},{r['drag_coefficient_mean']},{r['lift_coefficient_amplitude']},"
            f"{r['subiterations_mean']},{r['unconverged_steps']},{r['wall_time_s']['total']}\n")
print(st, file=sys.stderr)
PY
)
  echo "$line"
  [ -n "$ref" ] || ref=$(/usr/bin/python3 -c "import json;print(json.load(open('$work/$s/results.json'))['strouhal'])")
done
rm -rf "$work"
