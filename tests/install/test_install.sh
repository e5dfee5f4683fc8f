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
