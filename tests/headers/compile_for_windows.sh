#!/usr/bin/env bash
# Compiles the SDK-style tutorials and the corpus (SAMPLES/corpus/programs.txt) with the
# Windows cross compiler against mingw-w64's Windows headers (not ours): the same sources
# build for Windows and for Linux. GCC, for Windows too, needs -Wno-unknown-pragmas for
# MSVC's #pragma warning; mingw-w64's d3dx9math.h lacks D3DXMATRIXA16 (the SDK's has it), so
# it is mapped; and the corpus takes the address of temporaries, which MSVC allows and GCC
# only with -fpermissive (our headers allow it without).
set -euo pipefail
samples=$1
# Windows' file names are not case-sensitive; mingw-w64 ships its headers in lower case.
aliases=$(mktemp -d)
trap 'rm -rf "$aliases"' EXIT
for h in Windows WindowsX D3D9 D3DX9; do
    lower=$(echo "$h" | tr '[:upper:]' '[:lower:]')
    echo "#include <$lower.h>" > "$aliases/$h.h"
done
for t in createdevice vertices matrices lights textures textures_tci meshes; do
    defs=""
    src=$t
    case $t in createdevice | lights | textures | meshes) defs="-DUNICODE -D_UNICODE" ;; esac
    case $t in textures_tci) defs="-DUNICODE -D_UNICODE -DSHOW_HOW_TO_USE_TCI" src=textures ;; esac
    # shellcheck disable=SC2086
    x86_64-w64-mingw32-g++ $defs -DD3DXMATRIXA16=D3DXMATRIX -fsyntax-only -Wall -Wextra -Werror -Wno-unknown-pragmas -I"$aliases" \
        "$samples/tutorials/$src/main.cpp"
    echo "compile_for_windows: tutorial $t compiles against the Windows headers"
done
grep '^[a-z]' "$samples/corpus/programs.txt" | while read -r name charset _; do
    defs=""
    [ "$charset" = unicode ] && defs="-DUNICODE -D_UNICODE"
    # shellcheck disable=SC2086
    x86_64-w64-mingw32-g++ $defs -DD3DXMATRIXA16=D3DXMATRIX -fsyntax-only -fpermissive -w -I"$aliases" \
        "$samples/corpus/$name.cpp"
    echo "compile_for_windows: corpus $name compiles against the Windows headers"
done
