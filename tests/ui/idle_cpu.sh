#!/usr/bin/env bash
# An idle viewer costs nothing: the window on the built-in rig, no script, no input; once start-up
# settles it sits for SECONDS and reports the CPU the whole process used (/proc/self/stat), which
# must stay under LIMIT percent of one core (issue 14: < 2%). A viewer that redraws continuously
# uses a whole core here.
#   idle_cpu.sh SKINLAB [SECONDS] [LIMIT]
set -uo pipefail
skinlab=$1 seconds=${2:-10} limit=${3:-2}
command -v xvfb-run >/dev/null || { echo "xvfb-run is missing (Debian package xvfb)"; exit 1; }
export XDG_CONFIG_HOME=$PWD/config  # a private config folder, as run_script.sh
rm -rf "$XDG_CONFIG_HOME"
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"  # see run_script.sh
out=$(timeout 240 xvfb-run -a -s "-screen 0 1600x1000x24 -nolisten tcp" \
  "$skinlab" --size 1280x800 --measure-idle "$seconds")
rc=$?
echo "$out"
[ $rc = 0 ] || { echo "FAIL: the viewer exited with $rc"; exit 1; }
line=$(grep -E '^idle cpu: [0-9.]+% of one core over ' <<<"$out") || { echo "FAIL: no idle cpu line"; exit 1; }
pct=$(sed -E 's/^idle cpu: ([0-9.]+)%.*/\1/' <<<"$line")
if awk -v p="$pct" -v l="$limit" 'BEGIN { exit !(p < l) }'; then
  echo "PASS: $pct% < $limit% of one core"
else
  echo "FAIL: $pct% of one core while idle, limit $limit%"
  exit 1
fi
