#!/usr/bin/env python3
"""Usage: same_outputs.py REFERENCE RESUMED

The outputs of a resumed run against those of the same run uninterrupted:
every file of REFERENCE (checkpoints aside) must be in RESUMED, bit for bit;
results.json apart from its wall-time keys (wall_time_s and the timings
derived from it); HDF5 files dataset by dataset, bit for bit (the files
themselves carry write times). Exit status 1 names each difference."""
import json
import os
import sys

import numpy as np

# keys of results.json that measure the wall clock, not the answer
TIMING = {"wall_time_s", "us_per_cell_iteration"}


def strip(j):
    if isinstance(j, dict):
        return {k: strip(v) for k, v in j.items() if k not in TIMING}
    if isinstance(j, list):
        return [strip(v) for v in j]
    return j


def h5_datasets(path):
    import h5py

    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(
            lambda name, obj: out.__setitem__(name, np.array(obj))
            if isinstance(obj, h5py.Dataset)
            else None
        )
    return out


ref, new = sys.argv[1], sys.argv[2]
diffs = []
files = sorted(
    f for f in os.listdir(ref) if os.path.isfile(os.path.join(ref, f))
)
for f in files:
    a, b = os.path.join(ref, f), os.path.join(new, f)
    if not os.path.exists(b):
        diffs.append(f"{f}: missing")
    elif f == "results.json":
        ja, jb = strip(json.load(open(a))), strip(json.load(open(b)))
        if ja != jb:
            keys = [k for k in set(ja) | set(jb) if ja.get(k) != jb.get(k)]
            diffs.append(f"results.json differs in {sorted(keys)}")
    elif f.endswith(".h5"):
        da, db = h5_datasets(a), h5_datasets(b)
        if da.keys() != db.keys():
            diffs.append(f"{f}: datasets {sorted(da)} against {sorted(db)}")
        else:
            for k in da:
                if da[k].shape != db[k].shape or da[k].tobytes() != db[k].tobytes():
                    diffs.append(f"{f}: dataset {k} differs")
    elif open(a, "rb").read() != open(b, "rb").read():
        diffs.append(f"{f} differs")
for d in diffs:
    print("DIFF", d)
print(f"{len(files)} files compared, {len(diffs)} differ")
sys.exit(1 if diffs else 0)
