#!/usr/bin/env bash
# Bad input gets a clear message on stderr and a non-zero exit; nothing crashes.
set -uo pipefail
skinlab=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
expect() {  # expect CODE PATTERN -- ARGS...
  local code=$1 pattern=$2
  shift 3
  "$skinlab" "$@" >"$dir/out" 2>"$dir/err"
  local rc=$?
  if [ $rc -ne "$code" ] || ! grep -q -- "$pattern" "$dir/err"; then
    echo "FAIL: skinlab $* -> exit $rc (want $code), stderr:"; cat "$dir/err"; fail=1
  else
    echo "ok: skinlab $* -> $(head -1 "$dir/err")"
  fi
}
printf '{"asset":{"version":"2.0"},"nodes":[{"children":[0]}],"scenes":[{"nodes":[0]}]}' >"$dir/loop.gltf"
printf 'not json' >"$dir/garbage.gltf"
expect 1 "no such file" -- info "$dir/missing.glb"
expect 1 "garbage.gltf" -- info "$dir/garbage.gltf"
expect 1 "nodes\[0\]" -- info "$dir/loop.gltf"
expect 1 "is a directory" -- info "$dir"
expect 2 "expected lbs or dqs" -- bake "$dir/loop.gltf" --method xyz -o "$dir/o.obj"
expect 2 "missing -o" -- bake "$dir/loop.gltf"
expect 2 "unknown option" -- bake "$dir/loop.gltf" --frobnicate -o "$dir/o.obj"
expect 2 "expected a number" -- bake "$dir/loop.gltf" --animation 0 --time abc -o "$dir/o.obj"
expect 2 "needs --animation" -- bake "$dir/loop.gltf" --time 1 -o "$dir/o.obj"
expect 2 "unknown command" -- frobnicate
exit $fail
