#!/usr/bin/env bash
# The lid-driven cavity with OpenFOAM's simpleFoam, side by side with
# bench/cavity_accuracy.sh: for each grid, build the case in a temp dir,
# run blockMesh and simpleFoam (one process), compare the centre-line
# profiles with Ghia, Ghia & Shin (1982) at the table points (the same
# tables, the same skipped known-bad entries as bench/cavity_accuracy.sh) and
# print max |error|, SIMPLE iterations and wall time as a Markdown table.
# Usage: bench/openfoam_cavity.sh RE "N1 N2 ..."   (RE = 100, 400, 1000; default 100 "128")
# Appends CSV rows re,n,err_u,err_v,iterations,wall_s to $LCEFSI_BENCH_CSV
# (default out/bench/openfoam_cavity.csv; header if new).
# Needs OpenFOAM v1912 from Debian: apt-get install openfoam (simpleFoam,
# blockMesh on PATH; its etc/bashrc is not sourced, WM_PROJECT_DIR is set here).
#
# The case: unit square in x-y (OpenFOAM's 2-D: one cell in z, empty front
# and back; our cavity is x-z with z vertical, so Ghia's v is OpenFOAM's U_y),
# N x N uniform cells, lid y = 1 at U = (1 0 0), no-slip elsewhere, nu = 1/RE,
# laminar.
# Settings and why:
#   ddt steadyState, SIMPLE (consistent no): the steady solver a user picks.
#   div(phi,U) bounded Gauss linear: second-order central convection, like
#     our unlimited scheme ("bounded" only subtracts the div(phi) U term that
#     vanishes at convergence); grad, laplacian Gauss linear (orthogonal grid).
#   relaxation p 0.3, U 0.7: the classic SIMPLE factors, converge at Re <= 1000.
#   residualControl p 1e-6, U 1e-6 (OpenFOAM's normalised initial residuals):
#     simpleFoam stops and writes once both are below.
#   p GAMG (tol 1e-8, relTol 0.05), U smoothSolver symGaussSeidel
#     (tol 1e-8, relTol 0.1): the usual tutorial solvers, tight enough that
#     the residual control, not the linear solvers, ends the run.
#   pRefCell 0, pRefValue 0: the pressure level of a closed cavity.
# Profiles: the cell-centre values plus the wall values (u = 1 on the lid, 0
# elsewhere) interpolated bilinearly at Ghia's points (x = 0.5 falls on cell
# faces for even N, so this is the mean of the two neighbouring columns).
# Wall time: simpleFoam alone (blockMesh timed separately, printed to stderr).
# LCEFSI_OF_KEEP=1 keeps the case directories (path printed to stderr).
set -euo pipefail
re=${1:-100}; grids=${2:-"128"}
root=$(cd "$(dirname "$0")/.." && pwd)
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
for c in simpleFoam blockMesh; do
  command -v "$c" >/dev/null || { echo "openfoam_cavity.sh: '$c' not on PATH: apt-get install openfoam" >&2; exit 1; }
done
case $re in 100|400|1000) ;; *) echo "openfoam_cavity.sh: RE must be 100, 400 or 1000" >&2; exit 1;; esac
csv=${LCEFSI_BENCH_CSV:-$root/out/bench/openfoam_cavity.csv}
mkdir -p "$(dirname "$csv")"
[ -f "$csv" ] || echo "re,n,err_u,err_v,iterations,wall_s" >"$csv"
work=$(mktemp -d)
if [ -n "${LCEFSI_OF_KEEP:-}" ]; then echo "cases kept in $work" >&2; else trap 'rm -rf "$work"' EXIT; fi
nu=$(/usr/bin/python3 -c "print(repr(1.0/$re))")

header() {  # FoamFile header: class object
  printf 'FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n    object %s;\n}\n' "$1" "$2"
}

