#!/usr/bin/python3
"""What the fluid solvers cost: accuracy against wall time, lcefsi's three
pseudo-time solvers beside OpenFOAM, on the cavity (Re 100, 1000) and the
cylinder (Re 100).

Usage: /usr/bin/python3 scripts/plot_solver_cost.py [CSV] [PNG]
CSV: docs/data/solver_cost.csv (its header says how each row was measured);
PNG: docs/solver_cost.png.
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

src = sys.argv[1] if len(sys.argv) > 1 else "docs/data/solver_cost.csv"
png = sys.argv[2] if len(sys.argv) > 2 else "docs/solver_cost.png"
rows = defaultdict(lambda: defaultdict(list))
for r in csv.DictReader(l for l in open(src) if not l.startswith("#")):
    rows[r["case"]][r["solver"]].append(r)
style = {
    "af_adi": ("AF-ADI alone (the paper's)", "s-", "tab:gray"),
    "multigrid": ("FAS multigrid", "o-", "tab:blue"),
    "multigrid_extrapolate": ("FAS multigrid, extrapolated start", "o:", "tab:cyan"),
    "multigrid_one_cycle": ("FAS multigrid, extrapolated, drop 1e-1 (one cycle a step)", "o", "tab:purple"),
    "newton_krylov": ("Newton-Krylov (AF-ADI preconditioner)", "^-", "tab:green"),
    "openfoam": ("OpenFOAM v1912", "D--", "tab:red"),
}
panels = [
    ("cavity_re100", "Cavity, Re 100"),
    ("cavity_re1000", "Cavity, Re 1000"),
    ("cylinder_re100", "Cylinder, Re 100, dt 0.1 to t = 150"),
]
fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
for ax, (case, title) in zip(axes, panels):
    for solver, (label, fmt, colour) in style.items():
        rs = sorted(rows[case].get(solver, []), key=lambda r: float(r["wall_s"]))
        if not rs:
            continue
        t = [float(r["wall_s"]) for r in rs]
        e = [float(r["error"]) for r in rs]
        ax.plot(t, e, fmt, color=colour, label=label)
        for r, ti, ei in zip(rs, t, e):
            ax.annotate(r["grid"], (ti, ei), textcoords="offset points",
                        xytext=(4, 4), fontsize=7, color=colour)
    ax.set_xscale("log")
    ax.set_xlabel("wall time [s], one core")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    if case.startswith("cavity"):
        ax.set_yscale("log")
        ax.set_ylabel("max |u - Ghia| on the vertical centre line")
    else:
        ax.axhspan(0.160, 0.165, color="0.85", label="published St")
        ax.set_ylabel("Strouhal number")
axes[0].legend(fontsize=8)
axes[2].legend(fontsize=8)
fig.tight_layout()
fig.savefig(png, dpi=110)
print(f"plot: {png}")
