#!/usr/bin/env bash
# Usage: smoke_scenes.sh LCEFSI SOURCE_DIR WORKDIR
# Every scene shipped in scenes/ and demos/ must run as shipped. Each runs its
# first steps: 5 time steps (time.end = 5 dt) for films and unsteady flows,
# which must all meet their tolerances (exit 0; exit 2, steps short of their
# tolerance, only where the scene sets fluid.on_unconverged_step = "warn"),
# and 5 pseudo-iterations for steady flows (exit 0, or 2 = not yet
# converged). An error (exit 1) always fails.
set -u
lcefsi=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fails=0 n=0
for scene in "$src"/scenes/*.toml "$src"/demos/*/*.toml; do
  name=$(basename "$(dirname "$scene")")_$(basename "$scene" .toml)
  resolved=$("$lcefsi" check "$scene" 2>&1) || { echo "FAIL $scene: check refuses it"; echo "$resolved" | tail -3; fails=$((fails + 1)); continue; }
  dt=$(echo "$resolved" | awk '$1 == "dt" && $2 == "=" {print $3; exit}')
  steady=0
  if echo "$resolved" | grep -qE '^  fluid +on' && ! echo "$resolved" | grep -qE '^  mode += "unsteady"'; then
    steady=1
  fi
  warn=0
  echo "$resolved" | grep -qE '^  on_unconverged_step += "warn"' && warn=1
  if [ $steady -eq 1 ]; then
    set -- --set fluid.max_iterations=5
  else
    end=$(awk -v dt="$dt" 'BEGIN {printf "%.17g", 5 * dt}')
    # the statistics window of a shortened run: its second half (a scene's
    # output.analysis_start lies beyond 5 steps)
    set -- --set time.end="$end" --set output.analysis_start='"half"'
  fi
  t0=$(date +%s.%N)
  out=$("$lcefsi" run "$scene" --out "$work/$name" "$@" 2>&1); rc=$?
  t=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}')
  n=$((n + 1))
  if [ $rc -eq 0 ] || { [ $((steady + warn)) -gt 0 ] && [ $rc -eq 2 ]; }; then
    echo "ok   $scene ($([ $steady -eq 1 ] && echo "5 pseudo-iterations" || echo "5 steps of $dt s"), rc $rc, $t s)"
  else
    echo "FAIL $scene: rc $rc after $t s"; echo "$out" | grep -v '^\[info\]' | tail -5
    fails=$((fails + 1))
  fi
done
echo "$n scenes run, $fails failed"
exit $((fails > 0))
