#!/usr/bin/env bash
# Wall's square with a rigid flap (scenes/wall_rigid_flap.toml, 78 x 48,
# dt 5 ms) to t = 2 s: the wake sheds periodically. Checks that can fail:
# the square's and the flap's lift oscillate at one frequency (within 3 %;
# measured 5.98 and 6.07 Hz), the flap's lift swings (C_L amplitude > 0.3 on
# the square's side; measured 0.70 while still growing) about a zero mean
# (|mean| < 0.1 amplitude: the geometry is symmetric; measured 0.025), and
# the Strouhal number on the square's side lies in 0.08-0.16 (a square alone
# sheds at 0.13-0.14 near Re 300; a splitter plate lowers it).
# Usage: flap_shedding.sh LCEFSI SCENE WORKDIR
set -euo pipefail
lcefsi=$1 scene=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
"$lcefsi" run "$scene" --out "$work" --set time.end=2.0 \
  >"$work/run.log" 2>&1 || { rc=$?; [ "$rc" -eq 2 ] || { tail -5 "$work/run.log"; exit 1; }; }
/usr/bin/python3 - "$work/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
sq, fl = r["walls"]["square"], r["walls"]["flap"]
print(f"shedding {r['shedding_frequency_hz']:.3f} Hz (square) / {fl['frequency_hz']:.3f} Hz (flap), "
      f"St {sq['strouhal']:.4f}; flap lift mean {r['flap_lift_mean']:.3e} N/m, amplitude "
      f"{r['flap_lift_amplitude']:.3e} N/m (C_L {fl['lift_coefficient_amplitude']:.3f}); "
      f"{r['subiterations_mean']:.1f} sub-iterations a step, {r['wall_time_s']['total']:.0f} s")
ok = (abs(fl["frequency_hz"] / sq["frequency_hz"] - 1) < 0.03
      and fl["lift_coefficient_amplitude"] > 0.3
      and abs(fl["lift_coefficient_mean"]) < 0.1 * fl["lift_coefficient_amplitude"]
      and 0.08 < sq["strouhal"] < 0.16)
sys.exit(0 if ok else 1)
PY
