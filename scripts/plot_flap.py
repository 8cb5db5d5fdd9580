#!/usr/bin/python3
"""Pictures of a coupled 2-D run (Wall's flap): flap.png with the tip history
against the published band, the grid around the bent flap, and the pressure
and streamwise velocity at the last step (as the seed's Figs. 4-5).

Usage: /usr/bin/python3 scripts/plot_flap.py OUT_DIR
Reads probes.csv, results.json, plane_nodes.csv and plane_cells.csv.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "out/wall_flap"
res = json.load(open(os.path.join(out, "results.json")))
with open(os.path.join(out, "probes.csv")) as f:
    rows = list(csv.DictReader(f))
t = np.array([float(r["time_s"]) for r in rows])
w = np.array([float(r["tip_displacement_m"]) for r in rows])


def table(name):
    with open(os.path.join(out, name)) as f:
        r = list(csv.DictReader(f))
    return {k: np.array([float(x[k]) for x in r]) for k in r[0]}


nodes, cells = table("plane_nodes.csv"), table("plane_cells.csv")
ni, nk = int(nodes["i"].max()) + 1, int(nodes["k"].max()) + 1
x = nodes["x_m"].reshape(nk, ni) * 100  # cm
z = nodes["z_m"].reshape(nk, ni) * 100
p = cells["p_pa"].reshape(nk - 1, ni - 1)
u = cells["u1_m_s"].reshape(nk - 1, ni - 1)

# the bodies: block outlines, and the flap as the grid line it lies on
# (found on the grid's unmoved left column and bottom row)
bodies = []
try:
    import tomllib

    with open(os.path.join(out, "scene.toml"), "rb") as f:
        bodies = tomllib.load(f).get("fluid", {}).get("body", [])
except (ImportError, OSError):
    pass


def draw_bodies(a):
    for b in bodies:
        (x0, _, z0), (x1, _, z1) = b["min"], b["max"]
        if b.get("type") == "block":
            a.fill([x0 * 100, x1 * 100, x1 * 100, x0 * 100],
                   [z0 * 100, z0 * 100, z1 * 100, z1 * 100], color="k")
        else:
            k0 = int(np.argmin(np.abs(z[:, 0] - z0 * 100)))
            i0 = int(np.argmin(np.abs(x[0] - x0 * 100)))
            i1 = int(np.argmin(np.abs(x[0] - x1 * 100)))
            a.plot(x[k0, i0:i1 + 1], z[k0, i0:i1 + 1], color="k", lw=1.5)


fig, ax = plt.subplots(2, 2, figsize=(12, 7))
a = ax[0, 0]
a.plot(t, w * 100, lw=0.8)
a.axhspan(-1.34, -1.10, color="0.9")
a.axhspan(1.10, 1.34, color="0.9", label="published amplitude 1.10-1.34 cm")
a.axvspan(*res["steady_window_s"], color="C1", alpha=0.08, label="window")
period = res.get("period_s")
a.set_title(
    f"tip: amplitude {res['tip_amplitude_m'] * 100:.3g} cm, period "
    + (f"{period:.3g} s" if period else "-")
    + " (published 0.31-0.36 s)"
)
a.set_xlabel("time [s]")
a.set_ylabel("tip displacement [cm]")
a.legend(loc="lower left", fontsize=8)

a = ax[0, 1]
for k in range(nk):
    a.plot(x[k], z[k], color="0.4", lw=0.3)
for i in range(ni):
    a.plot(x[:, i], z[:, i], color="0.4", lw=0.3)
a.set_xlim(4, 12)
a.set_ylim(3, 9)
a.set_aspect("equal")
draw_bodies(a)
a.set_title(f"grid at t = {t[-1]:.3g} s")
for a, f, label in ((ax[1, 0], p, "pressure [Pa]"), (ax[1, 1], u, "u [m/s]")):
    m = a.pcolormesh(x, z, f, shading="flat", cmap="RdBu_r")
    fig.colorbar(m, ax=a, label=label)
    draw_bodies(a)
    a.set_aspect("equal")
    a.set_xlabel("x [cm]")
    a.set_ylabel("z [cm]")
fig.tight_layout()
png = os.path.join(out, "flap.png")
fig.savefig(png, dpi=110)
print(f"plot: {png}")
