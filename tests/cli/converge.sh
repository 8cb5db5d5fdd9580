#!/usr/bin/env bash
# lcefsi converge.
#   refusals: before any level runs, each bad argument is refused naming it
#     (fewer than three levels, a ratio below Celik's 1.3, what is not
#     refinable, dt of a steady flow, a count the ratio does not take to a
#     whole number, a plate mesh file, a folder a run wrote, --ranks 0, a
#     launcher that is no single path) and no level folder is made.
#   plate_modes: the reported band holds the exact value. The film of
#     scenes/film_default.toml with Poisson's ratio 0 (a clamped strip whose
#     first mode is the Euler-Bernoulli cantilever's: f1 = (beta1 L)^2 /
#     (2 pi L^2) sqrt(D / (rho t)), D = E t^3 / 12; beta1 L from
#     tests/data/cantilever_beam_eigenvalues.csv), on 4 x 1, 8 x 2 and 16 x 4
#     cubic B-spline elements: the observed order of modes_hz.0 is the
#     Galerkin eigenvalue order 2(k - 1) = 4 of cubic splines within 0.3
#     (measured 4.0), and both the finest value and the extrapolation lie
#     within the GCI band of the exact f1. A run at the finest level's
#     settings carries its band; one off the levels, or at the level's
#     settings from a scene file edited after the study (the density, which
#     the study neither varied nor set), gets null and the key named.
#   line_probes: a named line probe's extremes are quantities. The Re 100
#     cavity (scenes/cavity_re100.toml) on 32, 64, 128 cells: the smallest u
#     on the vertical centre line converges monotonically at an observed
#     order in (1.6, 3) (the scheme's 2; measured 2.45), within 2 % of Ghia
#     et al. (1982)'s -0.21090 (their own 129 x 129 solution lies about
#     1.4 % above the converged value), and the zeros of walls and of u2 in
#     2-D (round-off) are no quantities.
#   ranks: --ranks 2 runs each level on two MPI ranks (results.json says
#     ranks 2) to the same answers as one rank: the Re 100 cavity on 16^2 to
#     64^2, every quantity within 1e-6 (the lid's speed and its dynamic
#     pressure are 1: velocities and p / rho of order 0.01-1; the smoother's
#     lines are cut at the subdomains, so the two agree to the solver's
#     tolerance, measured 3.6e-8).
# Usage: converge.sh LCEFSI SOURCE_DIR WORKDIR refusals|plate_modes|line_probes|ranks
set -u
lcefsi=$1 src=$2 work=$3 mode=$4
rm -rf "$work" && mkdir -p "$work"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
film="$src/scenes/film_default.toml" cavity="$src/scenes/cavity_re100.toml"

refused() { # NAME EXPECTED-TEXT ARGS...: exit 1, the text in the message, no level folder
  local name=$1 text=$2; shift 2
  "$lcefsi" converge "$@" --out "$work/$name" >"$work/$name.log" 2>&1
  local rc=$?
  [ $rc -eq 1 ] || fail "$name: exit $rc, expected 1"
  grep -q -- "$text" "$work/$name.log" || fail "$name: no '$text' in: $(tail -n 2 "$work/$name.log")"
  [ ! -d "$work/$name/level_0" ] || fail "$name: a level ran before the refusal"
}

if [ "$mode" == refusals ]; then
  refused levels "--levels 2" "$film" --refine grid --levels 2
  refused ratio "--ratio 1.2" "$film" --refine grid --ratio 1.2
  refused what "'mesh' is not refinable" "$film" --refine grid,mesh
  refused steady "steady flow" "$cavity" --refine dt
  refused odd "'fluid.grid.cells' = 65" "$cavity" --refine grid --ratio 1.5
  refused mesh "'plate.mesh'" "$src/scenes/film_tapered.toml" --refine grid
  refused target "--target" "$film" --refine grid --target 0%
  refused ranks "--ranks 0" "$film" --refine grid --ranks 0
  LCEFSI_MPIEXEC="mpirun --two words" refused launcher "needs an MPI launcher" "$film" --refine grid --ranks 2
  # output.uncertainty must name a study
  echo '{"x": 1}' >"$work/not_a_study.json"
  "$lcefsi" check "$film" --set output.uncertainty="$work/not_a_study.json" >"$work/study.log" 2>&1 \
    && fail "check accepted a converge.json that is no study"
  grep -q "output.uncertainty" "$work/study.log" || fail "the refusal does not name output.uncertainty"
  # a folder a run wrote is not a study's
  "$lcefsi" run "$film" --out "$work/a_run" >/dev/null 2>&1 || fail "the run for the folder test"
  refused a_run "no lcefsi converge" "$film" --refine grid
  [ -f "$work/a_run/results.json" ] || fail "the run's results.json was touched"
