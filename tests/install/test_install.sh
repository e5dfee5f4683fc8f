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

# The SDK-style tutorials and the corpus, unchanged, with pkg-config alone (no --static: the
# module brings SDL2 for the static win32 libraries), warning-free under -Wall, each run
# headless for two frames.
samples=$(dirname "$app")/../../samples
build_and_run() { # NAME SOURCE CHARSET
    local defs=""
    [ "$3" = unicode ] && defs="-DUNICODE -D_UNICODE"
    # shellcheck disable=SC2046,SC2086
    g++ -Wall -Werror $defs -o "$prefix/$1" "$2" $(pkg-config --cflags --libs d3d9emu d3d9emu-win32)
    (cd "$build_dir/samples/tutorials" && D3D9EMU_HEADLESS=1 D3D9EMU_FRAMES=2 "$prefix/$1" > /dev/null)
}
for t in createdevice:unicode vertices:ansi matrices:ansi lights:unicode textures:unicode meshes:unicode; do
    build_and_run "tutorial_${t%%:*}" "$samples/tutorials/${t%%:*}/main.cpp" "${t##*:}"
done
grep '^[a-z]' "$samples/corpus/programs.txt" | while read -r name charset _; do
    build_and_run "corpus_$name" "$samples/corpus/$name.cpp" "$charset"
done
tutorial=$samples/tutorials/vertices/main.cpp

# Image files go through the image module installed beside the library: the Textures
# tutorial above read its bitmap through it; a capture writes PNGs through it.
test -f "$libdir/libd3d9emu-images.so"
(cd "$build_dir/samples/tutorials" && D3D9EMU_HEADLESS=1 D3D9EMU_FRAMES=1 D3D9EMU_CAPTURE="$prefix/frames" \
    "$prefix/tutorial_textures" > /dev/null)
test -s "$prefix/frames/frame_00000.png"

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
echo "test_install: the outside program, the tutorials and the corpus built with pkg-config alone, and a tutorial with the CMake package, and ran"
