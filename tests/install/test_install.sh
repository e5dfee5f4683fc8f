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

# The same tutorial through the CMake package, as the README's "Porting" section shows.
mkdir -p "$prefix/consumer"
cp "$tutorial" "$prefix/consumer/Vertices.cpp"
cat > "$prefix/consumer/CMakeLists.txt" << 'CMAKE'
cmake_minimum_required(VERSION 3.20)
project(consumer CXX)
find_package(d3d9emu REQUIRED)
add_executable(vertices Vertices.cpp)
target_link_libraries(vertices PRIVATE d3d9emu::d3d9emu_win32)
CMAKE
cmake -S "$prefix/consumer" -B "$prefix/consumer/build" -DCMAKE_PREFIX_PATH="$prefix" > /dev/null
cmake --build "$prefix/consumer/build" > /dev/null
D3D9EMU_HEADLESS=1 D3D9EMU_FRAMES=2 "$prefix/consumer/build/vertices"
echo "test_install: the outside program and the tutorial built with pkg-config and with the CMake package, and ran"
