#!/usr/bin/env python3
"""Error of the oscillating-cylinder force against wall time, from
bench/oscillating_cylinder_cost.sh's CSV. Usage:
    /usr/bin/python3 scripts/plot_oscillation_cost.py CSV PNG"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open(sys.argv[1])))
fig, ax = plt.subplots(figsize=(6, 4))
for spp in sorted({r["steps_per_period"] for r in rows}, key=int):
    sel = [r for r in rows if r["steps_per_period"] == spp]
    sel.sort(key=lambda r: float(r["wall_s"]))
    ax.loglog([float(r["wall_s"]) for r in sel],
              [abs(float(r["amplitude_error"])) for r in sel], "o-",
              label=f"{spp} steps a period")
    for r in sel:
        ax.annotate(f'{r["around"]}x{r["radial"]}',
                    (float(r["wall_s"]), abs(float(r["amplitude_error"]))),
                    fontsize=7)
ax.set_xlabel("wall time [s]")
ax.set_ylabel("|force amplitude error| against Stokes")
ax.set_title("Oscillating cylinder, Re 26: accuracy against cost")
ax.grid(True, which="both", alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
