#!/usr/bin/env bash
# The viewer driven by synthetic X input (xdotool), inside an Xvfb display:
#   F (frame) + F12                  -> equals penumbra-render --camera -1 (paused, no motion)
#   left drag over the scene + F12   -> the view changed (orbit)
#   window resized to 320x200, F, F12 -> equals penumbra-render --camera -1 at 320x200
#   Esc                              -> the viewer exits with 0
# Paused at t = 0.5 the scene does not move, so the viewer's frame has no blur; the headless
# frame is rendered with --no-blur, which is bit-identical for still pixels (docs/rendering.md).
# Usage: input_test.sh VIEWER RENDER COMPARE SCENE WORK
set -euo pipefail
viewer=$1 render=$2 compare=$3 scene=$4 work=$5
command -v xdotool >/dev/null || { echo "FAIL: xdotool is not installed (package xdotool)"; exit 1; }
[ -n "${DISPLAY:-}" ] || { echo "FAIL: no DISPLAY (run under xvfb-run)"; exit 1; }
rm -rf "$work" && mkdir -p "$work"

"$viewer" "$scene" --width 400 --height 240 --paused --time 0.5 --screenshot-folder "$work" \
    >"$work/viewer.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT

window=$(timeout 60 xdotool search --sync --name '^Penumbra$' | head -1)
[ -n "$window" ] || { echo "FAIL: no viewer window appeared"; cat "$work/viewer.log"; exit 1; }

# Waits until the viewer has written screenshot number $1 (it prints "wrote ...").
wait_for_shot() {
    local file="$work/penumbra-view-$1.png"
    for _ in $(seq 600); do
        grep -q "wrote $file" "$work/viewer.log" 2>/dev/null && return 0
        kill -0 $pid 2>/dev/null || { echo "FAIL: the viewer exited"; cat "$work/viewer.log"; exit 1; }
        sleep 0.1
    done
    echo "FAIL: screenshot $file not written"; cat "$work/viewer.log"; exit 1
}

# The scene loads off the UI thread: wait for it ("loaded ..."), then a few frames.
for _ in $(seq 600); do
    grep -q "^loaded " "$work/viewer.log" 2>/dev/null && break
    kill -0 $pid 2>/dev/null || { echo "FAIL: the viewer exited"; cat "$work/viewer.log"; exit 1; }
    sleep 0.1
done
grep -q "^loaded " "$work/viewer.log" || { echo "FAIL: the scene never loaded"; cat "$work/viewer.log"; exit 1; }
sleep 1 # a few frames, so the panel and the scene are up
xdotool key --window "$window" f
sleep 0.5
xdotool key --window "$window" F12
wait_for_shot 0001

xdotool mousemove --window "$window" 330 120
sleep 0.3
xdotool mousedown --window "$window" 1
for step in $(seq 10); do
    xdotool mousemove --window "$window" $((330 - 6 * step)) $((120 + 2 * step))
    sleep 0.05
done
xdotool mouseup --window "$window" 1
sleep 0.5
xdotool key --window "$window" F12
wait_for_shot 0002

xdotool windowsize "$window" 320 200
sleep 1
xdotool key --window "$window" f
sleep 0.5
xdotool key --window "$window" F12
wait_for_shot 0003

# The viewer closes its window on the key press, so xdotool's key release can meet a window
# that is already gone (X error BadWindow, exit 1): what counts is that the viewer exits.
xdotool key --window "$window" Escape || true
for _ in $(seq 300); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
if kill -0 $pid 2>/dev/null; then echo "FAIL: Esc did not close the viewer"; exit 1; fi
trap - EXIT
wait $pid || { echo "FAIL: the viewer exited with $?"; cat "$work/viewer.log"; exit 1; }

"$render" "$scene" --width 320 --height 200 --camera -1 --time 0.5 --no-blur -o "$work/resized.png"
# The limits of RunViewerTest.cmake: max 1 / mean 0.01 levels when EGL is llvmpipe too (the
# same driver as Xvfb's GLX; measured 0), else the golden tests' max 80 / mean 0.3.
limits=(--max 80 --mean 0.3)
if "$render" "$scene" --width 400 --height 240 --camera -1 --time 0.5 --no-blur --stats \
    -o "$work/framed.png" | grep -q llvmpipe; then
    limits=(--max 1 --mean 0.01)
fi
"$compare" "$work/penumbra-view-0001.png" "$work/framed.png" "${limits[@]}"
"$compare" "$work/penumbra-view-0002.png" "$work/framed.png" --expect-different 1
"$compare" "$work/penumbra-view-0003.png" "$work/resized.png" "${limits[@]}"
echo "PASS"
