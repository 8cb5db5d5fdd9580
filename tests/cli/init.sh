#!/usr/bin/env bash
# lcefsi init: each first scene (film, gas, flap) is written, passes check
# and runs (the film to its end, the film in air and the flap a few steps);
# an existing file is refused and left as it was; an unknown kind is refused.
# Usage: init.sh LCEFSI WORKDIR
set -u
lcefsi=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
for k in film gas flap; do
  "$lcefsi" init "$k" --out "$work/$k.toml" >/dev/null || { fail "init $k"; continue; }
  grep -q "^\[film\]" "$work/$k.toml" || fail "$k.toml has no [film] table"
  "$lcefsi" check "$work/$k.toml" >"$work/$k.check" 2>&1 || fail "check $k: $(tail -n 2 "$work/$k.check")"
done
"$lcefsi" run "$work/film.toml" --out "$work/film" >"$work/film.log" 2>&1 || fail "run film: $(tail -n 2 "$work/film.log")"
"$lcefsi" run "$work/gas.toml" --out "$work/gas" --set time.end=2e-4 --set output.analysis_start=0 \
  >"$work/gas.log" 2>&1 || fail "run gas: $(tail -n 2 "$work/gas.log")"
"$lcefsi" run "$work/flap.toml" --out "$work/flap" --set time.end=5e-3 --set output.analysis_start=0 \
  >"$work/flap.log" 2>&1 || fail "run flap: $(tail -n 2 "$work/flap.log")"
for d in film gas flap; do
  /usr/bin/python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['completed'] is True" \
    "$work/$d/results.json" 2>/dev/null || fail "$d: results.json missing or not completed"
done
# a user's file is never overwritten
echo "mine" >"$work/mine.toml"
"$lcefsi" init film --out "$work/mine.toml" >"$work/mine.log" 2>&1 && fail "init overwrote an existing file"
grep -q "exists" "$work/mine.log" || fail "the refusal does not say the file exists: $(cat "$work/mine.log")"
[ "$(cat "$work/mine.toml")" == "mine" ] || fail "the existing file changed"
"$lcefsi" init membrane --out "$work/m.toml" >"$work/kind.log" 2>&1 && fail "an unknown kind was accepted"
grep -q "film,gas,flap" "$work/kind.log" || fail "the refusal does not list the kinds: $(cat "$work/kind.log")"
[ -e "$work/m.toml" ] && fail "an unknown kind wrote a file"
echo "$fails check(s) failed"
exit $((fails > 0))
