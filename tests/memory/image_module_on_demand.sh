#!/usr/bin/env bash
# OpenImageIO (and its ~250 libraries) is opened only when a program first reads or writes
# an image file that is not a PNG being written: the Lights sample, which draws and writes
# its last frame as PNG, never opens it, and peaks under 40 MB resident (Mesa's GL on
# llvmpipe takes 78 MB for the same scene); the Textures tutorial, which reads a bitmap,
# opens it.
# Usage: image_module_on_demand.sh LIGHTS_SAMPLE TUTORIALS_DIR
set -euo pipefail
lights=$1
tutorials=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
LD_DEBUG=files D3D9EMU_HEADLESS=1 "$lights" --frames 3 --out "$scratch/lights.png" 2> "$scratch/lights.log" > /dev/null
test -s "$scratch/lights.png"
if grep -q "libOpenImageIO" "$scratch/lights.log"; then
    echo "the Lights sample opened OpenImageIO" >&2
    exit 1
fi
peak=$( { /usr/bin/time -f "%M" env D3D9EMU_HEADLESS=1 "$lights" --frames 3 --out "$scratch/lights.png" > /dev/null; } 2>&1 | tail -n 1)
echo "Lights sample: peak resident ${peak} kB"
if [ "$peak" -gt 40000 ]; then
    echo "the Lights sample held ${peak} kB at its peak" >&2
    exit 1
fi
(cd "$tutorials" && LD_DEBUG=files D3D9EMU_HEADLESS=1 D3D9EMU_FRAMES=1 ./tutorial_textures 2> "$scratch/textures.log" > /dev/null)
if ! grep -q "libOpenImageIO" "$scratch/textures.log"; then
    echo "the Textures tutorial read banana.bmp without opening OpenImageIO?" >&2
    exit 1
fi
echo "image_module_on_demand: opened only when an image is read"
