#!/bin/sh
# The on-disk shader cache: a run with an empty cache compiles the Lights sample's shaders,
# a second run compiles none and finds them all on disk.
# Usage: shader_cache_test.sh LIGHTS_SAMPLE WORK_DIR
set -eu
sample=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
export XDG_CACHE_HOME="$work/cache" D3D9EMU_BACKEND=vulkan D3D9EMU_STATS=1 D3D9EMU_VK_VALIDATION=1
for run in cold warm; do
    "$sample" --frames 3 --out "$work/$run.png" 2>"$work/$run.txt"
    grep 'shader-compiles' "$work/$run.txt"
done
count() { sed -n "s/.* $1=\([0-9]*\).*/\1/p" "$work/$2.txt"; }
[ "$(count shader-compiles cold)" -gt 0 ] || { echo "the cold run compiled nothing"; exit 1; }
[ "$(count shader-disk-hits cold)" -eq 0 ] || { echo "the cold run found shaders on disk"; exit 1; }
[ "$(count shader-compiles warm)" -eq 0 ] || { echo "the warm run compiled shaders"; exit 1; }
[ "$(count shader-disk-hits warm)" -eq "$(count shader-compiles cold)" ] || { echo "the warm run missed the disk cache"; exit 1; }
ls "$work/cache/d3d9emu/v1" | grep -q '^pipelines-' || { echo "no pipeline cache saved"; exit 1; }
echo "shader cache: cold run compiled $(count shader-compiles cold), warm run compiled 0"
