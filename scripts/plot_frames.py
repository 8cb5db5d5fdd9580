#!/usr/bin/python3
"""Frames of a coupled 2-D run over its last light period: OUT_DIR/fields.h5
(output.field_interval > 0) -> OUT_DIR/frames.png, the pressure around the
film in the x-z plane and the film itself, one panel a snapshot.

Usage: /usr/bin/python3 scripts/plot_frames.py OUT_DIR [FRAMES]
FRAMES (default 6): how many snapshots of the last light period to draw.
"""
import json
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1]
frames = int(sys.argv[2]) if len(sys.argv) > 2 else 6
res = json.load(open(os.path.join(out, "results.json")))
period = 1.0 / res["light_frequency_hz"]

with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
    names = sorted(f.keys(), key=lambda s: int(s[1:]))
    # the snapshot times, from the XDMF (the HDF5 groups hold the data)
    import xml.etree.ElementTree as ET
    tree = ET.parse(os.path.join(out, "fields.xdmf"))
    times = [float(t.get("Value")) for t in tree.iter("Time")]
    t_end = times[-1]
    last = [i for i, t in enumerate(times) if t >= t_end - period + 1e-12]
    pick = [last[int(round(q))] for q in np.linspace(0, len(last) - 1, min(frames, len(last)))]
    snaps = []
    for i in pick:
        g = f[names[i]]
        geo = g["geometry"][()]
        p = g["p"][()]
        fx = g["film_geometry"][()] if "film_geometry" in g else None
        snaps.append((times[i], geo, p, fx))

# the grid's node dimensions from the first snapshot's Topology
dims = [int(v) for v in next(tree.iter("Topology")).get("Dimensions").split()]
nk, nj, ni = dims  # nodes along z, y, x
lim = max(np.abs(s[2]).max() for s in snaps)
fig, axes = plt.subplots(1, len(snaps), figsize=(3.2 * len(snaps), 3.4), squeeze=False)
for ax, (t, geo, p, fx) in zip(axes[0], snaps):
    xyz = geo.reshape(nk, nj, ni, 3)[:, 0, :, :]  # the j = 0 node plane
    pc = p.reshape(nk - 1, nj - 1, ni - 1)[:, 0, :]
    m = ax.pcolormesh(xyz[:, :, 0] * 1e3, xyz[:, :, 2] * 1e3, pc, cmap="RdBu_r",
                      vmin=-lim, vmax=lim, shading="flat")
    if fx is not None:
        row = fx[np.isclose(fx[:, 1], fx[0, 1])]  # the film's first row along x
        ax.plot(row[:, 0] * 1e3, row[:, 2] * 1e3, "k-", lw=2)
    ax.set_aspect("equal")
    ax.set_title(f"t = {t * 1e3:.3f} ms ({(t % period) / period:.2f} T)", fontsize=9)
    ax.set_xlabel("x [mm]")
axes[0][0].set_ylabel("z [mm]")
fig.colorbar(m, ax=axes[0].tolist(), shrink=0.8, label="p - p_ambient [Pa]")
fig.suptitle(f"{os.path.basename(os.path.abspath(out))}: pressure around the film over "
             f"its last light period", fontsize=10)
fig.savefig(os.path.join(out, "frames.png"), dpi=100, bbox_inches="tight")
print("wrote", os.path.join(out, "frames.png"))
