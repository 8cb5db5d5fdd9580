#!/usr/bin/env bash
# A flow scene run on 1 and on 2 ranks must give the same line-probe values
# (to the solver tolerance): the decomposition changes the ADI lines (lagged
# subdomain coupling), not the converged answer.
# Usage: mpi_same_lines.sh LCEFSI SCENE WORKDIR LINE ATOL [--set ...]
set -euo pipefail
lcefsi=$1 scene=$2 work=$3 line=$4 atol=$5; shift 5
rm -rf "$work"; mkdir -p "$work"
"$lcefsi" run "$scene" --out "$work/np1" "$@" >"$work/np1.log" 2>&1
mpirun -np 2 "$lcefsi" run "$scene" --out "$work/np2" "$@" >"$work/np2.log" 2>&1
/usr/bin/python3 - "$work/np1/line_$line.csv" "$work/np2/line_$line.csv" "$atol" <<'PY'
import csv, sys
a = list(csv.DictReader(open(sys.argv[1])))
b = list(csv.DictReader(open(sys.argv[2])))
atol = float(sys.argv[3])
assert len(a) == len(b) and len(a) > 0, "different point counts"
worst = max(abs(float(x[k]) - float(y[k])) for x, y in zip(a, b) for k in ("p", "u1", "u2", "u3"))
print(f"max |np1 - np2| over p, u on the line: {worst:.3e} (allowed {atol:g})")
sys.exit(0 if worst <= atol else 1)
PY
