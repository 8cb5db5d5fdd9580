#!/usr/bin/python3
"""Compare a run's outputs with pinned answers.

Usage: pinned.py OUT_DIR PINNED.csv

PINNED.csv (comment lines start with #, they state where the values came
from) has the columns  file,selector,value,tolerance,kind:
  file      results.json, or a CSV output such as line_u_vertical.csv
  selector  results.json: a dotted path (modes_hz.0, tip_amplitude_m);
            CSV: ROW:COLUMN, ROW counted from 0 after the header
  kind      rel (|got - value| <= tolerance |value|) or abs
Exits 1 and names every value off its tolerance.
"""
import csv
import json
import sys

out, pinned = sys.argv[1], sys.argv[2]
tables = {}


def lookup(file, selector):
    if file.endswith(".json"):
        if file not in tables:
            tables[file] = json.load(open(f"{out}/{file}"))
        v = tables[file]
        for part in selector.split("."):
            v = v[int(part)] if isinstance(v, list) else v[part]
        return float(v)
    if file not in tables:
        with open(f"{out}/{file}") as f:
            tables[file] = list(csv.DictReader(f))
    row, column = selector.split(":")
    return float(tables[file][int(row)][column])


fails = checked = 0
with open(pinned) as f:
    rows = csv.DictReader(line for line in f if not line.startswith("#"))
    for r in rows:
        got = lookup(r["file"], r["selector"])
        value, tol = float(r["value"]), float(r["tolerance"])
        bound = tol * abs(value) if r["kind"] == "rel" else tol
        checked += 1
        if not abs(got - value) <= bound:
            fails += 1
            print(f"FAIL {r['file']} {r['selector']}: {got!r}, pinned {value!r} "
                  f"(off by {abs(got - value):.3e}, allowed {bound:.3e})")
print(f"{checked} pinned values checked, {fails} off")
sys.exit(1 if fails or checked == 0 else 0)
