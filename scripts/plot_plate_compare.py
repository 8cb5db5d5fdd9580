#!/usr/bin/env python3
"""out/plate_compare/plate_compare_*.csv -> PNG: error against wall time of
the spline and FE plates (bench/plate_compare.sh)."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

folder, png = sys.argv[1], sys.argv[2]
fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
marks = {"film": "o", "square": "s", "tapered": "^"}
colours = {("spline", "0"): "tab:blue", ("fe", "2"): "tab:orange",
           ("fe", "3"): "tab:green"}
names = {("spline", "0"): "spline", ("fe", "2"): "FE P2", ("fe", "3"): "FE P3"}
for g, m in marks.items():
    try:
        rows = list(csv.DictReader(open(f"{folder}/plate_compare_{g}.csv")))
    except FileNotFoundError:
        continue
    rows = rows[:-1]  # the last row is the reference
    for key, colour in colours.items():
        sel = [r for r in rows if (r["model"], r["degree"]) == key]
        if not sel:
            continue
        t = [float(r["t_assembly_s"]) + float(r["t_modes_s"]) for r in sel]
        e = [max(float(r["f_error_max"]), 1e-9) for r in sel]
        axes[0].loglog(t, e, marker=m, color=colour, label=f"{names[key]}, {g}")
        ts = [1e3 * float(r["t_step_s"]) for r in sel]
        ea = [max(float(r["tip_amplitude_error"]), 1e-9) for r in sel]
        axes[1].loglog(ts, ea, marker=m, color=colour, label=f"{names[key]}, {g}")
axes[0].set_xlabel("assembly + five modes [s]")
axes[0].set_ylabel("largest error of f1..f5")
axes[0].set_title("natural frequencies")
axes[1].set_xlabel("one Newmark step [ms]")
axes[1].set_ylabel("error of the resonant tip amplitude")
axes[1].set_title("resonant response")
for a in axes:
    a.grid(True, which="both", alpha=0.3)
axes[0].legend(fontsize=7)
fig.suptitle("Spline against FE plate: error (against P3 on the finest mesh) "
             "and wall time, one core")
fig.tight_layout()
fig.savefig(png, dpi=110)
print("written", png)
