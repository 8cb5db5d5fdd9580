#!/usr/bin/env bash
# docs/keys.md is `lcefsi keys --markdown`: fails when a key, unit, default,
# allowed value or meaning changed in the code and the committed reference
# was not regenerated (build/lcefsi keys --markdown > docs/keys.md).
# Usage: keys_reference.sh LCEFSI SOURCE_DIR
set -euo pipefail
lcefsi=$1 src=$2
if ! diff -u "$src/docs/keys.md" <("$lcefsi" keys --markdown); then
  echo "FAIL: docs/keys.md is stale; regenerate it: lcefsi keys --markdown > docs/keys.md"
  exit 1
fi
echo "ok: docs/keys.md is the code's key table ($(grep -c '^| `' "$src/docs/keys.md") keys)"
