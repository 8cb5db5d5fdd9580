#!/usr/bin/env bash
# A time step that cannot meet its tolerance (2 sub-iterations for a drop of
# 1e-9) must stop the run with step, cell and residual named, and leave no
# non-finite number in any output file.
# Usage: unconvergeable_step.sh LCEFSI SCENE WORKDIR
set -u
lcefsi=$1 scene=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
out=$("$lcefsi" run "$scene" --out "$work/out" --set time.end=1.0 \
  --set fluid.subiterations=2 --set fluid.subiteration_tolerance=1e-9 \
  --set 'fluid.on_unconverged_step="stop"' 2>&1); rc=$?
echo "$out" | tail -3
[ "$rc" -ne 0 ] || { echo "FAIL: the run went on past an unconverged step"; exit 1; }
echo "$out" | grep -qE "time step 1 .*worst cell \([0-9]+, [0-9]+, [0-9]+\)" \
  || { echo "FAIL: the message does not name the step and the cell"; exit 1; }
echo "$out" | grep -qE "residual [0-9.e+-]+ m/s\^2" \
  || { echo "FAIL: the message does not name the residual"; exit 1; }
if [ -d "$work/out" ] && grep -rilE "nan|inf" "$work/out" >/dev/null 2>&1; then
  echo "FAIL: a non-finite value reached an output file"; exit 1
fi
echo "ok: stopped with the diagnosis, no non-finite output"
