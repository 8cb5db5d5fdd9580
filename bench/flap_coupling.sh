#!/usr/bin/env bash
# Cost and accuracy of the coupling on Wall's flap (scenes/wall_flap.toml):
# each acceleration (constant, Aitken, IQN-ILS) in the nested loop, and the
# interleaved loop, over the same run. Prints a markdown table: coupling
# iterations and fluid sub-iterations a step, wall time, and the tip's
# amplitude and mean (second half of the run). On the 2.5 mm grid with dt
# 5 ms (the shipped 1.25 mm grid costs 8 times as much); more --set after.
# The same rows go to out/bench/flap_coupling.csv (LCEFSI_BENCH_CSV to
# change it) for scripts/plot_flap_coupling.py.
# Usage: bench/flap_coupling.sh [LCEFSI] [END_TIME_S] [--set ...]
set -euo pipefail
lcefsi=${1:-build/lcefsi}; end=${2:-1.0}; shift $(( $# > 2 ? 2 : $# ))
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
csv=${LCEFSI_BENCH_CSV:-out/bench/flap_coupling.csv}
mkdir -p "$(dirname "$csv")"
echo "variant,coupling_iterations_mean,coupling_iterations_max,fluid_subiterations_mean,unconverged_steps,wall_s,tip_amplitude_m,tip_mean_m" >"$csv"
variants=(
  "iqn-ils nested, first relaxation 0.1|--set coupling.acceleration=\"iqn-ils\" --set coupling.relaxation=0.1"
  "iqn-ils nested, first relaxation 0.5|--set coupling.acceleration=\"iqn-ils\" --set coupling.relaxation=0.5"
  "aitken nested|--set coupling.acceleration=\"aitken\""
  "constant 0.5 nested|--set coupling.acceleration=\"constant\" --set coupling.relaxation=0.5"
  "iqn-ils interleaved 10|--set coupling.acceleration=\"iqn-ils\" --set coupling.loop=\"interleaved\" --set coupling.interleaved_subiterations=10 --set coupling.max_iterations=100"
  "aitken interleaved 10|--set coupling.acceleration=\"aitken\" --set coupling.loop=\"interleaved\" --set coupling.interleaved_subiterations=10 --set coupling.max_iterations=100"
)
echo "| variant | coupling iterations a step (mean / max) | fluid sub-iterations a step | steps short | wall time [s] | tip amplitude [m] | tip mean [m] |"
echo "|---|---|---|---|---|---|---|"
i=0
for v in "${variants[@]}"; do
  name=${v%%|*}; args=${v#*|}; i=$((i + 1))
  # shellcheck disable=SC2086
  eval "\"$lcefsi\" run \"$src/scenes/wall_flap.toml\" --out \"$work/$i\" --set time.end=$end --set output.analysis_start=\\\"half\\\" --set \"fluid.grid.cells=[78,1,48]\" --set time.dt=5e-3 --set coupling.on_unconverged_step=\\\"warn\\\" $args $*" \
    >"$work/$i.log" 2>&1 || [[ $? == 2 ]] || { echo "| $name | failed: $(tail -1 "$work/$i.log") |"; continue; }
  /usr/bin/python3 - "$work/$i/results.json" "$name" "$csv" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"| {sys.argv[2]} | {r['coupling_iterations_mean']:.2f} / {r['coupling_iterations_max']} "
      f"| {r['fluid_subiterations_mean']:.1f} | {r['coupling_unconverged_steps']} "
      f"| {r['wall_time_s']['total']:.1f} | {r['tip_amplitude_m']:.4g} | {r['tip_mean_m']:.4g} |")
with open(sys.argv[3], "a") as f:
    f.write(f"\"{sys.argv[2]}\",{r['coupling_iterations_mean']},{r['coupling_iterations_max']},"
            f"{r['fluid_subiterations_mean']},{r['coupling_unconverged_steps']},"
            f"{r['wall_time_s']['total']},{r['tip_amplitude_m']},{r['tip_mean_m']}\n")
PY
done
