#!/usr/bin/env bash
# Accuracy against cost for the lid-driven cavity: for each grid, run the
# scene, compare the centre-line profiles with Ghia et al. (1982) and print
# max |error|, pseudo-iterations and wall time as a Markdown table.
# Usage: bench/cavity_accuracy.sh RE "N1 N2 ..." [LCEFSI]   (RE = 100, 400, 1000)
# Extra scene settings in LCEFSI_SET, e.g. the multigrid solver:
#   LCEFSI_SET='fluid.solver="multigrid" fluid.reconstruction="unlimited" fluid.cfl=10'
# Also appends the rows to $LCEFSI_BENCH_CSV (default out/bench/cavity_accuracy.csv);
# /usr/bin/python3 scripts/plot_cavity_cost.py draws error against wall time from it.
set -euo pipefail
re=${1:-100}; grids=${2:-"17 33 65"}
root=$(cd "$(dirname "$0")/.." && pwd)
lcefsi=${3:-$root/build/lcefsi}
work=$(mktemp -d)
csv=${LCEFSI_BENCH_CSV:-$root/out/bench/cavity_accuracy.csv}
mkdir -p "$(dirname "$csv")"
[ -f "$csv" ] || echo "re,n,err_u,err_v,iterations,work_units,wall_s,us_per_cell_iteration" >"$csv"
echo "| Re | grid | max err u | max err v | pseudo-iterations | work units | wall [s] | us/cell-it |"
echo "|---|---|---|---|---|---|---|---|"
for n in $grids; do
  extra=()
  for kv in ${LCEFSI_SET:-}; do extra+=(--set "$kv"); done
  "$lcefsi" run "$root/scenes/cavity_re$re.toml" --out "$work/$n" \
    --set "fluid.grid.cells=[$n,1,$n]" "${extra[@]}" >/dev/null 2>&1 || true
  /usr/bin/python3 - "$work/$n" "$root/tests/data" "$re" "$n" "$csv" <<'PY'
import csv, json, sys
out, data, re, n = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
def table(f):
    rows = [l for l in open(f) if not l.startswith("#")]
    return list(csv.DictReader(rows))
def interp(line, coord, at, comp):
    pts = list(csv.DictReader(open(line)))
    xs = [float(p[coord]) for p in pts]; ys = [float(p[comp]) for p in pts]
    for i in range(len(xs) - 1):
        if xs[i] <= at <= xs[i + 1]:
            t = (at - xs[i]) / (xs[i + 1] - xs[i]); return ys[i] + t * (ys[i + 1] - ys[i])
    return ys[-1]
flag = {("400", "v", 0.9063), ("3200", "u", 0.4531), ("10000", "u", 0.5)}
eu = max(abs(interp(f"{out}/line_u_vertical.csv", "z", float(r["y"]), "u1") - float(r[f"u_Re{re}"]))
         for r in table(f"{data}/ghia1982_u_vertical_centerline.csv") if (re, "u", float(r["y"])) not in flag)
ev = max(abs(interp(f"{out}/line_v_horizontal.csv", "x", float(r["x"]), "u3") - float(r[f"v_Re{re}"]))
         for r in table(f"{data}/ghia1982_v_horizontal_centerline.csv") if (re, "v", float(r["x"])) not in flag)
res = json.load(open(f"{out}/results.json"))
conv = "" if res["converged"] else " (not converged)"
wu = res.get("work_units", res["iterations"])
print(f"| {re} | {n} x {n} | {eu:.4f} | {ev:.4f} | {res['iterations']}{conv} | {wu:.0f} | {res['wall_time_s']['total']:.1f} | {res['us_per_cell_iteration']:.2f} |")
with open(sys.argv[5], "a") as f:
    f.write(f"{re},{n},{eu:.6g},{ev:.6g},{res['iterations']},{wu:.6g},{res['wall_time_s']['total']:.6g},{res['us_per_cell_iteration']:.6g}\n")
PY
done
rm -rf "$work"
