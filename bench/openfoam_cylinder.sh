#!/usr/bin/env bash
# Flow past a circular cylinder at Re 100 with OpenFOAM's pimpleFoam, side by
# side with scenes/cylinder_re100.toml: build the case in a temp dir, run
# blockMesh and pimpleFoam (one process) to t = 150, and from the lift
# coefficient over the second half (t 75-150) print the Strouhal number, the
# mean drag coefficient and the lift amplitude with the solver's wall time.
# Usage: bench/openfoam_cylinder.sh [CELLS_AROUND CELLS_RADIAL]   (default 128 96)
# Appends a CSV row cells_around,cells_radial,strouhal,cd_mean,cl_amplitude,wall_s
# to $LCEFSI_BENCH_CSV (default out/bench/openfoam_cylinder.csv; header if new).
# LCEFSI_OF_KEEP=1 keeps the case directory (path printed to stderr).
# Needs OpenFOAM v1912 from Debian: apt-get install openfoam (pimpleFoam,
# blockMesh on PATH; its etc/bashrc is not sourced, WM_PROJECT_DIR is set here).
#
# The grid is our O-grid (src/fluid/generators.cpp, o_grid_nodes with the
# scene's first_spacing 0): radius 0.5 (D = 1), outer radius 15, nodes evenly
# spaced in angle with one on the wake axis (angle 0), radial nodes
# r_k = 0.5 g^k with g = 30^(1/CELLS_RADIAL), span 0.1 (one cell, empty front and
# back). blockMesh: four 90-degree blocks (CELLS_AROUND/4 cells each, arc
# edges), radial simpleGrading = last/first cell = g^(CELLS_RADIAL-1), which is
# the same geometric series, so the nodes coincide with ours (the script
# prints the largest node offset from the exact positions to stderr). Our grid
# is in x-z with z across the stream; here x-y with y across.
# Flow: U = (1 0 0), nu = 0.01 (Re = U D / nu = 100), laminar.
# Settings and why:
#   far field: U freestreamVelocity, p freestreamPressure (value (1 0 0) and
#     0): inflow fixes U, outflow lets it out with p fixed, the OpenFOAM
#     counterpart of our characteristic far field.
#   cylinder: noSlip, p zeroGradient.
#   start: internalField U = (1 0.2 0), the tilted start of our scene
#     (initial_velocity = [1, 0, 0.2]); it breaks the symmetry so shedding
#     starts, and the far field washes it out.
#   ddt backward (second order), div(phi,U) Gauss linearUpwind grad(U), grad
#     and laplacian Gauss linear (orthogonal O-grid, no correction needed).
#   PIMPLE nOuterCorrectors 2, nCorrectors 2, no relaxation; p GAMG (tol 1e-6,
#     relTol 0.01; pFinal relTol 0), U smoothSolver symGaussSeidel (tol 1e-6).
#   fixed dt 0.1 to t = 150 (our scene's dt), one process.
#   forceCoeffs on the cylinder: rhoInf 1, magUInf 1, lRef 1, Aref = span * 1
#     = 0.1, drag along x, lift along y, every step.
# Strouhal: St = f D / U with f = (number of upward zero crossings of
# C_L - mean - 1) / (time between the first and last), crossings interpolated
# linearly; C_D mean and C_L amplitude = (max - min) / 2 over t 75-150.
set -euo pipefail
nt=${1:-128}; nr=${2:-96}
root=$(cd "$(dirname "$0")/.." && pwd)
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
for c in pimpleFoam blockMesh; do
  command -v "$c" >/dev/null || { echo "openfoam_cylinder.sh: '$c' not on PATH: apt-get install openfoam" >&2; exit 1; }
done
[ $((nt % 4)) -eq 0 ] || { echo "openfoam_cylinder.sh: CELLS_AROUND must be a multiple of 4 (four blocks)" >&2; exit 1; }
csv=${LCEFSI_BENCH_CSV:-$root/out/bench/openfoam_cylinder.csv}
mkdir -p "$(dirname "$csv")"
[ -f "$csv" ] || echo "cells_around,cells_radial,strouhal,cd_mean,cl_amplitude,wall_s" >"$csv"
work=$(mktemp -d)
if [ -n "${LCEFSI_OF_KEEP:-}" ]; then echo "case kept in $work" >&2; else trap 'rm -rf "$work"' EXIT; fi
case=$work/cylinder_${nt}x${nr}
mkdir -p "$case/system" "$case/constant" "$case/0"
R=0.5; Ro=15.0; span=0.1

header() {  # FoamFile header: class object
  printf 'FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n    object %s;\n}\n' "$1" "$2"
}

