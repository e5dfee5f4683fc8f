#!/usr/bin/env bash
# Runs a tutorial in a real window on a private Xvfb server: it must present its frames
# there (captured on the side) and end through its own message loop with exit code 0.
set -euo pipefail
program=$1
display=":$((90 + $$ % 100))"
Xvfb "$display" -screen 0 640x480x24 -nolisten tcp > /dev/null 2>&1 &
xvfb=$!
out=$(mktemp -d)
trap 'kill "$xvfb" 2> /dev/null || true; wait "$xvfb" 2> /dev/null || true; rm -rf "$out"' EXIT
for _ in $(seq 50); do
    [ -e "/tmp/.X11-unix/X${display#:}" ] && break
    sleep 0.1
done
DISPLAY=$display D3D9EMU_HEADLESS=0 D3D9EMU_FRAMES=20 D3D9EMU_CAPTURE=$out timeout 60 "$program"
frames=$(ls "$out" | wc -l)
echo "test_xvfb: $frames frames presented in a window on $display"
[ "$frames" -eq 20 ]
