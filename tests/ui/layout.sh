#!/usr/bin/env bash
# The layout persists: widen both side panels by dragging their edges and open a model (a recent
# file), save the settings; a second run starts with those widths and that recent file.
#   layout.sh SKINLAB MODEL
set -uo pipefail
skinlab=$1 model=$2 here=$(cd "$(dirname "$0")" && pwd)
rm -rf config ./*.png
cat > first.txt <<SCRIPT
wait 3
expect panels 250 330
# The joint tree's right edge is at x = 250, the inspector's left edge at 1280 - 330 = 950.
drag left 249 400 340 400 6
wait 2
drag left 951 400 901 400 6
wait 2
expect panels 341 380
command open $model
wait 2
command save-settings
screenshot wide.png
quit
SCRIPT
cat > second.txt <<SCRIPT
wait 3
expect panels 341 380
expect recent $model
screenshot restored.png
quit
SCRIPT
"$here/run_script.sh" "$skinlab" first.txt || exit 1
KEEP_CONFIG=1 "$here/run_script.sh" "$skinlab" second.txt
