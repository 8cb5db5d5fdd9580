#!/usr/bin/python3
"""What accuracy costs in time, unsteady: error against wall time.

Usage: /usr/bin/python3 scripts/plot_error_cost.py TG_OUTPUT [PNG]
TG_OUTPUT is the printed output of build/bench/bench_taylor_green (its
"csv,dt,drop,subiterations,wall,error_time,error_exact" lines are read);
one line per time step, one point per sub-iteration tolerance.
"""
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

src = sys.argv[1]
png = sys.argv[2] if len(sys.argv) > 2 else "taylor_green_cost.png"
rows = defaultdict(list)
for line in open(src):
    if line.startswith("csv,"):
        _, dt, tol, subits, wall, err_t, err = line.strip().split(",")
        rows[float(dt)].append((float(wall), float(err_t), float(tol)))
fig, ax = plt.subplots(figsize=(6, 4.5))
for dt, pts in sorted(rows.items(), reverse=True):
    pts.sort()
    ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=f"dt = {dt:g}")
    for w, e, tol in pts:
        ax.annotate(f"{tol:.0e}", (w, e), textcoords="offset points", xytext=(3, 3), fontsize=7)
ax.set_xlabel("wall time to t = 1 [s] (one core)")
ax.set_ylabel("RMS velocity error from time step and sub-iterations")
ax.set_title("Taylor-Green 32^2: error against cost (labels: sub-iteration drop)")
ax.legend()
ax.grid(True, which="both", alpha=0.3)
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"wrote {png}")