echo "| Re | grid | max err u | max err v | iterations | wall [s] |"
echo "|---|---|---|---|---|---|"
for n in $grids; do
  case=$work/cavity_$n
  mkdir -p "$case/system" "$case/constant" "$case/0"
  { header dictionary blockMeshDict; cat <<EOF
convertToMeters 1;
vertices ( (0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 0.1) (1 0 0.1) (1 1 0.1) (0 1 0.1) );
blocks ( hex (0 1 2 3 4 5 6 7) ($n $n 1) simpleGrading (1 1 1) );
edges ();
boundary
(
    movingWall { type wall; faces ( (3 7 6 2) ); }
    fixedWalls { type wall; faces ( (0 4 7 3) (2 6 5 1) (1 5 4 0) ); }
    frontAndBack { type empty; faces ( (0 3 2 1) (4 5 6 7) ); }
);
mergePatchPairs ();
EOF
  } >"$case/system/blockMeshDict"
  { header dictionary controlDict; cat <<EOF
application simpleFoam;
startFrom startTime;
startTime 0;
stopAt endTime;
endTime 200000;
deltaT 1;
writeControl timeStep;
writeInterval 200000;
purgeWrite 0;
writeFormat ascii;
writePrecision 12;
writeCompression off;
timeFormat general;
timePrecision 8;
runTimeModifiable false;
EOF
  } >"$case/system/controlDict"
  { header dictionary fvSchemes; cat <<'EOF'
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default none;
    div(phi,U) bounded Gauss linear;
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOF
  } >"$case/system/fvSchemes"
  { header dictionary fvSolution; cat <<'EOF'
solvers
{
    p { solver GAMG; smoother GaussSeidel; tolerance 1e-8; relTol 0.05; }
    U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0.1; }
}
SIMPLE
{
    nNonOrthogonalCorrectors 0;
    consistent no;
    pRefCell 0;
    pRefValue 0;
    residualControl { p 1e-6; U 1e-6; }
}
relaxationFactors
{
    fields { p 0.3; }
    equations { U 0.7; }
}
EOF
  } >"$case/system/fvSolution"
  { header dictionary transportProperties; echo "transportModel Newtonian;"; echo "nu $nu;"; } >"$case/constant/transportProperties"
  { header dictionary turbulenceProperties; echo "simulationType laminar;"; } >"$case/constant/turbulenceProperties"
  { header volVectorField U; cat <<'EOF'
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    movingWall { type fixedValue; value uniform (1 0 0); }
    fixedWalls { type noSlip; }
    frontAndBack { type empty; }
}
EOF
  } >"$case/0/U"
  { header volScalarField p; cat <<'EOF'
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    movingWall { type zeroGradient; }
    fixedWalls { type zeroGradient; }
    frontAndBack { type empty; }
}
EOF
  } >"$case/0/p"

  t0=$(date +%s.%N)
  blockMesh -case "$case" >"$case/log.blockMesh" 2>&1 || { echo "blockMesh failed: see log" >&2; tail "$case/log.blockMesh" >&2; exit 1; }
  t1=$(date +%s.%N)
  simpleFoam -case "$case" >"$case/log.simpleFoam" 2>&1 || { echo "simpleFoam failed" >&2; tail "$case/log.simpleFoam" >&2; exit 1; }
  t2=$(date +%s.%N)
  wall_mesh=$(/usr/bin/python3 -c "print(f'{$t1-$t0:.2f}')")
  wall=$(/usr/bin/python3 -c "print(f'{$t2-$t1:.3f}')")
  cpu=$(grep -o 'ExecutionTime = [0-9.e+-]*' "$case/log.simpleFoam" | tail -1 | awk '{print $3}')
  echo "Re $re, $n x $n: blockMesh ${wall_mesh} s wall, simpleFoam ${wall} s wall (${cpu:-?} s CPU)" >&2
  /usr/bin/python3 - "$case" "$root/tests/data" "$re" "$n" "$wall" "$csv" <<'PY'
import csv, os, re as regex, sys
import numpy as np
case, data, re, n, wall, out = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5]), sys.argv[6]
log = open(f"{case}/log.simpleFoam").read()
m = regex.search(r"solution converged in (\d+) iterations", log)
its = m.group(1) if m else regex.findall(r"^Time = (\d+)", log, regex.M)[-1]
conv = "" if m else " (not converged)"
times = [d for d in os.listdir(case) if regex.fullmatch(r"[0-9.e+-]+", d) and float(d) > 0]
last = max(times, key=float)
txt = open(f"{case}/{last}/U").read()
body = txt[txt.index("internalField"):]
cnt = int(regex.search(r"List<vector>\s*(\d+)", body).group(1))
start = body.index("(", body.index("List<vector>")) + 1
vals = np.array(regex.findall(r"\(([^()]+)\)", body[start:])[:cnt], dtype=object)
U = np.array([[float(c) for c in v.split()] for v in vals])
assert U.shape == (n * n, 3)
ux = U[:, 0].reshape(n, n); uy = U[:, 1].reshape(n, n)   # [j (y), i (x)], blockMesh order x fastest
# nodes: the walls plus the cell centres; wall values u = 1 on the lid, 0 elsewhere
c = np.concatenate(([0.0], (np.arange(n) + 0.5) / n, [1.0]))
def extend(f, lid):
    g = np.zeros((n + 2, n + 2)); g[1:-1, 1:-1] = f; g[-1, :] = lid; return g
Ux, Uy = extend(ux, 1.0), extend(uy, 0.0)
def bilinear(g, x, y):
    i = min(max(np.searchsorted(c, x) - 1, 0), n); j = min(max(np.searchsorted(c, y) - 1, 0), n)
    s = (x - c[i]) / (c[i + 1] - c[i]); t = (y - c[j]) / (c[j + 1] - c[j])
    return (1 - s) * (1 - t) * g[j, i] + s * (1 - t) * g[j, i + 1] + (1 - s) * t * g[j + 1, i] + s * t * g[j + 1, i + 1]
def table(f):
    rows = [l for l in open(f) if not l.startswith("#")]
    return list(csv.DictReader(rows))
flag = {("400", "v", 0.9063), ("3200", "u", 0.4531), ("10000", "u", 0.5)}   # as bench/cavity_accuracy.sh
eu = max(abs(bilinear(Ux, 0.5, float(r["y"])) - float(r[f"u_Re{re}"]))
         for r in table(f"{data}/ghia1982_u_vertical_centerline.csv") if (re, "u", float(r["y"])) not in flag)
ev = max(abs(bilinear(Uy, float(r["x"]), 0.5) - float(r[f"v_Re{re}"]))
         for r in table(f"{data}/ghia1982_v_horizontal_centerline.csv") if (re, "v", float(r["x"])) not in flag)
print(f"| {re} | {n} x {n} | {eu:.4f} | {ev:.4f} | {its}{conv} | {wall:.1f} |")
with open(out, "a") as f:
    f.write(f"{re},{n},{eu:.6g},{ev:.6g},{its},{wall:.6g}\n")
PY
done
