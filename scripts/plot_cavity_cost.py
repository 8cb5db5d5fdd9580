#!/usr/bin/python3
"""What accuracy costs: cavity error against Ghia versus wall time.

Usage: /usr/bin/python3 scripts/plot_cavity_cost.py [CSV] [PNG]
CSV as written by bench/cavity_accuracy.sh (default out/bench/cavity_accuracy.csv).
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

src = sys.argv[1] if len(sys.argv) > 1 else "out/bench/cavity_accuracy.csv"
png = sys.argv[2] if len(sys.argv) > 2 else src.replace(".csv", ".png")
rows = defaultdict(list)
for r in csv.DictReader(open(src)):
    rows[r["re"]].append(r)
fig, ax = plt.subplots(figsize=(6, 4.5))
for re, rs in sorted(rows.items(), key=lambda kv: float(kv[0])):
    rs.sort(key=lambda r: float(r["wall_s"]))
    t = [float(r["wall_s"]) for r in rs]
    e = [max(float(r["err_u"]), float(r["err_v"])) for r in rs]
    ax.loglog(t, e, "o-", label=f"Re {re}")
    for r, ti, ei in zip(rs, t, e):
        ax.annotate(f"{r['n']}^2", (ti, ei), textcoords="offset points", xytext=(4, 4), fontsize=8)
ax.set_xlabel("wall time [s] (one core)")
ax.set_ylabel("max |u - Ghia| on the centre lines [lid speeds]")
ax.set_title("Lid-driven cavity: accuracy against cost")
ax.grid(True, which="both", alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"plot: {png}")
