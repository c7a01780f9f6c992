#!/usr/bin/env bash
# How long the viewer's UI thread blocks at 1M vertices while its jobs run (issue 14: at most
# 50 ms): makes the large rig (never committed), runs bench/viewer_jobs.txt on it under Xvfb and
# prints the frame-time line. Slow under llvmpipe (a 1M frame draws in about 2 s), so this is a
# measurement to run by hand, not a test:  bench/viewer_jobs.sh [SKINLAB] [VERTICES]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
skinlab=${1:-$here/../build-release/skinlab}
vertices=${2:-1000000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$skinlab" make-rigs --large "$vertices" --output-dir "$work" >/dev/null
cd "$work"
export HOME="$work" XDG_CONFIG_HOME="$work/config"
xvfb-run -a -s "-screen 0 1280x800x24" "$skinlab" "$work/large_rig_$vertices.glb" --script "$here/viewer_jobs.txt" \
  --size "${SIZE:-1280x800}" --report-frame-times
