#!/usr/bin/python3
"""Plot an lcefsi sweep: SWEEP_DIR/sweep.csv -> SWEEP_DIR/sweep.png.

Usage: /usr/bin/python3 scripts/plot_sweep.py SWEEP_DIR [X_KEY]
`lcefsi sweep` calls it when it ends. The x axis is X_KEY (default: the
first varied key that is a number); a line per value of the other varied
keys; a panel per result among tip amplitude, phase lag, efficiency and the
fluid-loaded resonance and quality factor that the cases report.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1]
with open(os.path.join(out, "sweep.csv")) as f:
    reader = csv.reader(f)
    header = next(reader)
    rows = [dict(zip(header, r)) for r in reader]
varied = header[1:header.index("exit_status")]


def number(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


numeric = [k for k in varied if all(number(r[k]) is not None for r in rows)]
x_key = sys.argv[2] if len(sys.argv) > 2 else (numeric[0] if numeric else varied[0])
others = [k for k in varied if k != x_key]
panels = [
    ("tip_amplitude_m", "tip amplitude [mm]", 1e3),
    ("phase_lag_rad", "phase lag [rad]", 1.0),
    ("efficiency", "fluid work / photo work [-]", 1.0),
    ("fluid_resonance_hz", "fluid-loaded resonance [Hz]", 1.0),
    ("quality_factor", "quality factor [-]", 1.0),
]
panels = [p for p in panels if any(number(r.get(p[0])) is not None for r in rows)]
if not panels:
    panels = [(k, k, 1.0) for k in header[header.index("exit_status") + 1:]
              if any(number(r.get(k)) is not None for r in rows)][:3]

groups = {}
for r in rows:
    groups.setdefault(tuple(r[k] for k in others), []).append(r)

fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.6),
                         squeeze=False)
xs = [number(r[x_key]) for r in rows if number(r[x_key]) is not None]
log_x = bool(xs) and min(xs) > 0 and max(xs) / min(xs) > 20
for ax, (key, label, scale) in zip(axes[0], panels):
    for g, members in groups.items():
        pts = [(number(r[x_key]), number(r.get(key))) for r in members]
        pts = sorted(p for p in pts if p[0] is not None and p[1] is not None)
        if not pts:
            continue
        name = ", ".join(f"{k.split('.')[-1]}={v}" for k, v in zip(others, g))
        ax.plot([p[0] for p in pts], [p[1] * scale for p in pts], "o-",
                label=name or None)
    if log_x:
        ax.set_xscale("log")
    ax.set_xlabel(x_key)
    ax.set_ylabel(label)
    ax.grid(True, alpha=0.3)
    if others and len(groups) > 1:
        ax.legend(fontsize=7)
fig.suptitle(f"lcefsi sweep: {os.path.basename(os.path.abspath(out))}", fontsize=10)
fig.tight_layout()
fig.savefig(os.path.join(out, "sweep.png"), dpi=110)
print(f"wrote {os.path.join(out, 'sweep.png')}")
if any(math.isnan(v) for v in xs):
    sys.exit(1)
