#!/usr/bin/env bash
# Autosave and recovery: paint (a fill) on a shared model, autosave, quit without saving; the
# next start offers the autosaved weights, and opening them brings the painted weights back.
#   recovery.sh SKINLAB MODEL
set -uo pipefail
skinlab=$1 model=$2 here=$(cd "$(dirname "$0")" && pwd)
rm -rf config ./*.png
cat > first.txt <<'SCRIPT'
wait 3
command select torso_joint_3
command paint on
command weight 1
command fill
wait 2
expect weight:torso_joint_3:100 1.000
expect weights_modified true
command autosave-now
wait 2
quit
SCRIPT
cat > second.txt <<'SCRIPT'
wait 5
expect prompt recover
move @ui:recover-open
press left
release left
wait 4
expect recovered true
expect weight:torso_joint_3:100 1.000
screenshot recovered.png
quit
SCRIPT
"$here/run_script.sh" "$skinlab" first.txt "$model" || exit 1
KEEP_CONFIG=1 "$here/run_script.sh" "$skinlab" second.txt "$model"
