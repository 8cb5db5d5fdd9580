#!/usr/bin/python3
"""What the coupling costs on Wall's flap: coupling iterations and fluid
sub-iterations a step and wall time for each acceleration and loop, with the
tip amplitude each gives (one figure, three panels).

Usage: /usr/bin/python3 scripts/plot_flap_coupling.py [CSV] [PNG]
CSV as written by bench/flap_coupling.sh (default out/bench/flap_coupling.csv).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

src = sys.argv[1] if len(sys.argv) > 1 else "out/bench/flap_coupling.csv"
png = sys.argv[2] if len(sys.argv) > 2 else src.replace(".csv", ".png")
rows = list(csv.DictReader(open(src)))
if not rows:
    sys.exit(f"{src}: no rows (did bench/flap_coupling.sh run?)")
names = [r["variant"] for r in rows]
y = list(range(len(rows)))[::-1]
fig, axes = plt.subplots(1, 3, figsize=(12, 0.45 * len(rows) + 1.8), sharey=True)
it = [float(r["coupling_iterations_mean"]) for r in rows]
sub = [float(r["fluid_subiterations_mean"]) for r in rows]
wall = [float(r["wall_s"]) for r in rows]
amp = [1e3 * float(r["tip_amplitude_m"]) for r in rows]
axes[0].barh(y, it, color="tab:blue")
axes[0].axvline(5, color="k", ls="--", lw=0.8)
axes[0].set_xlabel("coupling iterations a step (mean; goal <= 5)")
axes[1].barh(y, sub, color="tab:orange")
axes[1].set_xlabel("fluid sub-iterations (cycles) a step")
axes[2].barh(y, wall, color="tab:green")
for yi, w, a in zip(y, wall, amp):
    axes[2].annotate(f"tip {a:.3f} mm", (w, yi), textcoords="offset points",
                     xytext=(3, -3), fontsize=8)
axes[2].set_xlabel("wall time [s] (one core)")
axes[2].set_xlim(0, 1.35 * max(wall))
axes[0].set_yticks(y)
axes[0].set_yticklabels(names, fontsize=8)
fig.suptitle("Wall's flap: cost of the coupling per acceleration and loop "
             "(bench/flap_coupling.sh)", fontsize=10)
fig.tight_layout()
fig.savefig(png, dpi=110)
print(f"wrote {png}")
