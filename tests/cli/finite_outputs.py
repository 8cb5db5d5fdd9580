#!/usr/bin/python3
"""No output of a run holds a NaN or inf: every number of results.json,
every numeric cell of the CSV files and every HDF5 dataset in DIR.

Usage: /usr/bin/python3 tests/cli/finite_outputs.py DIR
Exits 1 naming the first non-finite value found.
"""
import csv
import glob
import json
import math
import sys

import h5py
import numpy as np

d = sys.argv[1]


def numbers(v):
    if isinstance(v, dict):
        for x in v.values():
            yield from numbers(x)
    elif isinstance(v, list):
        for x in v:
            yield from numbers(x)
    elif isinstance(v, float):
        yield v


bad = []
r = json.load(open(f"{d}/results.json"))
if not all(math.isfinite(x) for x in numbers(r)):
    bad.append("results.json")
for f in sorted(glob.glob(f"{d}/*.csv")):
    for row in csv.DictReader(open(f)):
        for k, v in row.items():
            try:
                if not math.isfinite(float(v)):
                    bad.append(f"{f}: {k} = {v}")
            except ValueError:
                pass  # a text column
for f in sorted(glob.glob(f"{d}/*.h5")):
    with h5py.File(f, "r") as h:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and not np.isfinite(obj[()]).all():
                bad.append(f"{f}: {name}")
        h.visititems(visit)
if bad:
    print("non-finite output:", bad[0], f"({len(bad)} in all)")
    sys.exit(1)