# blockMeshDict: vertices 0-3 inner circle, 4-7 outer circle at angles 0, 90,
# 180, 270 degrees (z = 0), 8-15 the same at z = span; block q spans angles
# 90q..90(q+1), local x1 radial (graded), x2 counter-clockwise, x3 = z.
/usr/bin/python3 - "$nt" "$nr" "$R" "$Ro" "$span" >"$case/system/blockMeshDict.body" <<'PY'
import math, sys
nt, nr, R, Ro, span = int(sys.argv[1]), int(sys.argv[2]), *map(float, sys.argv[3:6])
g = (Ro / R) ** (1.0 / nr)            # our constant radial growth ratio
grading = g ** (nr - 1)               # blockMesh: last cell / first cell
pt = lambda r, a, z: f"({r * math.cos(a):.15g} {r * math.sin(a):.15g} {z:.15g})"
ang = [k * math.pi / 2 for k in range(4)]
print("scale 1;\nvertices\n(")
for z in (0.0, span):
    for r in (R, Ro):
        for a in ang:
            print("    " + pt(r, a, z))
print(");\nblocks\n(")
for q in range(4):
    i0, i1, o0, o1 = q, (q + 1) % 4, 4 + q, 4 + (q + 1) % 4
    print(f"    hex ({i0} {o0} {o1} {i1} {i0 + 8} {o0 + 8} {o1 + 8} {i1 + 8}) ({nr} {nt // 4} 1) simpleGrading ({grading:.15g} 1 1)")
print(");\nedges\n(")
for q in range(4):
    for base, r in ((0, R), (4, Ro)):
        for zo, z in ((0, 0.0), (8, span)):
            a, b = base + q + zo, base + (q + 1) % 4 + zo
            print(f"    arc {a} {b} {pt(r, ang[q] + math.pi / 4, z)}")
print(");\nboundary\n(")
print("    cylinder { type wall; faces (" + " ".join(f"({q} {(q + 1) % 4} {(q + 1) % 4 + 8} {q + 8})" for q in range(4)) + "); }")
print("    farfield { type patch; faces (" + " ".join(f"({4 + q} {4 + q + 8} {4 + (q + 1) % 4 + 8} {4 + (q + 1) % 4})" for q in range(4)) + "); }")
fb = [f"({q} {(q + 1) % 4} {4 + (q + 1) % 4} {4 + q})" for q in range(4)] + \
     [f"({q + 8} {4 + q + 8} {4 + (q + 1) % 4 + 8} {(q + 1) % 4 + 8})" for q in range(4)]
print("    frontAndBack { type empty; faces (" + " ".join(fb) + "); }")
print(");\nmergePatchPairs ();")
PY
{ header dictionary blockMeshDict; cat "$case/system/blockMeshDict.body"; } >"$case/system/blockMeshDict"
rm "$case/system/blockMeshDict.body"
{ header dictionary controlDict; cat <<EOF
application pimpleFoam;
startFrom startTime;
startTime 0;
stopAt endTime;
endTime 150;
deltaT 0.1;
writeControl runTime;
writeInterval 150;
purgeWrite 0;
writeFormat ascii;
writePrecision 10;
writeCompression off;
timeFormat general;
timePrecision 8;
runTimeModifiable false;
adjustTimeStep no;
functions
{
    forceCoeffs1
    {
        type forceCoeffs;
        libs ("libforces.so");
        writeControl timeStep;
        writeInterval 1;
        log false;
        patches (cylinder);
        rho rhoInf;
        rhoInf 1;
        CofR (0 0 0);
        liftDir (0 1 0);
        dragDir (1 0 0);
        pitchAxis (0 0 1);
        magUInf 1;
        lRef 1;
        Aref $span;
    }
}
EOF
} >"$case/system/controlDict"
{ header dictionary fvSchemes; cat <<'EOF'
ddtSchemes { default backward; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default none;
    div(phi,U) Gauss linearUpwind grad(U);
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
    p { solver GAMG; smoother GaussSeidel; tolerance 1e-6; relTol 0.01; }
    pFinal { $p; relTol 0; }
    "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-6; relTol 0; }
}
PIMPLE
{
    momentumPredictor yes;
    nOuterCorrectors 2;
    nCorrectors 2;
    nNonOrthogonalCorrectors 0;
}
EOF
} >"$case/system/fvSolution"
{ header dictionary transportProperties; echo "transportModel Newtonian;"; echo "nu 0.01;"; } >"$case/constant/transportProperties"
{ header dictionary turbulenceProperties; echo "simulationType laminar;"; } >"$case/constant/turbulenceProperties"
{ header volVectorField U; cat <<'EOF'
dimensions [0 1 -1 0 0 0 0];
internalField uniform (1 0.2 0);
boundaryField
{
    cylinder { type noSlip; }
    farfield { type freestreamVelocity; freestreamValue uniform (1 0 0); }
    frontAndBack { type empty; }
}
EOF
} >"$case/0/U"
{ header volScalarField p; cat <<'EOF'
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    cylinder { type zeroGradient; }
    farfield { type freestreamPressure; freestreamValue uniform 0; }
    frontAndBack { type empty; }
}
EOF
} >"$case/0/p"

