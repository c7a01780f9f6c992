#!/usr/bin/env bash
# Bakes every shared model with both methods at the rest pose and at the start, middle and
# end of each animation; fails on a non-zero exit, an empty OBJ, or a NaN.
set -euo pipefail
skinlab=$1
assets=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
count=0
for model in "$assets"/*/*.glb "$assets"/*/*.gltf "$assets"/*/glTF/*.gltf; do
  [ -f "$model" ] || continue
  name=$(basename "$model")
  "$skinlab" info "$model" >"$out/info"
  anims=$(awk '/^animations:/{print $2}' "$out/info")
  for method in lbs dqs; do
    "$skinlab" bake "$model" --method $method -o "$out/rest.obj" >/dev/null 2>"$out/err" || { cat "$out/err"; echo "FAIL: $name rest $method"; exit 1; }
    grep -q '^v ' "$out/rest.obj" || { echo "FAIL: $name has no vertices"; exit 1; }
    for ((a = 0; a < anims; a++)); do
      read -r start end < <(awk -v a=$a '$1==a"" && /channels/ {gsub(/[()]/,""); print $(NF-2), $NF}' "$out/info")
      for time in "$start" "$(awk -v s="$start" -v e="$end" 'BEGIN{print (s+e)/2}')" "$end"; do
        "$skinlab" bake "$model" --method $method --animation $a --time "$time" -o "$out/a.obj" >/dev/null 2>"$out/err" ||
          { cat "$out/err"; echo "FAIL: $name animation $a at $time s ($method)"; exit 1; }
        if grep -qi 'nan\|inf' "$out/a.obj"; then echo "FAIL: $name animation $a at $time s ($method) has NaN/inf"; exit 1; fi
        count=$((count + 1))
      done
    done
  done
  echo "ok: $name ($anims animations, lbs and dqs)"
done
echo "$count animated bakes, all finite"
