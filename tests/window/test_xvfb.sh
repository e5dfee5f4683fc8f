#!/usr/bin/env bash
# Runs a tutorial in a real window on a private Xvfb server: it must present its frames
# there (captured on the side), show them on the screen (a screenshot taken while it runs
# has the tutorial's yellow cylinder) and end through its own message loop with exit code 0.
# The second argument: the frames shown through Vulkan swap chains (60, one window; a
# program with more windows presents more).
set -euo pipefail
program=$1
swapchain_presents=${2:-60}
out=$(mktemp -d)
# Xvfb picks a free display itself and writes its number once it accepts clients: the CPU
# and Vulkan runs of this test start side by side, and a number of our own choosing could
# be the other run's server, which goes away in the middle of this run.
Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3> "$out.display" > /dev/null 2>&1 &
xvfb=$!
# On any failure the program's own messages (a validation message, a sanitizer report) show.
trap 'status=$?; [ $status -ne 0 ] && cat "$out.stderr" >&2 2> /dev/null
      [ -n "${app:-}" ] && { kill -CONT -- "-$app" 2> /dev/null || true; }
      kill "$xvfb" 2> /dev/null || true; wait "$xvfb" 2> /dev/null || true
      rm -rf "$out" "$out.display" "$out.xwd" "$out.stderr"; exit $status' EXIT
for _ in $(seq 100); do
    [ -s "$out.display" ] && break
    sleep 0.1
done
display=":$(head -n 1 "$out.display")"
[ "$display" != ":" ] || { echo "test_xvfb: Xvfb did not start" >&2; exit 1; }
DISPLAY=$display D3D9EMU_HEADLESS=0 D3D9EMU_FRAMES=60 D3D9EMU_CAPTURE=$out D3D9EMU_STATS=1 timeout 60 "$program" \
    2> "$out.stderr" &
app=$!
for _ in $(seq 300); do
    [ -e "$out/frame_00030.png" ] && break
    sleep 0.05
done
# xwd reads every window on the screen one by one: a program that finishes its frames and
# closes its window in the middle fails it (X_GetImage: BadDrawable), so the program, with
# the timeout that runs it in a process group of its own, is held still meanwhile.
kill -STOP -- "-$app"
xwd -root -silent -display "$display" > "$out.xwd"
kill -CONT -- "-$app"
wait "$app"
frames=$(ls "$out" | wc -l)
echo "test_xvfb: $frames frames presented in a window on $display"
[ "$frames" -eq 60 ]
cat "$out.stderr" >&2
python3 "$(dirname "$0")/screen_has_picture.py" "$out.xwd" 1000
# The Vulkan backend shows its frames through its own swap chain, not through SDL.
if [ "${D3D9EMU_BACKEND:-cpu}" = vulkan ]; then grep -q "swapchain-presents=$swapchain_presents" "$out.stderr"; fi
