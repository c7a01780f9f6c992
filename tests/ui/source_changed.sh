#!/usr/bin/env bash
# Runs source_changed.txt on a copy of a model and plays the other program: once the script
# has painted (it writes ready.json), the copy is replaced with another model, behind the
# viewer's back. Afterwards the copy must be the painted model again (the viewer overwrote it
# when told to), and no stray files may be left beside it.
#   source_changed.sh SKINLAB MODEL OTHER_MODEL
set -uo pipefail
skinlab=$1 model=$2 other=$3 here=$(cd "$(dirname "$0")" && pwd)
rm -rf ./*.png ./*.json model.glb config
cp "$model" model.glb
chmod u+w model.glb
"$here/run_script.sh" "$skinlab" "$here/source_changed.txt" model.glb &
viewer=$!
for _ in $(seq 1 1200); do
  [ -e ready.json ] && break
  kill -0 "$viewer" 2>/dev/null || break
  sleep 0.1
done
if [ -e ready.json ]; then
  cp "$other" model.glb.tmp && mv model.glb.tmp model.glb
  echo "replaced model.glb with $(basename "$other")"
fi
wait "$viewer"
rc=$?
[ "$rc" = 0 ] || exit "$rc"
[ -e ready.json ] || { echo "FAIL: the script never wrote ready.json"; exit 1; }
# The painted CesiumMan is back, not the other model.
"$skinlab" info model.glb | grep -q "3273 vertices" || { echo "FAIL: model.glb is not the painted CesiumMan"; exit 1; }
if cmp -s model.glb "$other"; then echo "FAIL: model.glb is still the other program's file"; exit 1; fi
leftovers=$(ls -a | grep -v -E '^(\.|\.\.|model\.glb|ready\.json|config|.*\.png|source_changed\.txt)$' || true)
[ -z "$leftovers" ] || { echo "FAIL: unexpected files: $leftovers"; exit 1; }
echo "PASS"
