#!/usr/bin/env bash
# Cylinder at Re 100 on the scene's O-grid (64 x 48) with dt = 0.2 to t = 100
# (shedding saturates near t = 70): Strouhal number and mean drag against the
# published values in tests/data/cylinder_re100.csv.
# Tolerances from what this grid gives (unlimited kappa = 1/3 MUSCL): St
# within 6 % of the mean published value (measured -3.6 %; -2.5 % at
# dt = 0.1), C_D within 3 % (measured -1.8 %: the load is the momentum flux
# through the wall faces, docs/theory.md; -1.0 % with the earlier load), the
# lift amplitude within 20 % (measured +1.6 %; the published values spread
# from 0.25 to 0.34).
# Usage: cylinder_shedding.sh LCEFSI SCENE DATA WORKDIR
set -euo pipefail
lcefsi=$1 scene=$2 data=$3 work=$4
rm -rf "$work"; mkdir -p "$work"
"$lcefsi" run "$scene" --out "$work" --set time.dt=0.2 --set time.end=100 \
  >"$work/run.log" 2>&1 || { rc=$?; [ "$rc" -eq 2 ] || { tail -5 "$work/run.log"; exit 1; }; }
/usr/bin/python3 - "$work/results.json" "$data" <<'PY'
import csv, json, sys
r = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(l for l in open(sys.argv[2]) if not l.startswith("#")))
def mean(k):
    v = [float(x[k]) for x in rows if x[k]]
    return sum(v) / len(v)
st, cd, cl = r["strouhal"], r["drag_coefficient_mean"], r["lift_coefficient_amplitude"]
st_ref, cd_ref = mean("strouhal"), mean("drag_coefficient_mean")
print(f"St {st:.4f} (published mean {st_ref:.4f}, {100*(st/st_ref-1):+.1f} %), "
      f"C_D {cd:.4f} ({cd_ref:.4f}, {100*(cd/cd_ref-1):+.1f} %), C_L amplitude {cl:.4f} "
      f"({mean('lift_coefficient_amplitude'):.4f}); "
      f"{r['subiterations_mean']:.1f} sub-iterations a step, {r['unconverged_steps']} steps short "
      f"of the tolerance, {r['wall_time_s']['total']:.0f} s")
cl_ref = mean("lift_coefficient_amplitude")
ok = abs(st / st_ref - 1) < 0.06 and abs(cd / cd_ref - 1) < 0.03 and abs(cl / cl_ref - 1) < 0.2
sys.exit(0 if ok else 1)
PY
