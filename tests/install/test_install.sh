#!/usr/bin/env bash
# Installs the built library into a scratch prefix, then builds and runs a program that
# knows nothing of the project but pkg-config's answer (and checks the CMake package too).
set -euo pipefail
build_dir=$1
app=$2
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build_dir" --prefix "$prefix" > /dev/null
libdir=$(ls -d "$prefix"/lib* | head -n 1)
[ -d "$libdir/x86_64-linux-gnu" ] && libdir="$libdir/x86_64-linux-gnu"
export PKG_CONFIG_PATH="$libdir/pkgconfig"
# shellcheck disable=SC2046
g++ -o "$prefix/outside_app" "$app" $(pkg-config --cflags --libs d3d9emu)
"$prefix/outside_app"
test -f "$libdir/cmake/d3d9emu/d3d9emuConfig.cmake"

# An SDK-style tutorial, unchanged, with the Win32 layer's module.
tutorial=$(dirname "$app")/../../samples/tutorials/vertices/main.cpp
# shellcheck disable=SC2046
g++ -o "$prefix/tutorial" "$tutorial" $(pkg-config --cflags --libs --static d3d9emu-win32)
D3D9EMU_HEADLESS=1 D3D9EMU_FRAMES=2 "$prefix/tutorial"
echo "test_install: the outside program and the tutorial built with pkg-config and ran"