fi

if [ "$mode" == plate_modes ]; then
  out="$work/modes"
  "$lcefsi" converge "$film" --refine grid --formal-order 4 --quantity modes_hz.0 \
    --set "plate.elements=[4,1]" --set film.poisson_ratio=0 --out "$out" >"$work/modes.log" 2>&1 \
    || fail "converge: exit $?: $(tail -n 3 "$work/modes.log")"
  /usr/bin/python3 - "$out/converge.json" "$src/tests/data/cantilever_beam_eigenvalues.csv" "$film" <<'PY' || fail "plate modes"
import csv, json, math, sys, tomllib
c = json.load(open(sys.argv[1]))
rows = [r for r in csv.DictReader(l for l in open(sys.argv[2]) if not l.startswith("#"))]
bl2 = float(rows[0]["betaL_squared"])
f = tomllib.load(open(sys.argv[3], "rb"))["film"]
E, rho, t, L = f["youngs_modulus"], f["density"], f["thickness"], f["length"]
exact = bl2 / (2 * math.pi * L * L) * math.sqrt(E * t**3 / 12 / (rho * t))
q = c["quantities"]["modes_hz.0"]
fine, ext, band, p = q["values"][-1], q["extrapolated"], q["uncertainty"], q["order"]
print(f"modes_hz.0: {q['values']} Hz, order {p:.3f}, extrapolated {ext:.6f}, band {band:.3g} "
      f"(GCI {100 * q['gci']:.3g} %), exact {exact:.6f}; finest - exact {fine - exact:.3g}, "
      f"extrapolated - exact {ext - exact:.3g}")
assert q["type"] == "monotone", q["type"]
assert abs(p - 4.0) < 0.3, p
assert abs(fine - exact) <= band, (fine, exact, band)
assert abs(ext - exact) <= band, (ext, exact, band)
assert c["cheapest_level_under_target"] == 2, c["cheapest_level_under_target"]
PY
  # an exact quantity meets any target, zero too (it has no relative GCI):
  # without structural damping the first mode's damping ratio is 0 on
  # every level, and the level whose modes_hz.0 meets 0.1 % is the cheapest
  "$lcefsi" converge "$film" --refine grid --formal-order 4 --quantity modes_hz.0 \
    --quantity damping_ratio_mode1 --target 0.1% --set "plate.elements=[4,1]" \
    --set film.poisson_ratio=0 --set film.damping=0 --out "$work/exact" >"$work/exact.log" 2>&1 \
    || fail "converge, undamped: exit $?: $(tail -n 3 "$work/exact.log")"
  /usr/bin/python3 - "$work/exact/converge.json" <<'PY' || fail "an exact zero and the target"
import json, sys
c = json.load(open(sys.argv[1]))
q = c["quantities"]["damping_ratio_mode1"]
assert q["type"] == "exact" and q["values"] == [0.0, 0.0, 0.0], q
assert c["cheapest_level_under_target"] == 2, c["cheapest_level_under_target"]
PY
  # a run at the study's finest level carries its uncertainty; a run at
  # other settings gets null and the reason
  "$lcefsi" run "$film" --out "$work/at_level" --set output.uncertainty="$out/converge.json" \
    --set film.poisson_ratio=0 --set "plate.elements=[16,4]" >/dev/null 2>&1 || fail "run at level_2"
  "$lcefsi" run "$film" --out "$work/off_level" --set output.uncertainty="$out/converge.json" \
    --set film.poisson_ratio=0 >/dev/null 2>&1 || fail "run off the levels"
  # the same settings from a scene file edited after the study (a key the
  # study neither varied nor set): the study recorded each level's resolved
  # scene, and the run is no level of it
  sed 's/^density = 1000.0/density = 1100.0/' "$film" >"$work/edited.toml"
  "$lcefsi" run "$work/edited.toml" --out "$work/edited" --set output.uncertainty="$out/converge.json" \
    --set film.poisson_ratio=0 --set "plate.elements=[16,4]" >/dev/null 2>&1 || fail "run of the edited scene"
  /usr/bin/python3 - "$out/converge.json" "$work" <<'PY' || fail "results.json uncertainty"
