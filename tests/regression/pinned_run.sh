#!/usr/bin/env bash
# Usage: pinned_run.sh LCEFSI SCENE WORKDIR PINNED.csv [lcefsi run options...]
# Runs the scene and compares its outputs with the pinned answers (pinned.py).
set -u
lcefsi=$1 scene=$2 work=$3 pinned=$4; shift 4
rm -rf "$work"
"$lcefsi" run "$scene" --out "$work" "$@" >"$work.log" 2>&1 || { tail -5 "$work.log"; exit 1; }
exec /usr/bin/python3 "$(dirname "$0")/pinned.py" "$work" "$pinned"
