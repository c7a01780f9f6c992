#!/usr/bin/env bash
# Developer check, not part of the test suite (the project's tests do not need Node): saved
# files with new and edited clips (AnimationSaveThreeJs.WritesFilesToCompare writes them) baked
# by three.js and by skinlab at key times and between keys, compared with compare.py. Needs the
# reference baker with its node_modules (../shared/reference/README.md says how to set it up).
#   tests/core/animation_save_three_check.sh [REF_DIR] [BUILD_DIR]
# Prints one line per pose and the largest relative distance; exits 1 when one is over 1e-5.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
ref=${1:-/tmp/ref}
build=${2:-$root/build-test}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS=detect_leaks=0
SKINLAB_THREE_CHECK_DIR="$work/files" "$build/tests/animation_save_test" \
  --gtest_filter=AnimationSaveThreeJs.* >"$work/writer.log" || { cat "$work/writer.log"; exit 1; }
worst=0
status=0
while read -r file anim time; do
  node "$ref/three/bake.mjs" "$file" --animation "$anim" --time "$time" -o "$work/ref.obj" >/dev/null 2>"$work/ref.err" ||
    { echo "three.js failed on $file $anim $time: $(tail -2 "$work/ref.err")"; status=1; continue; }
  "$build/skinlab" bake "$file" --animation "$anim" --time "$time" -o "$work/out.obj" >/dev/null 2>"$work/out.err" ||
    { echo "skinlab failed on $file $anim $time: $(tail -2 "$work/out.err")"; status=1; continue; }
  result=$(python3 "$ref/compare.py" "$work/ref.obj" "$work/out.obj" --tol 1e-5 2>&1 | tail -1) || status=1
  echo "$(basename "$(dirname "$file")")/$(basename "$file") animation $anim t=$time: $result"
done <"$work/files/cases.txt"
exit $status