import json, sys
c = json.load(open(sys.argv[1]))
assert c["levels"][2]["resolved"]["film.density"] == "1000", c["levels"][2]["resolved"].get("film.density")
e = json.load(open(f"{sys.argv[2]}/edited/results.json"))
assert e["uncertainty"] is None, e["uncertainty"]
assert "film.density = 1100 here, 1000 at level_0" in e["not_computed"]["uncertainty"], e["not_computed"]
a = json.load(open(f"{sys.argv[2]}/at_level/results.json"))
u = a["uncertainty"]
q = u["quantities"]["modes_hz.0"]
assert u["level"] == "level_2" and u["date"] == c["date"] and u["command"] == c["command"], u
assert u["matched"] == "every key of the level's scene", u["matched"]
assert q["band"] == c["quantities"]["modes_hz.0"]["uncertainty_by_level"][2], q
assert abs(a["modes_hz"][0] - q["value_in_study"]) <= 1e-9 * a["modes_hz"][0], (a["modes_hz"][0], q)
b = json.load(open(f"{sys.argv[2]}/off_level/results.json"))
assert b["uncertainty"] is None, b["uncertainty"]
assert "no level of the study" in b["not_computed"]["uncertainty"], b["not_computed"]
print(f"uncertainty at level_2: modes_hz.0 {a['modes_hz'][0]:.6f} +- {q['band']:.3g} Hz; off the levels: "
      f"{b['not_computed']['uncertainty']}; the edited scene: {e['not_computed']['uncertainty']}")
PY
fi
if [ "$mode" == line_probes ]; then
  out="$work/cavity"
  "$lcefsi" converge "$cavity" --refine fluid --set "fluid.grid.cells=[32,1,32]" --jobs 1 \
    --out "$out" >"$work/cavity.log" 2>&1 || fail "converge: exit $?: $(tail -n 3 "$work/cavity.log")"
  /usr/bin/python3 - "$out/converge.json" "$src/tests/data/ghia1982_u_vertical_centerline.csv" <<'PY' || fail "line probes"
import csv, json, sys
c = json.load(open(sys.argv[1]))["quantities"]
rows = [r for r in csv.DictReader(l for l in open(sys.argv[2]) if not l.startswith("#"))]
ghia = min(float(r["u_Re100"]) for r in rows)
q = c["line_u_vertical.u1_min"]
print(f"line_u_vertical.u1_min: {q['values']}, order {q['order']:.3f}, extrapolated "
      f"{q['extrapolated']:.6f}, GCI {100 * q['gci']:.3g} %; Ghia {ghia}")
assert q["type"] == "monotone", q["type"]
assert 1.6 < q["order"] < 3.0, q["order"]
assert abs(q["values"][-1] / ghia - 1) < 0.02, (q["values"][-1], ghia)
assert not [k for k in c if ".u2_" in k or k == "line_v_horizontal.u1_max"], sorted(c)
PY
fi
if [ "$mode" == ranks ]; then
  for n in 1 2; do
    "$lcefsi" converge "$cavity" --refine fluid --set "fluid.grid.cells=[16,1,16]" --ranks $n --jobs 1 \
      --out "$work/ranks_$n" >"$work/ranks_$n.log" 2>&1 || fail "converge --ranks $n: exit $?: $(tail -n 3 "$work/ranks_$n.log")"
  done
  grep -q "on 2 ranks each" "$work/ranks_2.log" || fail "the sweep does not say 2 ranks each"
  /usr/bin/python3 - "$work" <<'PY' || fail "ranks"
import json, sys
w = sys.argv[1]
one, two = (json.load(open(f"{w}/ranks_{n}/converge.json")) for n in (1, 2))
assert two["ranks"] == 2 and one["ranks"] == 1, (one["ranks"], two["ranks"])
for k in range(3):
    r = json.load(open(f"{w}/ranks_2/level_{k}/results.json"))
    assert r["ranks"] == 2, r["ranks"]
worst = 0.0
for name, q in one["quantities"].items():
    for a, b in zip(q["values"], two["quantities"][name]["values"]):
        worst = max(worst, abs(a - b))
print(f"2 ranks against 1: largest difference {worst:.2e} over {len(one['quantities'])} quantities")
assert worst < 1e-6, worst
PY
fi
[ $fails -eq 0 ] && echo "ok: converge $mode" || echo "$fails failed"
exit $((fails > 0))
