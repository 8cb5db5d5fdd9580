#!/usr/bin/python3
"""The linear plate against the geometrically exact strip over a sweep of
film sizes: the ratio strip / plate of the tip amplitude, the phase lag, the
efficiency, the added mass and the clamp force's swing along z and x, one
group of bars per size.

Usage: scripts/plot_kinematics.py SWEEP_DIR [OUT.png]
  SWEEP_DIR: an lcefsi sweep over scale.factor and film.kinematics
  (its sweep.csv), e.g.
    build/lcefsi sweep scenes/film_air.toml --out out/sweep_kinematics \\
      --set output.field_interval=0 --vary scale.factor=0.5,1,2 \\
      --vary 'film.kinematics="linear","nonlinear"'
Prints the table (markdown) and writes the figure (default
SWEEP_DIR/kinematics.png).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

QUANTITIES = [
    ("tip_amplitude_m", "tip amplitude", 1e3, "mm"),
    ("phase_lag_rad", "phase lag", 1.0, "rad"),
    ("efficiency", "efficiency", 100.0, "%"),
    ("added_mass_ratio", "added mass", 100.0, "%"),
    ("clamp_force_z_amplitude_n", "clamp force swing z", 1e3, "mN"),
    ("clamp_force_x_amplitude_n", "clamp force swing x", 1e3, "mN"),
]


def main():
    sweep = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else f"{sweep}/kinematics.png"
    rows = list(csv.DictReader(open(f"{sweep}/sweep.csv")))
    by = {}
    for r in rows:
        by[(float(r["scale.factor"]), r["film.kinematics"].strip('"'))] = r
    scales = sorted({s for s, _ in by})
    print("| length | quantity | linear plate | exact strip | strip / plate |")
    print("|---|---|---|---|---|")
    fig, ax = plt.subplots(figsize=(8, 4))
    width = 0.8 / len(QUANTITIES)
    for qi, (key, label, factor, unit) in enumerate(QUANTITIES):
        ratios = []
        for s in scales:
            lin = float(by[(s, "linear")][key])
            non = float(by[(s, "nonlinear")][key])
            ratios.append(non / lin)
            print(f"| {5 * s:g} mm | {label} [{unit}] | {lin * factor:.4g} | "
                  f"{non * factor:.4g} | {non / lin:.3f} |")
        ax.bar([i + (qi - len(QUANTITIES) / 2 + 0.5) * width
                for i in range(len(scales))], ratios, width, label=label)
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xticks(range(len(scales)))
    ax.set_xticklabels([f"{5 * s:g} mm film" for s in scales])
    ax.set_yscale("log")
    ax.set_ylabel("exact strip / linear plate")
    ax.set_title("The film in air (2-D section): what the exact kinematics "
                 "change")
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"written {out}")


if __name__ == "__main__":
    main()
