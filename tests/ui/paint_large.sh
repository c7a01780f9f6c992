#!/usr/bin/env bash
# Makes the 100k-vertex large rig (generated, never committed) and paints on it with
# paint_large.txt:  paint_large.sh SKINLAB SCRIPT
set -euo pipefail
skinlab=$1 script=$2
here=$(cd "$(dirname "$0")" && pwd)
"$skinlab" make-rigs --large 100000 --output-dir "$PWD" >/dev/null
exec "$here/run_script.sh" "$skinlab" "$script" "$PWD/large_rig_100000.glb"
