#!/usr/bin/env bash
# Usage: output_folder.sh LCEFSI FILM_SCENE CAVITY_SCENE WORKDIR
# The output folder's rules, each a check that fails on a regression:
#  1. a run into the scene's own folder never overwrites the scene file
#     (scene.toml): it is refused before any work, and nothing is written;
#  2. a user's file with a name the run writes (results.json), in a folder no
#     lcefsi run wrote, is refused and left as it was;
#  3. a second run into a folder an earlier run wrote replaces its files and
#     removes the ones it does not write itself (no stale forces.csv beside a
#     steady flow's results);
#  4. --out below a file is refused before any time step;
#  5. a run too short for the harmonic fit keeps its histories and results
#     and says what it could not compute (null values, "not_computed");
#     so does a film whose time step is longer than its light period;
#  6. a refused run (a bad scene, a missing mesh) writes nothing into --out.
set -u
lcefsi=$1 film=$2 cavity=$3 work=$4
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
rm -rf "$work" && mkdir -p "$work"

# 1
mkdir "$work/proj"
cp "$film" "$work/proj/scene.toml"
echo "# the user's notes" >>"$work/proj/scene.toml"
before=$(md5sum <"$work/proj/scene.toml")
out=$("$lcefsi" run "$work/proj/scene.toml" --out "$work/proj" --set time.end=2e-4 2>&1) \
  && fail "a run into the scene's folder was not refused"
echo "$out" | grep -q "scene.toml' is the scene file of this run" \
  || fail "the refusal does not name the scene file: $out"
[ "$(md5sum <"$work/proj/scene.toml")" == "$before" ] || fail "the user's scene.toml changed"
[ -e "$work/proj/results.json" ] && fail "results.json written by a refused run"
echo "$out" | grep -q "step 1/" && fail "the refused run did time steps"

# 2
mkdir "$work/user"
echo '{"mine": true}' >"$work/user/results.json"
"$lcefsi" run "$film" --out "$work/user" --set time.end=2e-4 >/dev/null 2>&1 \
  && fail "a folder holding the user's results.json was not refused"
grep -q mine "$work/user/results.json" || fail "the user's results.json was overwritten"

# 3: an unsteady flow (steps.csv, forces.csv), then a steady one
two="$work/two"
"$lcefsi" run "$cavity" --out "$two" --set 'fluid.mode="unsteady"' \
  --set "fluid.grid.cells=[9,1,9]" --set time.dt=0.1 --set time.end=0.2 \
  --set 'fluid.boundary.zmin.name="floor"' >/dev/null 2>&1 \
  || fail "the short unsteady cavity did not run"
[ -f "$two/forces.csv" ] || fail "the unsteady run wrote no forces.csv"
"$lcefsi" run "$cavity" --out "$two" --set "fluid.grid.cells=[9,1,9]" \
  --set fluid.max_iterations=20 >/dev/null 2>&1
[ -f "$two/results.json" ] || fail "the steady run wrote no results.json"
for f in forces.csv steps.csv; do
  [ -e "$two/$f" ] && fail "the earlier run's $f stays beside the new results"
done
grep -q '"unsteady"' "$two/scene.toml" && fail "scene.toml is the earlier run's"

# 4
touch "$work/afile"
out=$("$lcefsi" run "$film" --out "$work/afile/out" 2>&1) && fail "--out below a file was accepted"
echo "$out" | grep -q "afile' is a file" || fail "the refusal does not name the file: $out"
echo "$out" | grep -q "step 1/" && fail "the refused run did time steps first"

# 5: 12 steps of a wire oscillating at 1 kHz, 0.2 of a period
short="$work/short"
"$lcefsi" run "$(dirname "$cavity")/oscillating_cylinder.toml" --out "$short" --set time.end=2e-4 \
  >/dev/null 2>&1 || fail "the short oscillation run failed"
[ "$(wc -l <"$short/forces.csv")" -eq 13 ] || fail "forces.csv does not hold the 12 steps"
/usr/bin/python3 - "$short/results.json" <<'PY' || fail "results.json of the short run"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["force_amplitude_n_per_m"] is None, r["force_amplitude_n_per_m"]
assert "shorter than two periods" in r["not_computed"]["force_amplitude_n_per_m"]
assert r["cells"] > 0 and r["iterations"] > 0
PY

# 5b: the film at a step longer than its light period runs to its end and
# exits 0 with its histories; the fits it cannot make are null, with why
coarse="$work/coarse_step"
"$lcefsi" run "$film" --out "$coarse" --set time.dt=1e-2 >"$work/coarse.log" 2>&1 \
  || fail "the film at dt = 1e-2 s did not end cleanly: $(tail -n 2 "$work/coarse.log")"
[ -f "$coarse/probes.csv" ] || fail "the film at dt = 1e-2 s left no probes.csv"
/usr/bin/python3 - "$coarse/results.json" <<'PY' || fail "results.json of the film at dt = 1e-2 s"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["phase_lag_rad"] is None, r["phase_lag_rad"]
assert "too few samples a period" in r["not_computed"]["phase_lag_rad"], r["not_computed"]
assert r["completed"] is True
PY

# 6: a refused run writes nothing into --out: a bad scene neither creates
# a new folder nor leaves a file in an existing one
bad="$(dirname "$film")" # tests/data/scenes, beside the bad scenes
"$lcefsi" run "$bad/bad_negative_thickness.toml" --out "$work/refused/new" >/dev/null 2>&1 \
  && fail "a bad scene was run"
[ -e "$work/refused" ] && fail "a refused run created its output folder"
mkdir -p "$work/refused_existing"
"$lcefsi" run "$bad/bad_missing_mesh.toml" --out "$work/refused_existing" >/dev/null 2>&1 \
  && fail "a scene with a missing mesh was run"
[ -z "$(ls -A "$work/refused_existing")" ] || fail "a refused run wrote into --out: $(ls -A "$work/refused_existing")"

[ $fails -eq 0 ] && echo "ok: output folder rules hold"
exit $((fails > 0))
