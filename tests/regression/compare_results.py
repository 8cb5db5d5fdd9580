#!/usr/bin/python3
"""Compare the headline numbers of two results.json files.

Usage: compare_results.py A/results.json B/results.json RTOL KEY [KEY ...]
Passes when every KEY (a number or a list of numbers) agrees to RTOL relative.
"""
import json
import sys

a = json.load(open(sys.argv[1]))
b = json.load(open(sys.argv[2]))
rtol = float(sys.argv[3])
bad = 0
for key in sys.argv[4:]:
    va, vb = a[key], b[key]
    xa = va if isinstance(va, list) else [va]
    xb = vb if isinstance(vb, list) else [vb]
    if len(xa) != len(xb):
        print(f"FAIL {key}: lengths {len(xa)} and {len(xb)}")
        bad += 1
        continue
    for x, y in zip(xa, xb):
        d = abs(x - y) / max(abs(x), abs(y), 1e-300)
        status = "ok  " if d <= rtol else "FAIL"
        bad += d > rtol
        print(f"{status} {key}: {x!r} vs {y!r} (relative {d:.2e})")
sys.exit(1 if bad else 0)
