#!/usr/bin/env bash
# Bakes every shared model with both methods at the rest pose and at the start, middle and
# end of each animation; fails on a non-zero exit, an OBJ without vertices, a NaN or infinity
# in any bake (rest pose included), and on an assets folder that is missing or holds fewer
# models than expected.
#   bake_all.sh SKINLAB ASSETS [--least N] [--only FOLDER/FILE] [--method lbs|dqs] [--count-only]
# --least: the folder must hold at least N models (default 1); --only, --method: bake only that
# model (a path under ASSETS) or method, so that ctest can run the bakes as several short tests;
# --count-only: check the folder and the count, bake nothing.
set -euo pipefail
skinlab=$1
assets=$2
shift 2
least=1 only="" methods="lbs dqs" countOnly=0
while [ $# -gt 0 ]; do
  case $1 in
    --least) least=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --method) methods=$2; shift 2 ;;
    --count-only) countOnly=1; shift ;;
    *) echo "bake_all.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -d "$assets" ] || { echo "FAIL: no assets folder at $assets"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# check OBJ WHAT: vertices present, and every v/vn line finite.
check() {
  grep -q '^v ' "$1" || { echo "FAIL: $2 has no vertices"; exit 1; }
  if grep -Eqi '^vn? .*(nan|inf)' "$1"; then echo "FAIL: $2 has NaN/inf"; exit 1; fi
}

models=0 baked=0 rest=0 count=0
for model in "$assets"/*/*.glb "$assets"/*/*.gltf "$assets"/*/*.vrm "$assets"/*/glTF/*.gltf; do
  [ -f "$model" ] || continue
  models=$((models + 1))
  [ "$countOnly" -eq 0 ] || continue
  [ -z "$only" ] || [ "$model" = "$assets/$only" ] || continue
  baked=$((baked + 1))
  name=$(basename "$model")
  "$skinlab" info "$model" >"$out/info"
  anims=$(awk '/^animations:/{print $2}' "$out/info")
  [ -n "$anims" ] || { echo "FAIL: $name: 'skinlab info' names no animation count"; exit 1; }
  for method in $methods; do
    rm -f "$out/rest.obj"
    "$skinlab" bake "$model" --method "$method" -o "$out/rest.obj" >/dev/null 2>"$out/err" || { cat "$out/err"; echo "FAIL: $name rest $method"; exit 1; }
    check "$out/rest.obj" "$name rest pose ($method)"
    rest=$((rest + 1))
    for ((a = 0; a < anims; a++)); do
      read -r start end < <(awk -v a=$a '$1==a"" && /channels/ {gsub(/[()]/,""); print $(NF-2), $NF}' "$out/info") ||
        { echo "FAIL: $name: 'skinlab info' gives no time range for animation $a"; exit 1; }
      for time in "$start" "$(awk -v s="$start" -v e="$end" 'BEGIN{print (s+e)/2}')" "$end"; do
        rm -f "$out/a.obj"
        "$skinlab" bake "$model" --method "$method" --animation $a --time "$time" -o "$out/a.obj" >/dev/null 2>"$out/err" ||
          { cat "$out/err"; echo "FAIL: $name animation $a at $time s ($method)"; exit 1; }
        check "$out/a.obj" "$name animation $a at $time s ($method)"
        count=$((count + 1))
      done
    done
  done
  echo "ok: $name ($anims animations, $methods)"
done
[ "$models" -ge "$least" ] || { echo "FAIL: $models models in $assets, expected at least $least"; exit 1; }
[ "$countOnly" -eq 1 ] || [ "$baked" -gt 0 ] || { echo "FAIL: no model ${only:+'$only' }in $assets"; exit 1; }
echo "$models models in $assets; baked $baked: $rest rest-pose and $count animated bakes, all with vertices and finite"