t0=$(date +%s.%N)
blockMesh -case "$case" >"$case/log.blockMesh" 2>&1 || { echo "blockMesh failed" >&2; tail "$case/log.blockMesh" >&2; exit 1; }
t1=$(date +%s.%N)
# how far blockMesh's nodes are from our generator's (relative to the local radial spacing)
/usr/bin/python3 - "$case" "$nt" "$nr" "$R" "$Ro" <<'PY' >&2
import math, re, sys
import numpy as np
case, nt, nr, R, Ro = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
txt = open(f"{case}/constant/polyMesh/points").read()
body = txt[txt.index("(", txt.index("}")) + 1:]
P = np.array([[float(c) for c in v.split()] for v in re.findall(r"\(([^()]+)\)", body)])
g = (Ro / R) ** (1.0 / nr)
r = np.hypot(P[:, 0], P[:, 1]); a = np.arctan2(P[:, 1], P[:, 0])
k = np.round(np.log(r / R) / np.log(g)); i = np.round(a / (2 * math.pi / nt))
re_, ae = R * g ** k, i * 2 * math.pi / nt
dev = np.hypot(P[:, 0] - re_ * np.cos(ae), P[:, 1] - re_ * np.sin(ae)) / (R * g ** k * (g - 1))
print(f"O-grid {nt} x {nr}: radial growth {g:.8f}, first cell {R * (g - 1):.6g}, "
      f"largest node offset from ours {dev.max():.2e} of the local radial spacing")
PY
pimpleFoam -case "$case" >"$case/log.pimpleFoam" 2>&1 || { echo "pimpleFoam failed" >&2; tail "$case/log.pimpleFoam" >&2; exit 1; }
t2=$(date +%s.%N)
wall_mesh=$(/usr/bin/python3 -c "print(f'{$t1-$t0:.2f}')")
wall=$(/usr/bin/python3 -c "print(f'{$t2-$t1:.3f}')")
cpu=$(grep -o 'ExecutionTime = [0-9.e+-]*' "$case/log.pimpleFoam" | tail -1 | awk '{print $3}')
echo "cylinder ${nt} x ${nr}: blockMesh ${wall_mesh} s wall, pimpleFoam ${wall} s wall (${cpu:-?} s CPU)" >&2
echo "| grid | St | C_D mean | C_L amplitude | wall [s] |"
echo "|---|---|---|---|---|"
/usr/bin/python3 - "$case" "$nt" "$nr" "$wall" "$csv" <<'PY'
import glob, sys
import numpy as np
case, nt, nr, wall, out = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), sys.argv[5]
files = sorted(glob.glob(f"{case}/postProcessing/forceCoeffs1/*/*.dat"))
assert files, "no forceCoeffs output"
cols, rows = None, []
for f in files:
    for line in open(f):
        if line.startswith("#"):
            h = line[1:].split()
            if h and h[0] == "Time":
                cols = h
        elif line.strip():
            rows.append([float(v) for v in line.split()])
d = np.array(rows); t = d[:, 0]
cd, cl = d[:, cols.index("Cd")], d[:, cols.index("Cl")]
w = t >= 75.0 - 1e-9
t, cd, cl = t[w], cd[w], cl[w]
x = cl - cl.mean()
up = [t[j] - x[j] * (t[j + 1] - t[j]) / (x[j + 1] - x[j]) for j in range(len(x) - 1) if x[j] < 0.0 <= x[j + 1]]
D, U = 1.0, 1.0
st = (len(up) - 1) / (up[-1] - up[0]) * D / U if len(up) > 1 else float("nan")
amp = 0.5 * (cl.max() - cl.min())
print(f"| {nt} x {nr} | {st:.4f} | {cd.mean():.4f} | {amp:.4f} | {wall:.1f} |")
with open(out, "a") as f:
    f.write(f"{nt},{nr},{st:.6g},{cd.mean():.6g},{amp:.6g},{wall:.6g}\n")
PY
