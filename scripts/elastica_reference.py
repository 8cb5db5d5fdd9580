#!/usr/bin/python3
"""The elastica of a cantilever under a tip load of fixed direction, by
shooting: theta'' = -k cos(theta) on s in [0, 1] (s the arc length over L,
theta the slope, k = P L^2 / (E I)), theta(0) = 0 at the clamp and
theta'(1) = 0 at the free tip; x' = cos(theta), w' = sin(theta). RK4 on n
steps, bisection on theta'(0) in [0, k] (the moment at the clamp is P times
the tip's abscissa, at most P L). Prints k, w/L and u/L = 1 - x(1) beside
tests/data/mattiasson1981_cantilever_tip_load.csv (Mattiasson 1981).

Usage: /usr/bin/python3 scripts/elastica_reference.py [CSV] [STEPS]
"""
import csv
import sys

import numpy as np


def integrate(k, slope0, n):
    """theta, theta', x, w at s = 1 from theta(0) = 0, theta'(0) = slope0."""
    h = 1.0 / n

    def f(y):
        return np.array([y[1], -k * np.cos(y[0]), np.cos(y[0]), np.sin(y[0])])

    y = np.array([0.0, slope0, 0.0, 0.0])
    for _ in range(n):
        k1 = f(y)
        k2 = f(y + 0.5 * h * k1)
        k3 = f(y + 0.5 * h * k2)
        k4 = f(y + h * k3)
        y = y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return y


def tip(k, n=4000):
    """(w/L, u/L) of the cantilever at k = P L^2 / (E I)."""
    lo, hi = 0.0, k
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if integrate(k, mid, n)[1] > 0.0:
            hi = mid
        else:
            lo = mid
    y = integrate(k, 0.5 * (lo + hi), n)
    return y[3], 1.0 - y[2]


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "tests/data/mattiasson1981_cantilever_tip_load.csv"
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 4000
    rows = csv.DictReader(l for l in open(path) if not l.startswith("#"))
    worst = 0.0
    for r in rows:
        k = float(r["k"])
        w, u = tip(k, n)
        dw, du = w - float(r["w_over_L"]), u - float(r["u_over_L"])
        worst = max(worst, abs(dw), abs(du))
        print(f"k {k:g}: w/L {w:.6f} (Mattiasson {r['w_over_L']}), u/L {u:.6f} (Mattiasson {r['u_over_L']})")
    print(f"largest difference {worst:.1e}")
    return 0 if worst < 5e-6 else 1


if __name__ == "__main__":
    sys.exit(main())
