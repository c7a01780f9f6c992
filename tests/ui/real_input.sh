#!/usr/bin/env bash
# The real X input path, end to end: xdotool moves and clicks the X pointer over the viewer's
# window under Xvfb (GLFW -> ImGui's GLFW backend -> the viewer), selecting the Tip joint by
# clicking it and rotating it by dragging. The viewer's script only waits and checks.
#   real_input.sh SKINLAB
set -uo pipefail
skinlab=$1
for tool in xvfb-run xdotool; do command -v $tool >/dev/null || { echo "$tool is missing"; exit 1; }; done
export XDG_CONFIG_HOME=$PWD/config
# Under the sanitizer build: Mesa's GLX driver is unloaded when the window closes, before
# LeakSanitizer looks, so its leftovers come out as frames of no library that no suppression can
# name. Leak checking of skinlab's own code runs in the unit tests (the panels on ImGui's null
# backend among them); here ASan still catches every bad access.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
rm -rf "$XDG_CONFIG_HOME" ./*.png viewer.log
cat > real_input_script.txt <<'SCRIPT'
wait 3
command animation none
command mark
command print-joint Tip
command real-input on
waitfor selected Tip 1500
waitfor undo 1 1500
expect pose_at_mark false
expect undo_label Rotate Tip
screenshot dragged.png
quit
SCRIPT
cat > drive.sh <<'DRIVE'
set -u
"$1" --script real_input_script.txt --size 1280x800 >viewer.log 2>&1 &
pid=$!
for i in $(seq 150); do grep -q '^joint Tip at' viewer.log && break; sleep 0.2; done
read -r _ _ _ x y < <(grep '^joint Tip at' viewer.log)
[ -n "${x:-}" ] || { echo "the viewer never said where Tip is"; cat viewer.log; kill $pid; exit 1; }
wid=$(xdotool search --sync --name '^skinlab' | head -1)
# No window manager runs in Xvfb: give the window the focus GLFW asks about before reading the pointer.
xdotool windowfocus --sync "$wid"
# A click on Tip and the pointer moved on at once, in one xdotool run: the press must be taken
# where it happened (app/mouse_queue.h), so Tip is selected. Timing decides whether the three
# events reach the viewer within one frame (mouse_queue_test covers that case exactly); this
# checks the queued path end to end.
xdotool mousemove --window "$wid" $((x + 200)) $((y + 150)) && sleep 0.3
xdotool mousemove --window "$wid" "$x" "$y" click 1 mousemove --window "$wid" $((x + 200)) $((y + 150))
sleep 1
xdotool mousemove --window "$wid" "$x" "$y" && sleep 0.3 && xdotool mousedown 1
for k in $(seq 1 12); do sleep 0.05; xdotool mousemove --window "$wid" "$x" $((y - 10 * k)); done
sleep 0.3
xdotool mouseup 1
wait $pid
rc=$?
cat viewer.log
exit $rc
DRIVE
timeout 240 xvfb-run -a -s "-screen 0 1600x1000x24 -nolisten tcp" bash drive.sh "$skinlab"
