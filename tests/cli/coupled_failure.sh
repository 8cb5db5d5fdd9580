#!/usr/bin/env bash
# Usage: coupled_failure.sh LCEFSI FLAP_SCENE WORKDIR
# A coupled run that fails keeps what it has and says so: Wall's flap made
# ten times lighter under plain Gauss-Seidel diverges in its first step;
# the run exits 1 naming the step and the coupling's diagnosis, and its
# folder holds results.json with completed: false and the failure, and
# finite histories up to the last accepted step (probes.csv: the initial
# state; coupling.csv: no step).
set -u
lcefsi=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
out=$("$lcefsi" run "$scene" --out "$work/run" --set film.density=10 \
  --set 'coupling.acceleration="constant"' --set coupling.relaxation=1.0 \
  --set time.end=0.05 --set 'output.analysis_start="half"' 2>&1); rc=$?
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
[[ $rc == 1 ]] || fail "exit code $rc, expected 1"
echo "$out" | grep -q "completed: false" || fail "the message does not say completed: false"
echo "$out" | grep -qE "time step [0-9]+ .*diverges" || fail "the message names no step and divergence: $(echo "$out" | tail -1)"
/usr/bin/python3 - "$work/run" <<'PY' || fail "results.json / histories"
import csv, json, math, sys
d = sys.argv[1]
r = json.load(open(f"{d}/results.json"))
assert r["completed"] is False, r["completed"]
assert "diverges" in r["failure"], r["failure"]
rows = list(csv.DictReader(open(f"{d}/probes.csv")))
assert len(rows) >= 1
for row in rows:
    assert all(math.isfinite(float(v)) for v in row.values()), row
steps = list(csv.DictReader(open(f"{d}/coupling.csv")))
assert len(steps) == len(rows) - 1, (len(steps), len(rows))
print(f"ok: completed false after {len(steps)} accepted steps: {r['failure'][:80]}")
PY
exit $((fails > 0))
