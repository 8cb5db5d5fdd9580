#!/usr/bin/python3
"""The film-in-gas study of docs/cases/film_air.md (paper Fig. 7):
SWEEP_DIR/sweep.csv of `lcefsi sweep scenes/film_air.toml --vary
scale.factor=... --vary gas.pressure:fluid.beta:effects.fluid=... --vary
effects.structural_damping:light.surface_strain=...` ->

  SWEEP_DIR/film_histories.png  tip history per pressure, a panel per size
                                (damped film; vacuum dashed), time in light
                                periods
  SWEEP_DIR/film_pressure.png   tip amplitude over the vacuum one, phase lag,
                                efficiency, fluid-loaded resonance over f_1
                                and the gas's quality factor against pressure
  SWEEP_DIR/film_table.md       the table of docs/cases/film_air.md

Usage: /usr/bin/python3 scripts/plot_film_sweep.py SWEEP_DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "sweep.csv"))))


def num(r, k):
    try:
        return float(r[k])
    except (KeyError, TypeError, ValueError):
        return None


def is_true(v):
    return str(v).strip().lower() == "true"


sizes = sorted({num(r, "scale.factor") for r in rows})
pressures = sorted({num(r, "gas.pressure") for r in rows if is_true(r["effects.fluid"])},
                   reverse=True)


def case(size, damped, pressure=None):
    """The row of a size, damping and pressure (None: vacuum)."""
    for r in rows:
        if num(r, "scale.factor") != size or is_true(r["effects.structural_damping"]) != damped:
            continue
        if pressure is None and not is_true(r["effects.fluid"]):
            return r
        if pressure is not None and is_true(r["effects.fluid"]) and num(r, "gas.pressure") == pressure:
            return r
    return None


def history(r):
    with open(os.path.join(out, r["case"], "probes.csv")) as f:
        p = list(csv.DictReader(f))
    f1 = num(r, "light_frequency_hz")
    return ([float(x["time_s"]) * f1 for x in p],
            [float(x["tip_displacement_m"]) * 1e3 for x in p])


def length_mm(size):
    return 5.0 * size


# tip histories, a panel per size (paper Fig. 7)
fig, axes = plt.subplots(1, len(sizes), figsize=(4.4 * len(sizes), 3.6), squeeze=False)
colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
for ax, size in zip(axes[0], sizes):
    for i, p in enumerate(pressures):
        r = case(size, True, p)
        if r and r["exit_status"] in ("0", "2"):
            t, w = history(r)
            ax.plot(t, w, color=colors[i % len(colors)], lw=1.0, label=f"{p:g} Pa")
    r = case(size, True)
    if r:
        t, w = history(r)
        ax.plot(t, w, "k--", lw=1.0, label="vacuum")
    ax.set_title(f"L = {length_mm(size):g} mm, h = {50 * size:g} um", fontsize=10)
    ax.set_xlabel("time [light periods]")
    ax.set_ylabel("tip deflection [mm]")
    ax.grid(True, alpha=0.3)
if axes[0][0].get_legend_handles_labels()[0]:
    axes[0][0].legend(fontsize=7)
fig.suptitle("LCE film lit at its vacuum resonance, damped (Kelvin-Voigt 2.5e-4 s)", fontsize=10)
fig.tight_layout()
fig.savefig(os.path.join(out, "film_histories.png"), dpi=110)

# against pressure
panels = [("amplitude", "tip amplitude / vacuum [-]"), ("phase", "phase lag [rad]"),
          ("efficiency", "fluid work / photo work [-]"),
          ("resonance", "f_R / f_1 [-]"), ("q", "gas quality factor [-]")]
fig, axes = plt.subplots(1, len(panels), figsize=(3.6 * len(panels), 3.4), squeeze=False)
for j, size in enumerate(sizes):
    for damped, style in ((True, "o-"), (False, "s--")):
        vac = case(size, damped)
        pts = {k: [] for k, _ in panels}
        for p in pressures:
            r = case(size, damped, p)
            if not r or r["exit_status"] not in ("0", "2"):
                continue
            a, av = num(r, "tip_amplitude_m"), num(vac, "tip_amplitude_m") if vac else None
            if a and av:
                pts["amplitude"].append((p, a / av))
            if num(r, "phase_lag_rad") is not None:
                pts["phase"].append((p, num(r, "phase_lag_rad")))
            if num(r, "efficiency") is not None and damped:
                pts["efficiency"].append((p, num(r, "efficiency")))
            fr, f1 = num(r, "fluid_resonance_hz"), num(r, "light_frequency_hz")
            if fr and f1:
                pts["resonance"].append((p, fr / f1))
            if num(r, "gas_quality_factor"):
                pts["q"].append((p, num(r, "gas_quality_factor")))
        label = f"L {length_mm(size):g} mm{'' if damped else ', undamped'}"
        for ax, (k, _) in zip(axes[0], panels):
            if pts[k]:
                ax.plot([x for x, _ in pts[k]], [y for _, y in pts[k]], style,
                        color=colors[j % len(colors)], ms=4, label=label)
for ax, (k, lab) in zip(axes[0], panels):
    ax.set_xscale("log")
    ax.set_xlabel("ambient pressure [Pa]")
    ax.set_ylabel(lab)
    ax.grid(True, alpha=0.3)
    if k == "q":
        ax.set_yscale("log")
if axes[0][0].get_legend_handles_labels()[0]:
    axes[0][0].legend(fontsize=6)
fig.tight_layout()
fig.savefig(os.path.join(out, "film_pressure.png"), dpi=110)

# the table of docs/cases/film_air.md
lines = ["| L [mm] | damping | pressure [Pa] | amplitude [mm] | / vacuum | phase lag [rad] "
         "| efficiency | added mass | f_R [Hz] | Q gas | Q | clamp x mean [N] | case wall [s] |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
for size in sizes:
    for damped in (True, False):
        vac = case(size, damped)
        for p in pressures + [None]:
            r = case(size, damped, p)
            if not r:
                continue

            def f(k, fmt):
                v = num(r, k)
                return fmt.format(v) if v is not None else "-"
            ratio = "-"
            if vac and num(r, "tip_amplitude_m") and num(vac, "tip_amplitude_m"):
                ratio = f"{num(r, 'tip_amplitude_m') / num(vac, 'tip_amplitude_m'):.4f}"
            ok = r["exit_status"] in ("0", "2")
            lines.append(
                f"| {length_mm(size):g} | {'on' if damped else 'off'} | "
                f"{'vacuum' if p is None else f'{p:g}'} | "
                + (f"{num(r, 'tip_amplitude_m') * 1e3:.4f} | " if ok
                   else ("not run | " if not r["exit_status"] else "failed | "))
                + f"{ratio} | {f('phase_lag_rad', '{:.3f}')} | {f('efficiency', '{:.4f}')} | "
                f"{f('added_mass_ratio', '{:.4f}')} | {f('fluid_resonance_hz', '{:.1f}')} | "
                f"{f('gas_quality_factor', '{:.3g}')} | {f('quality_factor', '{:.3g}')} | "
                f"{f('clamp_force_x_mean_n', '{:.3g}')} | {f('wall_time_s.total', '{:.0f}')} |")
open(os.path.join(out, "film_table.md"), "w").write("\n".join(lines) + "\n")
print("wrote film_histories.png, film_pressure.png, film_table.md in", out)
