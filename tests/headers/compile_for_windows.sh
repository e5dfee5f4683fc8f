#!/usr/bin/env bash
# Compiles the SDK-style tutorials with the Windows cross compiler against mingw-w64's
# Windows headers (not ours): the same sources build for Windows and for Linux.
# mingw-w64's d3dx9math.h lacks D3DXMATRIXA16 (the SDK's has it), so it is mapped.
set -euo pipefail
tutorials=$1
for t in createdevice vertices matrices lights textures textures_tci; do
    defs=""
    src=$t
    case $t in createdevice | lights | textures) defs="-DUNICODE -D_UNICODE" ;; esac
    case $t in textures_tci) defs="-DUNICODE -D_UNICODE -DSHOW_HOW_TO_USE_TCI" src=textures ;; esac
    # shellcheck disable=SC2086
    x86_64-w64-mingw32-g++ $defs -DD3DXMATRIXA16=D3DXMATRIX -fsyntax-only -Wall -Wextra -Werror "$tutorials/$src/main.cpp"
    echo "compile_for_windows: $t compiles against the Windows headers"
done
