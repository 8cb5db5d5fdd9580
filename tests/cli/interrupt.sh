#!/usr/bin/env bash
# Usage: interrupt.sh LCEFSI FILM_AIR_SCENE WORKDIR CYLINDER_SCENE
# A coupled run stopped by the user: SIGINT (Ctrl-C) or SIGTERM (a queue's
# limit) a few seconds into the film in air (20 x 20 cells, 50 ms to go).
# The run finishes its current step and stops: exit status 128 + the signal
# (130, 143: distinct from an error's 1 and a missed tolerance's 2), and its
# folder holds results.json with completed: false naming the signal and the
# step, and histories up to that step, one row a step, all finite. No
# temporary file is left behind. A flow run stops the same way, a steady
# one at its current pseudo-iteration within a few seconds.
set -u
lcefsi=$1 scene=$2 work=$3 fluid_scene=$4
rm -rf "$work" && mkdir -p "$work"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
for sig in INT TERM; do
  d="$work/$sig"
  "$lcefsi" run "$scene" --out "$d" --set "fluid.grid.cells=[20,1,20]" \
    --set time.end=0.05 --set output.analysis_start=0 --set output.field_interval=0 \
    >"$work/$sig.log" 2>&1 &
  pid=$!
  # until the time steps have begun
  for _ in $(seq 1 100); do
    grep -q "coupled: step" "$work/$sig.log" 2>/dev/null && break
    sleep 0.2
  done
  kill -s "$sig" "$pid"
  wait "$pid"; rc=$?
  want=$([ "$sig" == INT ] && echo 130 || echo 143)
  [[ $rc == "$want" ]] || fail "SIG$sig: exit status $rc, expected $want: $(tail -2 "$work/$sig.log")"
  grep -q "interrupted by SIG$sig after time step" "$work/$sig.log" || fail "SIG$sig: the log does not say where it stopped"
  /usr/bin/python3 - "$d" "SIG$sig" <<'PY' || fail "SIG$sig: results.json / histories"
import csv, json, math, os, sys
d, sig = sys.argv[1], sys.argv[2]
r = json.load(open(f"{d}/results.json"))
assert r["completed"] is False, r["completed"]
assert f"interrupted by {sig} after time step" in r["failure"], r["failure"]
probes = list(csv.DictReader(open(f"{d}/probes.csv")))
steps = list(csv.DictReader(open(f"{d}/coupling.csv")))
assert len(steps) >= 1 and len(probes) == len(steps) + 1, (len(probes), len(steps))
assert len(steps) < 2500, "the run did not stop"
for row in probes + steps:
    for k, v in row.items():
        assert math.isfinite(float(v)), (k, v)
left = [f for f in os.listdir(d) if f.endswith(".tmp")]
assert not left, left
print(f"ok: {sig} stopped the run after {len(steps)} steps")
PY
done
# a flow run (the cylinder) stopped by SIGTERM: the same, with a checkpoint
d="$work/fluid"
"$lcefsi" run "$fluid_scene" --out "$d" --set time.end=100 >"$work/fluid.log" 2>&1 &
pid=$!
for _ in $(seq 1 100); do
  grep -q "fluid: step" "$work/fluid.log" 2>/dev/null && break
  sleep 0.2
done
kill -s TERM "$pid"
wait "$pid"; rc=$?
[[ $rc == 143 ]] || fail "flow SIGTERM: exit status $rc, expected 143: $(tail -2 "$work/fluid.log")"
/usr/bin/python3 - "$d" <<'PY' || fail "flow SIGTERM: results.json / histories / checkpoint"
import csv, json, math, os, sys
d = sys.argv[1]
r = json.load(open(f"{d}/results.json"))
assert r["completed"] is False and "interrupted by SIGTERM" in r["failure"], r
steps = list(csv.DictReader(open(f"{d}/steps.csv")))
assert 1 <= len(steps) < 1000, len(steps)
for row in steps:
    for v in row.values():
        assert math.isfinite(float(v)), v
kept = os.listdir(f"{d}/checkpoints")
assert kept == [f"step_{len(steps):08d}"], (kept, len(steps))
print(f"ok: SIGTERM stopped the flow after {len(steps)} steps, checkpoint {kept[0]}")
PY

# a steady flow (the Re 1000 cavity by AF-ADI, minutes to converge) stopped
# by one SIGINT: it stops within a few seconds at its current iterate, with
# its residual history, completed: false, and says it has no checkpoint
d="$work/steady"
cavity="$(dirname "$fluid_scene")/cavity_re1000.toml"
"$lcefsi" run "$cavity" --out "$d" --set 'fluid.solver="af_adi"' >"$work/steady.log" 2>&1 &
pid=$!
for _ in $(seq 1 100); do
  grep -q "fluid: 129 x 1 x 129\|fluid: pseudo-iteration" "$work/steady.log" 2>/dev/null && break
  sleep 0.2
done
sleep 1
start=$(date +%s%N)
kill -s INT "$pid"
wait "$pid"; rc=$?
took_ms=$(( ($(date +%s%N) - start) / 1000000 ))
[[ $rc == 130 ]] || fail "steady SIGINT: exit status $rc, expected 130: $(tail -2 "$work/steady.log")"
(( took_ms < 5000 )) || fail "steady SIGINT: the run took $took_ms ms to stop"
/usr/bin/python3 - "$d" "$took_ms" <<'PY' || fail "steady SIGINT: results.json / residual history"
import csv, json, sys
d, took = sys.argv[1], float(sys.argv[2]) / 1000
r = json.load(open(f"{d}/results.json"))
assert r["completed"] is False, r["completed"]
assert "interrupted by SIGINT at pseudo-iteration" in r["failure"], r["failure"]
assert "no checkpoint" in r["failure"], r["failure"]
rows = list(csv.DictReader(open(f"{d}/residual.csv")))
assert 1 <= len(rows) == r["iterations"] + 1 and r["iterations"] < 16000, (len(rows), r["iterations"])
print(f"ok: SIGINT stopped the steady cavity in {took:.2f} s at pseudo-iteration {r['iterations']}")
PY

echo "$fails check(s) failed"
exit $((fails > 0))
